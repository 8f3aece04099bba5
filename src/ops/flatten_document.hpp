// flatten on a loaded document: on the JSON text of its nodes where it can, else on the
// tree of the whole document (flatten_nodes). The text path parses every member but
// "nodes" into the tree, plans with the node table scanned from the text (ops/flatten_plan),
// and edits only the nodes that move or lose children where they stand, the split nodes'
// new children after the last node, so that 100,000 nodes are neither parsed into nor
// written from a tree. --prune and --shear bake, which renumber or rebake the whole
// document, take the tree path. Both paths say and make the same document: the tree path
// is the reference the tests and the commands fuzz target hold the text path to.
#pragma once

#include <optional>
#include <string>

#include "gltf/document.hpp"
#include "gltf/nodes_as_text.hpp"
#include "ops/flatten_nodes.hpp"

namespace shrt {

// A document read for a flatten (gltf/nodes_as_text): as text, but for --prune and
// --shear bake, which take the tree.
using FlattenInput = NodesAsText;

// nullopt: the text is not a glTF document (error says why, as load_document words it).
// `text_path` false keeps to the tree.
std::optional<FlattenInput> read_for_flatten(UnparsedDocument& loaded, const FlattenOptions& options,
                                             std::string& error, bool text_path = true);

struct DocumentFlatten {
    FlattenResult result;
    // The text path's new "nodes" value, to be written in place of loaded.doc.json's null
    // (save_document's JsonAsText::members).
    std::optional<std::string> nodes_text;
};

// Takes `input` and loaded.text (emptied): the result is written from loaded.doc and
// nodes_text alone.
DocumentFlatten flatten_document(UnparsedDocument& loaded, FlattenInput input, const FlattenOptions& options);

}  // namespace shrt
