// The entry points: the scenes to bake, the plan, which nodes draw which mesh under which
// transform, then the Baker's accessors, the data the bake replaced dropped and the
// buffers repacked.
#include "ops/bake_transforms.hpp"

#include <algorithm>
#include <numeric>

#include "gltf/data_references.hpp"
#include "gltf/compressed_data.hpp"
#include "gltf/node_graph.hpp"
#include "gltf/repack_buffers.hpp"
#include "ops/bake_accessors.hpp"
#include "ops/bake_mesh_copies.hpp"
#include "ops/bake_node_changes.hpp"
#include "ops/bake_notes.hpp"
#include "ops/bake_plan.hpp"

namespace shrt {

namespace {

using json = nlohmann::ordered_json;
using namespace bake;

std::vector<int> scenes_to_bake(const json& doc, const BakeOptions& options, std::string& error) {
    const size_t count = doc.contains("scenes") && doc["scenes"].is_array() ? doc["scenes"].size() : 0;
    std::vector<int> all(count);
    std::iota(all.begin(), all.end(), 0);
    if (options.scene) {
        if (*options.scene < 0 || static_cast<size_t>(*options.scene) >= count) {
            error = "--scene " + std::to_string(*options.scene) + ": the file has " + std::to_string(count) +
                    (count == 1 ? " scene" : " scenes");
            return {};
        }
        return {*options.scene};
    }
    // A selection names the nodes to bake, in whichever scene they are.
    if (!options.all_scenes && !options.nodes && doc.contains("scene") && doc["scene"].is_number_unsigned() &&
        doc["scene"].get<uint64_t>() < count)
        return {doc["scene"].get<int>()};
    return all;
}

}  // namespace

BakeResult bake_transforms(Document& doc, const NodeTable& table, const BakeOptions& options, NodeChanges& changes) {
    BakeResult r;
    changes = NodeChanges();
    json& j = doc.json;
    std::string error;
    r.scenes = scenes_to_bake(j, options, error);
    if (!error.empty()) {
        r.ok = false;
        r.errors.push_back(error);
        return r;
    }
    const NodeGraph graph = build_node_graph(table);
    BakeScope scope{r.scenes, {}, options.keep};
    if (options.nodes) {
        std::vector<bool> matched(table.nodes.size());
        for (size_t i = 0; i < matched.size(); ++i) matched[i] = options.nodes->matches(i, table.nodes[i].name);
        if (std::find(matched.begin(), matched.end(), true) == matched.end()) {
            r.ok = false;
            r.nothing_selected = true;
            r.errors.push_back(no_match_message(*options.nodes));
            return r;
        }
        scope.selected = selected_subtrees(graph, matched);
    }
    BakePlan plan = plan_bake(j, table, graph, scope);
    if (!plan.errors.empty()) {
        r.ok = false;
        r.errors = std::move(plan.errors);
        return r;
    }

    // Which transform each mesh is drawn under: nullopt where it stays as it is.
    const size_t mesh_count = j.contains("meshes") && j["meshes"].is_array() ? j["meshes"].size() : 0;
    MeshUses uses(mesh_count);
    std::vector<std::optional<size_t>> new_mesh(plan.nodes.size());
    // Whether each mesh has its primitives, decided once however many nodes draw it.
    std::vector<int8_t> mesh_ok(mesh_count, -1);
    const json* all_meshes = mesh_count ? &j["meshes"] : nullptr;
    bool any_data = false;
    for (size_t i = 0; i < plan.nodes.size(); ++i) {
        const IndexMember& mesh = table.nodes[i].mesh;
        if (mesh.shape == IndexMember::Shape::absent) continue;
        if (mesh.shape != IndexMember::Shape::index || mesh.index >= mesh_count) {
            r.ok = false;
            r.errors.push_back("nodes[" + std::to_string(i) + "].mesh: not a mesh index");
            continue;
        }
        const size_t m = mesh.index;
        if (mesh_ok[m] < 0) {
            const json& one = (*all_meshes)[m];
            auto primitives = one.is_object() ? one.find("primitives") : one.end();
            mesh_ok[m] = primitives != one.end() && primitives->is_array();
        }
        if (!mesh_ok[m]) {
            r.ok = false;
            r.errors.push_back("meshes[" + std::to_string(m) + "]: primitives are required");
            continue;
        }
        uses[m].push_back({i, plan.mesh_of(plan.nodes[i])});
        any_data = any_data || plan.nodes[i].mesh >= 0;
    }
    if (!r.ok) return r;

    if (any_data) {
        for (const char* array : {"accessors", "bufferViews", "buffers"})
            if (!j.contains(array) || !j[array].is_array()) j[array] = json::array();
        const DataReferences before = count_data_references(j);
        Baker baker(doc, table, r, options);
        const std::vector<MeshWork> work = copy_meshes_per_transform(j["meshes"], uses, baker, new_mesh, r.meshes_added);
        node_changes_known(plan, new_mesh, options, changes);
        for (const MeshWork& w : work)
            if (!baker.plan_mesh(w.mesh, w.original, w.user, w.group)) {
                r.ok = false;
                return r;
            }
        if (!baker.make_all(options.jobs)) {
            r.ok = false;
            return r;
        }
        r.later = baker.take_later();
        r.meshes_baked = work.size();
        baker.finish();
        std::string why_not;
        if (!remove_orphaned_data(j, before, why_not))
            r.warnings.push_back("the data the bake replaced is kept in the file: " + why_not);
        forget_unused_compression(j);
        r.primitives_decompressed = baker.decompressed().size();
        if (!baker.decompressed().empty()) r.notes.push_back(decompressed_note(baker.decompressed()));
        if (!repack_buffers(doc, baker.buffers(), error)) {
            r.ok = false;
            r.errors.push_back(error);
            finish_later(r);  // a failure of the data made later comes first, as it would have
            return r;
        }
        for (const char* array : {"accessors", "bufferViews"})
            if (j[array].empty()) j.erase(array);
    }

    if (!any_data) node_changes_known(plan, new_mesh, options, changes);
    note_kept_transforms(plan, table, r);
    return r;
}

BakeResult bake_transforms(Document& doc, const BakeOptions& options) {
    NodeChanges changes;
    BakeResult r = bake_transforms(doc, node_table_from_json(doc.json), options, changes);
    if (!r.ok || changes.nodes.empty()) return r;  // the changes are known before a late failure
    apply_node_changes(doc.json["nodes"], changes);
    return r;
}

}  // namespace shrt
