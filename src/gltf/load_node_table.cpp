#include "gltf/load_node_table.hpp"

#include "gltf/scan_node_table.hpp"

namespace shrt {

std::optional<LoadedNodes> load_node_table(const ByteSource& source, std::string_view name, const LoadOptions& options,
                                           std::string& error, const ScanOptions& scan) {
    LoadedNodes out;
    std::optional<ByteRange> bin;
    std::string text;
    if (!read_json_text(source, name, options, out.format, bin, text, error)) return std::nullopt;
    if (std::optional<ScannedNodes> scanned = scan_node_table(without_bom(text), scan)) {
        if (!check_asset_version(scanned->asset, error)) return std::nullopt;
        out.table = std::move(scanned->table);
        return out;
    }
    nlohmann::ordered_json doc;
    if (!parse_gltf_json(text, doc, error)) return std::nullopt;
    out.table = node_table_from_json(doc);
    return out;
}

}  // namespace shrt
