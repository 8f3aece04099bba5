#include "ops/flatten_document.hpp"

#include <algorithm>

#include "gltf/node_queries.hpp"
#include "gltf/scan_node_table.hpp"
#include "ops/flatten_plan.hpp"
#include "ops/node_text_edit.hpp"
#include "parallel/run_in_order.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// A node's children that stay, as flatten_nodes' detach_moving leaves them.
json staying_children(const NodeTable& table, size_t node, const std::vector<bool>& moves) {
    json kept = json::array();
    const IndexList& children = table.nodes[node].children;
    for (uint32_t k = children.begin; k < children.end; ++k) {
        const int64_t child = table.items[k];  // an index: the graph is sound
        if (!moves[static_cast<size_t>(child)]) kept.push_back(static_cast<uint64_t>(child));
    }
    return kept;
}

// `kept` laid out as the node's "children" was: across lines where it was, else on one.
std::string children_text(std::string_view text, const NodeText& node, const json& kept) {
    for (const MemberSpan& m : node.members)
        if (m.key == "children" && slice(text, m.value.begin, m.value.end).find('\n') != std::string_view::npos)
            return value_text(kept, 2, line_indent(text, m.member.begin));
    return dump_json(kept, -1, JsonZero::keep_sign);
}

// Nodes a block of the work below: a block's text is made on one of the -j threads and
// handed on in order, so that the output is the same whatever the threads.
constexpr size_t kBlock = 4096;

// Each moved node's new transform (plan.moving's order), worked out on the -j threads;
// the messages come in node order, as the tree path gives them.
std::vector<WorldTransform> world_transforms(const FlattenPlan& plan, const NodeTable& table, const FlattenOptions& o,
                                             FlattenResult& r) {
    const size_t count = plan.moving.size();
    std::vector<WorldTransform> out(count);
    std::vector<FlattenResult> said((count + kBlock - 1) / kBlock);
    run_in_order(
        said.size(), o.jobs,
        [&](size_t b) {
            for (size_t k = b * kBlock; k < std::min(count, (b + 1) * kBlock); ++k) {
                const size_t i = plan.moving[k];
                out[k] = world_transform(node_label(static_cast<int>(i), table.nodes[i].name), *plan.world[i], o, said[b]);
            }
        },
        [&](size_t b) {
            FlattenResult& part = said[b];
            r.warnings.insert(r.warnings.end(), part.warnings.begin(), part.warnings.end());
            r.errors.insert(r.errors.end(), part.errors.begin(), part.errors.end());
            r.ok = r.ok && part.ok;
            part = FlattenResult{};
        });
    return out;
}

