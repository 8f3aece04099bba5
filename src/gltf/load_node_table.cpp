#include "gltf/load_node_table.hpp"

#include "gltf/scan_node_table.hpp"

namespace shrt {

std::optional<LoadedNodes> load_node_table(const std::shared_ptr<const ByteSource>& source, std::string_view name,
                                           const LoadOptions& options, std::string& error, const ScanOptions& scan) {
    LoadedNodes out;
    std::optional<ByteRange> bin;
    auto held = std::make_shared<std::string>();
    std::string_view text;
    std::optional<uint64_t> viewed_at;
    if (!view_json_text(*source, name, options, out.format, bin, *held, text, viewed_at, error)) return std::nullopt;
    HeldText kept;
    kept.text = without_bom(text);
    if (viewed_at) {
        kept.owner = source;
        kept.source = source.get();
        kept.offset = *viewed_at + (text.size() - kept.text.size());
    } else {
        kept.owner = std::move(held);
    }
    ScanOptions scanning = scan;
    scanning.done_with = [&kept](size_t begin, size_t end) { kept.release(begin, end); };
    if (std::optional<ScannedNodes> scanned = scan_node_table(kept.text, scanning)) {
        if (!check_asset_version(scanned->asset, error)) return std::nullopt;
        out.table = std::move(scanned->table);
        if (scan.visitor) {
            out.visited = true;
            out.text = std::move(kept);
        }
        return out;
    }
    if (scan.visitor) scan.visitor->restart();  // it may have seen some before the scan gave up
    nlohmann::ordered_json doc;
    if (!parse_gltf_json(kept.text, doc, error)) return std::nullopt;
    out.table = node_table_from_json(doc);
    return out;
}

}  // namespace shrt
