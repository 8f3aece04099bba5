#include "gltf/nodes_as_text.hpp"

namespace shrt {

std::optional<NodesAsText> read_nodes_as_text(UnparsedDocument& loaded, std::string& error, bool text_path,
                                              const ScanOptions& scan,
                                              const std::function<bool(const NodeTable&)>& editable) {
    NodesAsText input;
    const std::string_view text = without_bom(loaded.text);
    if (text_path) {
        std::optional<ScannedNodes> scanned = scan_node_table(text, input.spans, scan);
        if (scanned && input.spans.plain) {
            if (!check_asset_version(scanned->asset, error)) return std::nullopt;
            if ((!editable || editable(scanned->table)) &&
                parse_top_level_members_but(text, input.spans, "nodes", loaded.doc.json)) {
                input.in_text = true;
                input.table = std::move(scanned->table);
                return input;
            }
        }
        input.spans = NodeSpans{};
    }
    if (!parse_gltf_json(loaded.text, loaded.doc.json, error)) return std::nullopt;
    loaded.text = std::string();
    return input;
}

}  // namespace shrt
