// Reading for the commands that edit a document's nodes where they stand in its JSON text
// (bake, flatten): the node table scanned from the text, every other member parsed into
// the tree, and "nodes" left as text (null in the tree), so that 100,000 nodes are neither
// parsed into nor written from a tree. A text that cannot be edited in place (not plain,
// or not what the command can take as text) goes to the tree whole.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "gltf/document.hpp"
#include "gltf/node_table.hpp"
#include "gltf/scan_node_table.hpp"

namespace shrt {

// loaded.doc.json holds every member (in_text false), or every member but "nodes", which
// is null there (in_text: `table` and `spans` are the scanner's, of loaded.text).
struct NodesAsText {
    bool in_text = false;
    NodeTable table;
    NodeSpans spans;
};

// nullopt: the text is not a glTF document (error says why, as load_document words it).
// `text_path` false keeps to the tree; `scan`, how the nodes are read; `editable`, when
// given, may decline a scanned table for the tree.
std::optional<NodesAsText> read_nodes_as_text(UnparsedDocument& loaded, std::string& error, bool text_path,
                                              const ScanOptions& scan,
                                              const std::function<bool(const NodeTable&)>& editable = nullptr);

}  // namespace shrt
