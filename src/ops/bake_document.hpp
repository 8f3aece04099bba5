// bake on a loaded document: on the JSON text of its nodes where it can, else on the tree
// of the whole document. The text path parses every member but "nodes" into the tree, bakes
// with the node table scanned from the text (bake_transforms' NodeChange list), and edits
// the nodes where they stand (ops/node_text_edit), so that 100,000 nodes are neither
// parsed into nor written from a tree. Both paths say and make the same: the tree path is
// the reference the tests and the commands fuzz target hold the text path to.
#pragma once

#include <optional>
#include <string>

#include "gltf/document.hpp"
#include "gltf/nodes_as_text.hpp"
#include "ops/bake_transforms.hpp"

namespace shrt {

// A document read for a bake (gltf/nodes_as_text): as text, but for GPU instancing's
// accessors, which the bake's renumbering of accessors would have to follow in the nodes.
using BakeInput = NodesAsText;

// nullopt: the text is not a glTF document (error says why, as load_document words it).
// `text_path` false keeps to the tree; `scan`, how the text path reads the nodes.
std::optional<BakeInput> read_for_bake(UnparsedDocument& loaded, std::string& error, bool text_path = true,
                                       const ScanOptions& scan = {});

struct DocumentBake {
    BakeResult result;
    // The text path's new "nodes" value, to be written in place of doc.json's null
    // (save_document's JsonAsText::members).
    std::optional<std::string> nodes_text;
};

// Takes `input` (freed when it returns) and loaded.text (emptied): the result is written
// from loaded.doc and nodes_text alone.
DocumentBake bake_document(UnparsedDocument& loaded, BakeInput input, const BakeOptions& options);

}  // namespace shrt
