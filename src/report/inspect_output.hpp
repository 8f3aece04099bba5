// `shrt inspect` output: text table, JSON document, JSON lines and CSV (CLI.md), written
// file after file straight into an OutputBuffer.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ops/inspect_nodes.hpp"
#include "ops/inspect_obj.hpp"
#include "text/json_writer.hpp"
#include "text/output_buffer.hpp"
#include "text/table.hpp"

namespace shrt {

struct InspectedFile {
    std::string file;
    std::string format;                   // "gltf", "glb", "obj"; empty when not known
    std::optional<InspectResult> result;  // glTF; neither this nor `obj` when unreadable
    std::optional<ObjInspection> obj;
    std::string error;                    // why not
};

enum class InspectFormat { text, json, jsonl, csv };

// "file", and "format" (null when not known), as a file's object begins.
void write_file_and_format(JsonWriter& w, std::string_view file, std::string_view format);
// The members a file's object in `--format json` begins with: file, format, convention,
// and errors when there are any.
void write_file_members(JsonWriter& w, std::string_view file, std::string_view format, const Convention& convention,
                        const std::vector<std::string>& errors);

struct InspectOutput {
    Convention convention;
    bool world = false;
    int digits = 6;  // text only
    InspectFormat format = InspectFormat::text;
    // Bytes of text cells held until the columns' widths are known (text of a large file;
    // see InspectReport::keep).
    size_t text_cells_held = size_t{64} << 20;
};

// The frame of inspect's JSON document, of nodes or of skins: {"shrt": VERSION,
// "files": [ left open, and its closing (with the line break after it).
void begin_files_document(JsonWriter& w);
void end_files_document(JsonWriter& w);

// begin(), add() for each file in order, finish().
class InspectReport {
public:
    InspectReport(const InspectOutput& settings, OutputBuffer& out);
    void begin();  // the opening of the JSON document
    // One CSV table has one set of columns, those of the first file's kind (glTF nodes, or
    // OBJ objects): false for a readable file of the other kind, which add() must not be
    // given.
    bool fits(const InspectedFile& file);
    // text: a summary line and the table (nothing for an unreadable file); json: an entry
    // of "files"; jsonl: one line a node or OBJ object, or one with the error; csv: the
    // header before the first file, then a row a node or object.
    void add(const InspectedFile& file);
    void finish();  // the closing of the JSON document

    // add() in parts, for callers that make a large file's rows on several threads: for a
    // file with has_rows() (glTF nodes in json, jsonl or csv), begin_rows(), then the
    // text of rows(file, first, last) for consecutive ranges from 0 to the result's size,
    // each made into a string of its own on any thread and appended to the output in
    // order, then end_rows().
    bool has_rows(const InspectedFile& file) const;
    bool is_text() const { return settings_.format == InspectFormat::text; }
    bool world() const { return settings_.world; }
    void begin_rows(const InspectedFile& file);
    void rows(const InspectedFile& file, size_t first, size_t last, std::string& text) const;
    void end_rows(const InspectedFile& file);

    // --format text in parts, the same way for a file with result: text_block() for
    // consecutive ranges of its entries from 0 to the result's size, on any thread, and
    // keep() for each block in order as it is made; then begin_text() with all of them (the
    // summary line and the header, the columns as wide as the widest cell of any block); if
    // it returns true, text_piece() for each of text_pieces(blocks, false) in order, and
    // with --world world_header() and the pieces of text_pieces(blocks, true).
    struct TextBlock {
        size_t first = 0, last = 0;  // entries
        Table local, world;          // the cells, while held
        std::vector<size_t> local_widths, world_widths;  // of the widest cell of each column
        NodeSummary summary;
        bool held = true;
        size_t rows(bool world_rows) const { return (world_rows ? world : local).rows(); }
    };
    TextBlock text_block(const InspectedFile& file, size_t first, size_t last) const;
    // The cells of a block are held until the rows are written, as long as those of the
    // blocks kept before it, counted in `held`, take at most text_cells_held bytes; past
    // that, a block lets them go (and so does every later one) and its cells are made again
    // as its rows are written, so that the cells of a table of millions of rows take that
    // budget and the few blocks being made at once (each whole: 1,024 rows of long names
    // can take far more than their share). False when let go.
    bool keep(TextBlock& block, size_t& held) const;
    bool begin_text(const InspectedFile& file, const std::vector<TextBlock>& blocks);
    // A piece of rows, some 4 MB at most: every row is padded to the widest cell, and one
    // name of a megabyte would make a block of rows a gigabyte.
    struct TextPiece {
        size_t block;
        // Rows of a held block (the world table has none for a node in a cycle); entries of
        // one let go, which has no rows until they are made again.
        size_t first, last;
        bool made_again;     // its entries read again: done with once written
    };
    std::vector<TextPiece> text_pieces(const std::vector<TextBlock>& blocks, bool world) const;
    void text_piece(const InspectedFile& file, const std::vector<TextBlock>& blocks, const TextPiece& piece,
                    bool world, std::string& text) const;
    void world_header();

private:
    size_t text_piece_rows(bool world) const;
    void cells(const InspectedFile& file, size_t first, size_t last, Table* local, Table* world,
               NodeSummary* summary) const;
    void add_text(const InspectedFile& file);
    void add_json(const InspectedFile& file);
    void add_jsonl(const InspectedFile& file);
    void add_obj_text(const InspectedFile& file);
    void write_obj_entry(JsonWriter& w, const ObjEntry& e, size_t index);
    void add_obj_csv(const InspectedFile& file);
    void csv_header(bool obj);

    const InspectOutput& settings_;
    OutputBuffer& out_;
    JsonWriter document_;  // --format json: open across add() calls
    bool first_text_ = true;
    enum class CsvTable { none, nodes, obj } csv_table_ = CsvTable::none;
    std::string row_prefix_;  // jsonl: the convention; csv: the file field
    std::vector<size_t> local_widths_, world_widths_;  // text: of the file being written
};

}  // namespace shrt
