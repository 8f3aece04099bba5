// `shrt inspect` output: text table, JSON document, JSON lines and CSV (CLI.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ops/inspect_nodes.hpp"

namespace shrt {

struct InspectedFile {
    std::string file;
    std::string format;                  // "gltf", "glb"
    std::optional<InspectResult> result;  // empty when the file could not be read
    std::string error;                   // why not
};

struct InspectOutput {
    Convention convention;
    bool world = false;
    int digits = 6;  // text only
};

// Summary line, then one aligned row per node (and a world table with --world).
std::string inspect_text(const InspectedFile& file, const InspectOutput& out);

// One entry of the "files" array.
nlohmann::ordered_json inspect_file_json(const InspectedFile& file, const InspectOutput& out);

// One line per node: {"file", "format", "convention", "index", ...}.
std::string inspect_jsonl(const InspectedFile& file, const InspectOutput& out);

std::string inspect_csv_header(const InspectOutput& out);
std::string inspect_csv_rows(const InspectedFile& file, const InspectOutput& out);

}  // namespace shrt
