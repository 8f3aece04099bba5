#include "ops/bake_document.hpp"

#include <algorithm>
#include <system_error>
#include <thread>

#include "gltf/node_transform.hpp"
#include "io/memory_reserve.hpp"
#include "ops/bake_node_changes.hpp"
#include "ops/node_text_edit.hpp"
#include "parallel/run_in_order.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// The nodes' data references the text path leaves to the tree: GPU instancing's accessors,
// which the bake's renumbering of accessors (remove_orphaned_data) would have to follow.
bool has_node_data_references(const NodeTable& table) {
    return std::any_of(table.nodes.begin(), table.nodes.end(), [](const NodeRecord& n) {
        return std::find(n.extensions.begin(), n.extensions.end(), "EXT_mesh_gpu_instancing") != n.extensions.end();
    });
}

// The "nodes" value of `text` with `changes` made to the nodes they name; nullopt should
// a node not read as the scan read it (it cannot: the text is held, and was plain).
std::optional<std::string> edited_nodes(std::string_view text, const NodeSpans& spans, const TextSpan& value,
                                        const NodeChanges& changes) {
    std::string out;
    out.reserve(value.end - value.begin);
    size_t at = value.begin;
    NodeEdit edit;  // one for all, which keeps its vectors' room
    std::vector<MemberSpan> members;
    for (const NodeChange& c : changes.nodes) {
        edit.values.clear();
        edit.transform.clear();
        if (c.mesh) edit.values.push_back({"mesh", std::to_string(*c.mesh)});
        edit.transform_changed = c.transform != NodeChange::Transform::same;
        if (c.transform == NodeChange::Transform::matrix || c.transform == NodeChange::Transform::trs) {
            const nlohmann::ordered_json members = bake::new_transform(changes, c);
            for (const auto& [key, value] : members.items()) edit.transform.push_back({key, value, {}});
        }
        out += slice(text, at, spans.nodes[c.node].begin);
        // Where its members are, read again: the scan does not keep them.
        if (!scan_node_members(text, spans.nodes[c.node], members)) return std::nullopt;
        // -1: a node that was {} (a joint under a cleared parent, given a matrix) is
        // written on one line, whatever the file's layout.
        append_node(out, text, NodeText{spans.nodes[c.node], members}, edit, -1);
        at = spans.nodes[c.node].end;
    }
    out += slice(text, at, value.end);
    return out;
}

}  // namespace

std::optional<BakeInput> read_for_bake(UnparsedDocument& loaded, std::string& error, bool text_path,
                                       const ScanOptions& scan) {
    return read_nodes_as_text(loaded, error, text_path, scan,
                              [](const NodeTable& table) { return !has_node_data_references(table); });
}

DocumentBake bake_document(UnparsedDocument& loaded, BakeInput input, const BakeOptions& options) {
    DocumentBake out;
    if (!input.in_text) {
        out.result = bake_transforms(loaded.doc, options);
        return out;
    }
    NodeChanges changes;
    const MemberSpan* nodes = input.spans.top_level_member("nodes");
    const std::string_view text = without_bom(loaded.text);
    // With more than one thread the nodes are edited while the vertex data is made: for
    // 100,000 one-triangle nodes, 35 ms of a 450 ms bake otherwise spent after it.
    BakeOptions with = options;
    std::thread editor;
    std::optional<std::string> edited;
    struct JoinedAtEnd {
        std::thread& thread;
        ~JoinedAtEnd() {
            if (thread.joinable()) thread.join();
        }
    } joined{editor};  // also when the bake throws
    if (nodes && job_count(options.jobs) > 1)
        with.node_changes_known = [&](const NodeChanges& known) {
            try {
                editor = std::thread([&, known = &known] {
                    try {
                        edited = edited_nodes(text, input.spans, nodes->value, *known);
                    } catch (...) {  // out of memory: edited below, once the bake's is free
                        edited.reset();
                        keep_memory_reserve();
                    }
                });
            } catch (const std::system_error&) {  // no thread to be had: edited below
            }
        };
    out.result = bake_transforms(loaded.doc, input.table, with, changes);
    if (editor.joinable()) editor.join();
    if (out.result.ok && nodes) {
        out.nodes_text = edited ? std::move(edited) : edited_nodes(text, input.spans, nodes->value, changes);
        if (!out.nodes_text) {
            out.result.ok = false;
            out.result.errors.push_back("internal: a node of the text read otherwise the second time");
        }
    }
    // Writing reads neither the text nor the node table: freed now (a few large blocks),
    // their memory serves the output instead of fresh pages.
    loaded.text = std::string();
    return out;
}

}  // namespace shrt
