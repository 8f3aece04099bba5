// rewrite on a loaded document: on its JSON text where that path takes it
// (rewrite_nodes_in_text), else on its tree (rewrite_nodes), parsed from the text it holds.
#pragma once

#include <optional>
#include <string>

#include "gltf/document.hpp"
#include "ops/rewrite_nodes.hpp"
#include "text/piece_text.hpp"

namespace shrt {

struct DocumentRewrite {
    RewriteResult result;
    // The JSON to write, when the text path made it (views of loaded.text among its
    // pieces: dropped before that text is); else the document is written from its tree.
    // Either way loaded.doc.json holds what saving reads.
    std::optional<PieceText> text;
};

// `output` is the container the result will be written in. nullopt: the text is not a
// glTF document (error says why, as load_document words it).
std::optional<DocumentRewrite> rewrite_document(UnparsedDocument& loaded, ContainerFormat output,
                                                const RewriteOptions& options, std::string& error);

}  // namespace shrt