// The "nodes" value of `text` with the plan made: each moved node given its world, each
// parent left with the children that stay, the split nodes' new children after the last.
// nullopt when the plan is refused (r says why), or should a node not read as the scan
// read it (it cannot: the text is held and plain).
std::optional<std::string> flattened_nodes(std::string_view text, const NodeTable& table, const NodeSpans& spans,
                                           const FlattenPlan& plan, const FlattenOptions& o, FlattenResult& r) {
    const TextSpan value = spans.top_level_member("nodes")->value;
    const size_t n = table.nodes.size();
    if (n == 0) return std::string(slice(text, value.begin, value.end));
    std::vector<WorldTransform> worlds = world_transforms(plan, table, o, r);  // members moved out as written
    std::vector<bool> loses_children(n, false);
    for (size_t i : plan.moving) loses_children[plan.graph.parent[i]] = true;
    // Each block's first moved node (an index of plan.moving) and first new child.
    const size_t blocks = (n + kBlock - 1) / kBlock;
    std::vector<size_t> first_moved(blocks + 1), first_child(blocks + 1);
    for (size_t b = 0, k = 0, child = n; b <= blocks; ++b) {
        while (k < plan.moving.size() && plan.moving[k] < b * kBlock) child += worlds[k++].form == WorldForm::split;
        first_moved[b] = k;
        first_child[b] = child;
    }
    r.nodes_moved = plan.moving.size();
    r.nodes_split = first_child[blocks] - n;
    if (!r.ok) return std::nullopt;  // refused: nothing is written

    struct Block {
        std::string text;
        std::vector<json> children;
        bool read = true;  // every node read again as the scan read it
    };
    std::vector<Block> made(blocks);
    std::string out, appended;
    // Room for TRS in place of matrices and half as many nodes again (the splits), so that
    // the text is not moved as it grows: only what is written takes memory.
    out.reserve((value.end - value.begin) * 2);
    out += slice(text, value.begin, spans.nodes[0].begin);
    bool read = true;
    run_in_order(
        blocks, o.jobs,
        [&](size_t b) {
            Block& block = made[b];
            const size_t last = std::min(n, (b + 1) * kBlock);
            size_t at = spans.nodes[b * kBlock].begin, k = first_moved[b];
            block.text.reserve((spans.nodes[last - 1].end - at) * 2);
            std::vector<MemberSpan> members;
            for (size_t i = b * kBlock; i < last; ++i) {
                if (!plan.moves[i] && !loses_children[i]) continue;
                if (!scan_node_members(text, spans.nodes[i], members)) {
                    block.read = false;
                    return;
                }
                const NodeText where{spans.nodes[i], members};
                NodeEdit edit;
                const json kept = loses_children[i] ? staying_children(table, i, plan.moves) : json();
                bool split = false;
                if (plan.moves[i]) {
                    WorldTransform& t = worlds[k++];
                    if (t.form == WorldForm::split) {
                        std::optional<json> child =
                            split_node_in_text(text, where, table.nodes[i].name, *plan.world[i],
                                               first_child[b] + block.children.size(), edit,
                                               loses_children[i] ? &kept : nullptr);
                        if (!child) {
                            block.read = false;
                            return;
                        }
                        block.children.push_back(std::move(*child));
                        split = true;
                    } else if (t.form != WorldForm::none) {
                        edit.transform_changed = true;
                        for (auto m = t.members.begin(); m != t.members.end(); ++m)
                            edit.transform.push_back({m.key(), std::move(m.value()), {}});
                    }
                }
                // A split node's staying children went to its new child (split_node_in_text).
                if (loses_children[i] && kept.empty())
                    edit.moved.emplace_back("children");
                else if (loses_children[i] && !split)
                    edit.values.push_back({"children", children_text(text, where, kept)});
                block.text += slice(text, at, spans.nodes[i].begin);
                append_node(block.text, text, where, edit, -1);
                at = spans.nodes[i].end;
            }
            block.text += slice(text, at, last < n ? spans.nodes[last].begin : spans.nodes[n - 1].end);
        },
        [&](size_t b) {
            Block& block = made[b];
            read = read && block.read;
            out += block.text;
            if (!block.children.empty()) appended += appended_nodes(text, spans, block.children);
            block = Block{};
        },
        2 * job_count(o.jobs));
    if (!read) return std::nullopt;
    out += appended;
    out += slice(text, spans.nodes[n - 1].end, value.end);
    return out;
}

}  // namespace

std::optional<FlattenInput> read_for_flatten(UnparsedDocument& loaded, const FlattenOptions& options,
                                             std::string& error, bool text_path) {
    return read_nodes_as_text(loaded, error, text_path && !options.prune && options.shear != FlattenShear::bake,
                              ScanOptions{job_count(options.jobs)});
}

DocumentFlatten flatten_document(UnparsedDocument& loaded, FlattenInput input, const FlattenOptions& options) {
    DocumentFlatten out;
    if (!input.in_text) {
        out.result = flatten_nodes(loaded.doc, options);
        return out;
    }
    FlattenResult& r = out.result;
    const std::optional<FlattenPlan> plan = plan_flatten(input.table, loaded.doc.json, options, r);
    if (plan && input.spans.top_level_member("nodes")) {
        std::optional<std::string> nodes =
            flattened_nodes(without_bom(loaded.text), input.table, input.spans, *plan, options, r);
        if (r.ok && !nodes) {
            r.ok = false;
            r.errors.push_back("internal: a node of the text read otherwise the second time");
        } else if (r.ok) {
            out.nodes_text = std::move(nodes);
            add_to_scenes(loaded.doc.json, *plan);
        }
    }
    loaded.text = std::string();
    return out;
}

}  // namespace shrt
