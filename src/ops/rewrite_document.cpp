#include "ops/rewrite_document.hpp"

#include "gltf/save_document.hpp"
#include "gltf/scan_node_table.hpp"
#include "ops/rewrite_nodes_in_text.hpp"

namespace shrt {

std::optional<DocumentRewrite> rewrite_document(UnparsedDocument& loaded, ContainerFormat output,
                                                const RewriteOptions& options, std::string& error) {
    Document& doc = loaded.doc;
    const std::string_view text = without_bom(loaded.text);
    NodeSpans spans;
    // The nodes are read again from their spans as they are rewritten.
    NodeOutline outline(false, options.nodes ? &*options.nodes : nullptr);
    ScanOptions scan{2};
    scan.visitor = &outline;
    if (std::optional<ScannedNodes> scanned = scan_node_table(text, spans, scan); scanned && spans.plain) {
        if (!check_asset_version(scanned->asset, error)) return std::nullopt;
        if (parse_top_level_members(text, spans, {"buffers", "bufferViews", "images", "animations", "skins"}, doc.json) &&
            container_keeps_json(doc, output)) {
            const int indent = output == ContainerFormat::glb ? -1 : 2;
            if (std::optional<TextRewrite> r =
                    rewrite_nodes_in_text(text, scanned->table, outline, spans, doc.json, options, indent))
                return DocumentRewrite{std::move(r->result), std::move(r->text)};
        }
    }
    if (!parse_gltf_json(loaded.text, doc.json, error)) return std::nullopt;
    loaded.text = std::string();
    return DocumentRewrite{rewrite_nodes(doc.json, options), std::nullopt};
}

}  // namespace shrt
