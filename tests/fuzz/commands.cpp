// Fuzz target: the fuzzed asset through inspect (its nodes, animations and skins), lint, rewrite, flatten
// and bake as the commands run them, outputs rendered as the commands print them, and the
// rewritten and baked documents saved (.glb and .gltf) into the scratch folder; rewrite on
// the text agrees with rewrite on the tree, and so do bake and flatten. The asset's size picks the options, so that every option set is reached
// without a header that would spoil the seeds.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "gltf/node_selector.hpp"
#include "gltf/node_table.hpp"
#include "gltf/node_transform.hpp"
#include "gltf/save_document.hpp"
#include "gltf/scan_node_table.hpp"
#include "ops/bake_document.hpp"
#include "ops/bake_transforms.hpp"
#include "ops/flatten_document.hpp"
#include "ops/flatten_nodes.hpp"
#include "ops/lint_checks.hpp"
#include "ops/rewrite_nodes.hpp"
#include "ops/rewrite_nodes_in_text.hpp"
#include "report/bake_report.hpp"
#include "report/flatten_report.hpp"
#include "report/inspect_output.hpp"
#include "report/lint_output.hpp"
#include "report/animation_output.hpp"
#include "report/skin_output.hpp"
#include "text/json_text.hpp"

namespace {

using namespace shrt;

void save_both(const Document& doc, const char* stem, const JsonAsText& given = {}) {
    for (ContainerFormat format : {ContainerFormat::glb, ContainerFormat::gltf}) {
        std::string out = (fuzz::scratch_dir() / (std::string(stem) + "." + std::string(container_name(format)))).string();
        SaveResult saved = save_document(doc, out, format, given);
        if (!saved.ok && saved.error.empty()) fuzz::invariant_failed("a failed save without an error");
        if (saved.write_failed) fuzz::invariant_failed(("cannot write into the scratch folder: " + saved.error).c_str());
    }
}

// The text path of rewrite (ops/rewrite_nodes_in_text) says and makes what the tree path did.
void agree_in_text(const uint8_t* data, size_t size, const RewriteOptions& options, const RewriteResult& tree,
                   const nlohmann::ordered_json& rewritten) {
    ContainerFormat format;
    std::optional<ByteRange> bin;
    std::string text, error;
    if (!read_json_text(*memory_source(fuzz::bytes_of(data, size)), "fuzz", LoadOptions{}, format, bin, text, error))
        fuzz::invariant_failed("the JSON text of a loaded document cannot be read again");
    const std::string_view body = without_bom(text);
    NodeSpans spans, spans_two;
    std::optional<ScannedNodes> scanned = scan_node_table(body, spans);
    // Read on two threads from wherever the second may start, the nodes are the same.
    std::optional<ScannedNodes> two = scan_node_table(body, spans_two, ScanOptions{2, 0});
    if (scanned.has_value() != two.has_value() || (scanned && (scanned->table != two->table || spans != spans_two)))
        fuzz::invariant_failed("the nodes read on two threads are not those read on one");
    // Scanned as rewrite scans, into an outline of the nodes: the same spans, and each
    // node's links and transform state those of its record.
    NodeSpans spans_outlined;
    NodeOutline outline(false, options.nodes ? &*options.nodes : nullptr);
    ScanOptions outlined{2, 0};
    outlined.visitor = &outline;
    std::optional<ScannedNodes> visited = scan_node_table(body, spans_outlined, outlined);
    if (scanned.has_value() != visited.has_value() ||
        (scanned && (spans_outlined != spans || visited->table.items != scanned->table.items ||
                     visited->table.scenes != scanned->table.scenes || outline.size() != scanned->table.nodes.size())))
        fuzz::invariant_failed("a scan into an outline records other spans");
    for (size_t i = 0; scanned && i < outline.size(); ++i) {
        const NodeRecord& r = scanned->table.nodes[i];
        std::string why;
        const std::optional<NodeTransform> t = r.is_object ? read_node_transform(r, why) : std::nullopt;
        using T = NodeOutline::Transform;
        const T expected = !r.is_object ? T::none
                           : !t         ? T::unreadable
                                        : (t->has_matrix ? (t->has_trs ? T::matrix_and_trs : T::matrix)
                                                         : (t->has_trs ? T::trs : T::neither));
        if (outline.links[i] != NodeLinks{r.is_object, r.children} || outline.transform[i] != expected)
            fuzz::invariant_failed("a scan into an outline tells other links or transforms than the records");
        // Read again alone, a node of a plain text is its record, its members in order
        // within it.
        NodeRecord again;
        std::vector<MemberSpan> members;
        NodeRecord expected_record = r;
        expected_record.children = IndexList{};
        if (!spans.plain) continue;
        if (!scan_node(body, spans.nodes[i], again, members) || again != expected_record)
            fuzz::invariant_failed("a node read again alone is not what the scan read");
        size_t after = spans.nodes[i].begin;
        for (const MemberSpan& m : members) {
            if (m.member.begin < after || m.value.end > spans.nodes[i].end || m.member.end != m.value.end ||
                body.substr(m.member.begin + 1, m.key.size()) != m.key)
                fuzz::invariant_failed("a node's members read again are not where its text has them");
            after = m.member.end;
        }
    }
    nlohmann::ordered_json members;
    if (!scanned || !parse_top_level_members(body, spans, {"animations", "skins"}, members)) return;
    std::optional<TextRewrite> t = rewrite_nodes_in_text(body, scanned->table, outline, spans, members, options, -1);
    if (!t) return;
    if (t->result.ok != tree.ok || t->result.warnings != tree.warnings || t->result.errors != tree.errors ||
        t->result.changed != tree.changed)
        fuzz::invariant_failed("the text rewrite says something else than the tree rewrite");
    // Compared as written: a non-finite number (an extras record of a degenerate matrix) is
    // null in both texts, while the tree holds it as NaN.
    if (tree.ok && nlohmann::ordered_json::parse(t->text.joined(), nullptr, false) !=
                       nlohmann::ordered_json::parse(dump_json(rewritten, -1, JsonZero::keep_sign), nullptr, false))
        fuzz::invariant_failed("the text rewrite makes another document than the tree rewrite");
}

// The fuzzed asset loaded again as the text paths take it (the tree path read it).
UnparsedDocument unparsed_again(const uint8_t* data, size_t size) {
    std::string error;
    std::optional<UnparsedDocument> loaded =
        load_unparsed_from(memory_source(fuzz::bytes_of(data, size)), "fuzz", fuzz::kNoSuchDir, LoadOptions{}, error);
    if (!loaded) fuzz::invariant_failed("a loaded document cannot be loaded unparsed");
    return std::move(*loaded);
}

// A text path's document (its tree, with `nodes_text` in place of the nodes) is the tree
// path's, as parsed JSON.
bool same_document(const UnparsedDocument& text, const std::optional<std::string>& nodes_text, const Document& tree) {
    JsonReplacements nodes;
    if (nodes_text) nodes.push_back({"nodes", nullptr, *nodes_text});
    return nlohmann::ordered_json::parse(dump_json(text.doc.json, nodes, -1, JsonZero::keep_sign), nullptr, false) ==
           nlohmann::ordered_json::parse(dump_json(tree.json, -1, JsonZero::keep_sign), nullptr, false);
}

// The text path of bake (ops/bake_document) says and makes what the tree path did.
void bake_agrees_in_text(const uint8_t* data, size_t size, const BakeOptions& options, const BakeResult& tree,
                         const Document& baked) {
    std::string error;
    UnparsedDocument loaded = unparsed_again(data, size);
    std::optional<BakeInput> input = read_for_bake(loaded, error);
    if (!input) fuzz::invariant_failed("bake's text path refuses a document the tree path reads");
    if (!input->in_text) return;
    DocumentBake text = bake_document(loaded, std::move(*input), options);
    const BakeResult& r = text.result;
    bool same_kept = r.kept.size() == tree.kept.size();
    for (size_t i = 0; same_kept && i < r.kept.size(); ++i)
        same_kept = r.kept[i].node == tree.kept[i].node && r.kept[i].label == tree.kept[i].label &&
                    r.kept[i].reasons == tree.kept[i].reasons;
    if (r.ok != tree.ok || r.errors != tree.errors || r.warnings != tree.warnings || !same_kept ||
        r.scenes != tree.scenes || r.nodes_cleared != tree.nodes_cleared || r.meshes_baked != tree.meshes_baked ||
        r.meshes_added != tree.meshes_added || r.primitives_reversed != tree.primitives_reversed ||
        r.accessors_promoted != tree.accessors_promoted)
        fuzz::invariant_failed("the text bake says something else than the tree bake");
    if (!tree.ok) return;
    if (!same_document(loaded, text.nodes_text, baked))
        fuzz::invariant_failed("the text bake makes another document than the tree bake");
    const auto& held = loaded.doc.held_buffers;
    if (held.size() != baked.held_buffers.size() ||
        !std::equal(held.begin(), held.end(), baked.held_buffers.begin(),
                    [](const auto& a, const auto& b) { return a.first == b.first && a.second.bytes() == b.second.bytes(); }))
        fuzz::invariant_failed("the text bake makes other binary data than the tree bake");
    // Written as the command writes it: the nodes' text in place of the placeholder.
    JsonAsText given;
    if (text.nodes_text) given.members.push_back({"nodes", *text.nodes_text});
    save_both(loaded.doc, "baked-in-text", given);
}

// flatten's text path (ops/flatten_document) says and makes what the tree path did.
void flatten_agrees_in_text(const uint8_t* data, size_t size, const FlattenOptions& options, const FlattenResult& tree,
                            const Document& flattened) {
    std::string error;
    UnparsedDocument loaded = unparsed_again(data, size);
    std::optional<FlattenInput> input = read_for_flatten(loaded, options, error);
    if (!input) fuzz::invariant_failed("flatten's text path refuses a document the tree path reads");
    if (!input->in_text) return;
    const DocumentFlatten text = flatten_document(loaded, std::move(*input), options);
    const FlattenResult& r = text.result;
    bool same_staying = r.staying.size() == tree.staying.size();
    for (size_t i = 0; same_staying && i < r.staying.size(); ++i)
        same_staying = r.staying[i].node == tree.staying[i].node && r.staying[i].label == tree.staying[i].label &&
                       r.staying[i].reasons == tree.staying[i].reasons;
    if (r.ok != tree.ok || r.nothing_selected != tree.nothing_selected || r.errors != tree.errors ||
        r.warnings != tree.warnings || r.notes != tree.notes || !same_staying || r.nodes_moved != tree.nodes_moved ||
        r.nodes_split != tree.nodes_split)
        fuzz::invariant_failed("the text flatten says something else than the tree flatten");
    if (!tree.ok) return;
    if (!same_document(loaded, text.nodes_text, flattened))
        fuzz::invariant_failed("the text flatten makes another document than the tree flatten");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string error;
    std::optional<Document> loaded =
        load_document_from(memory_source(fuzz::bytes_of(data, size)), "fuzz", fuzz::kNoSuchDir, LoadOptions{}, error);
    if (!loaded) return 0;
    const unsigned pick = static_cast<unsigned>(size);

    // inspect --world, every output format
    InspectOptions inspect;
    inspect.world = true;
    if (pick & 1) inspect.scene = 0;
    InspectedFile file{"fuzz", std::string(container_name(loaded->format)),
                       inspect_nodes(node_table_from_json(loaded->json), inspect, error), std::nullopt, error};
    for (InspectFormat format : {InspectFormat::text, InspectFormat::json, InspectFormat::jsonl, InspectFormat::csv}) {
        OutputBuffer text;  // held in memory, not written anywhere
        const InspectOutput settings{inspect.convention, true, 6, format};  // the report keeps a reference
        InspectReport report(settings, text);
        report.begin();
        if (report.fits(file)) report.add(file);
        report.finish();
    }

    // inspect --skins, every output format
    InspectedSkins skins{"fuzz", std::string(container_name(loaded->format)),
                         read_skins(*loaded, node_table_from_json(loaded->json)), ""};
    for (InspectFormat format : {InspectFormat::text, InspectFormat::json, InspectFormat::jsonl, InspectFormat::csv}) {
        OutputBuffer text;
        const InspectOutput settings{inspect.convention, false, 6, format};
        SkinReport report(settings, text);
        report.begin();
        report.add(skins);
        report.finish();
    }

    // inspect --animations --keys, every output format
    {
        AnimationInspection animations{LintInput{*loaded, node_table_from_json(loaded->json)}, {}, {}};
        animations.channels =
            animation_channels(animations.input.doc.json, animations.input.nodes.nodes.size(), animations.errors);
        BufferCache buffers(animations.input.doc);
        for (InspectFormat format : {InspectFormat::text, InspectFormat::json, InspectFormat::jsonl, InspectFormat::csv}) {
            OutputBuffer text;
            AnimationOutput settings;
            settings.keys = true;
            settings.format = format;
            AnimationReport report(settings, text);
            report.begin();
            report.begin_file("fuzz", "glb", animations);
            for (size_t k = 0; k < animations.channels.size(); ++k) {
                std::string why;
                if (std::optional<ChannelKeys> keys = channel_keys(animations, buffers, k, settings.convention, true, why))
                    report.add(animations, k, *keys);
                else if (why.empty())
                    fuzz::invariant_failed("unreadable animation keys without an error");
            }
            report.end_file();
            report.finish();
        }
    }

    // lint, every check on
    LintPolicy policy;
    policy.enabled.assign(policy.enabled.size(), true);
    std::vector<LintedFile> linted{{"fuzz", lint_document(*loaded, policy), ""}};
    (void)lint_text(linted[0]);
    (void)dump_json(lint_sarif(linted), 2);

    // rewrite
    {
        Document doc = *loaded;
        RewriteOptions options;
        options.to = pick & 2 ? RewriteTarget::matrix : RewriteTarget::trs;
        options.shear = static_cast<ShearPolicy>((pick >> 2) & 3);
        options.extras = pick & 16;
        std::string unused;
        if (pick & 32) options.nodes = parse_node_selector("1,*a*", unused);  // --nodes: a subtree or two
        RewriteResult r = rewrite_nodes(doc.json, options);
        if (r.ok) save_both(doc, "rewritten");
        agree_in_text(data, size, options, r, doc.json);
    }

    // bake
    {
        Document doc = *loaded;
        BakeOptions options;
        options.all_scenes = pick & 32;
        std::string unused;
        if (pick & 64) options.nodes = parse_node_selector("1,*a*", unused);  // --nodes
        options.keep = static_cast<BakeKeep>((pick >> 7) % 3);
        BakeResult r = bake_transforms(doc, options);
        (void)dump_json(bake_file_json("fuzz", "baked.glb", r), 2);
        if (r.ok) save_both(doc, "baked");
        bake_agrees_in_text(data, size, options, r, doc);
    }

    // flatten
    {
        Document doc = *loaded;
        FlattenOptions options;
        options.shear = static_cast<FlattenShear>((pick >> 9) & 3);
        options.prune = pick & 2048;
        std::string unused;
        if (pick & 4096) options.nodes = parse_node_selector("1,*a*", unused);
        FlattenResult r = flatten_nodes(doc, options);
        (void)dump_json(flatten_file_json("fuzz", "flat.glb", r), 2);
        (void)flatten_notes(r);
        if (r.ok) save_both(doc, "flattened");
        flatten_agrees_in_text(data, size, options, r, doc);
    }
    return 0;
}
