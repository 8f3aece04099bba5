#include "gltf/load_node_table.hpp"

#include "gltf/scan_node_table.hpp"

namespace shrt {

std::optional<LoadedNodes> load_node_table(const std::shared_ptr<const ByteSource>& source, std::string_view name,
                                           const LoadOptions& options, std::string& error, const ScanOptions& scan) {
    LoadedNodes out;
    std::optional<ByteRange> bin;
    auto held = std::make_shared<std::string>();
    std::string_view text;
    if (!view_json_text(*source, name, options, out.format, bin, *held, text, error)) return std::nullopt;
    text = without_bom(text);
    if (std::optional<ScannedNodes> scanned = scan_node_table(text, scan)) {
        if (!check_asset_version(scanned->asset, error)) return std::nullopt;
        out.table = std::move(scanned->table);
        if (scan.visitor) {
            out.visited = true;
            out.text = text;
            out.text_owner = held->empty() ? std::shared_ptr<const void>(source) : std::move(held);
        }
        return out;
    }
    if (scan.visitor) scan.visitor->restart();  // it may have seen some before the scan gave up
    nlohmann::ordered_json doc;
    if (!parse_gltf_json(text, doc, error)) return std::nullopt;
    out.table = node_table_from_json(doc);
    return out;
}

}  // namespace shrt
