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

struct InspectOutput {
    Convention convention;
    bool world = false;
    int digits = 6;  // text only
    InspectFormat format = InspectFormat::text;
};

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
    // consecutive ranges from 0 to the result's size, on any thread; then begin_text() with
    // all of them (the summary line and the header, the columns as wide as the widest cell
    // of any block); if it returns true, text_rows(block, false, ...) for each block in
    // order, and with --world world_header() and text_rows(block, true, ...) again. A
    // block's rows may be written in pieces of text_piece_rows() rows.
    struct TextBlock {
        Table local, world;
        NodeSummary summary;
    };
    TextBlock text_block(const InspectedFile& file, size_t first, size_t last) const;
    bool begin_text(const InspectedFile& file, const std::vector<TextBlock>& blocks);
    void text_rows(const TextBlock& block, bool world, std::string& text, size_t first = 0,
                   size_t last = SIZE_MAX) const;
    // Rows of a piece, that it be some 4 MB at most: every row is padded to the widest
    // cell, and one name of a megabyte would make a block of rows a gigabyte.
    size_t text_piece_rows(bool world) const;
    void world_header();

private:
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
