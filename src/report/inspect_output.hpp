// `shrt inspect` output: text table, JSON document, JSON lines and CSV (CLI.md), written
// file after file straight into an OutputBuffer.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ops/inspect_nodes.hpp"
#include "text/json_writer.hpp"
#include "text/output_buffer.hpp"

namespace shrt {

struct InspectedFile {
    std::string file;
    std::string format;                  // "gltf", "glb"
    std::optional<InspectResult> result;  // empty when the file could not be read
    std::string error;                   // why not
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
    void begin();  // the CSV header, or the opening of the JSON document
    // text: a summary line and the node table (nothing for an unreadable file); json: an
    // entry of "files"; jsonl: one line a node, or one with the error; csv: a row a node.
    void add(const InspectedFile& file);
    void finish();  // the closing of the JSON document

private:
    void add_text(const InspectedFile& file);
    void add_json(const InspectedFile& file);
    void add_jsonl(const InspectedFile& file);
    void add_csv(const InspectedFile& file);

    const InspectOutput& settings_;
    OutputBuffer& out_;
    JsonWriter document_;  // --format json: open across add() calls
    bool first_text_ = true;
    NodeEntry entry_;  // one for every node written, so that its lists are reused
};

}  // namespace shrt
