#include "ops/lint_input.hpp"

#include "gltf/scan_node_table.hpp"

namespace shrt {

std::optional<LintInput> load_for_lint(std::shared_ptr<ByteSource> source, std::string name,
                                       std::filesystem::path base_dir, const LoadOptions& options, unsigned threads,
                                       std::string& error) {
    LintInput out;
    Document& doc = out.doc;
    doc.name = std::move(name);
    doc.base_dir = std::move(base_dir);
    doc.allow_external_uris = options.allow_external_uris;
    // A view of a mapped file's text, as inspect reads it: not copied, only scanned.
    std::string held;
    std::string_view whole;
    std::optional<uint64_t> viewed_at;
    if (!view_json_text(*source, doc.name, options, doc.format, doc.bin, held, whole, viewed_at, error))
        return std::nullopt;
    doc.source = std::move(source);
    const std::string_view text = without_bom(whole);
    NodeSpans spans;
    ScanOptions scan;
    scan.threads = threads;
    // The mapped pages the scan is done with are given back, as inspect's are: the tree of
    // the other members reads its few again.
    const uint64_t text_at = viewed_at ? *viewed_at + (whole.size() - text.size()) : 0;
    if (viewed_at)
        scan.done_with = [&doc, text_at](size_t begin, size_t end) {
            if (begin < end) doc.source->release(text_at + begin, end - begin);
        };
    std::optional<ScannedNodes> scanned = scan_node_table(text, spans, scan);
    if (scanned && spans.plain) {
        if (!check_asset_version(scanned->asset, error)) return std::nullopt;
        if (parse_top_level_members_but(text, spans, "nodes", doc.json)) {
            out.nodes = std::move(scanned->table);
            return out;
        }
        doc.json = nlohmann::ordered_json();
    }
    if (!parse_gltf_json(whole, doc.json, error)) return std::nullopt;
    out.nodes = node_table_from_json(doc.json);
    return out;
}

}  // namespace shrt
