// A glTF document as lint reads it: the nodes as a NodeTable, scanned from the JSON text
// when the scanner reads it, and every other member as a tree (the checks of accessors and
// animations read those). A tree of 100,000 nodes costs more to build and free than all
// of lint's checks of them.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "gltf/document.hpp"
#include "gltf/node_table.hpp"

namespace shrt {

struct LintInput {
    Document doc;     // "nodes" is null in doc.json when the table was scanned from the text
    NodeTable nodes;  // node_table_from_json(doc.json) would give the same
};

// As load_document_from, with the same errors. The text goes to the full parser when the
// scan leaves it to it, or when a key repeats (the tree keeps the last of the two).
// `threads`: how many the scan of a large nodes array may use.
std::optional<LintInput> load_for_lint(std::shared_ptr<ByteSource> source, std::string name,
                                       std::filesystem::path base_dir, const LoadOptions& options, unsigned threads,
                                       std::string& error);

}  // namespace shrt
