#include "ops/bake_mesh_copies.hpp"

namespace shrt::bake {

std::vector<MeshWork> copy_meshes_per_transform(nlohmann::ordered_json& meshes, const MeshUses& uses, Baker& baker,
                                                std::vector<std::optional<size_t>>& new_mesh, size_t& meshes_added) {
    std::vector<MeshWork> work;
    const size_t mesh_count = uses.size();
    size_t transformed_uses = 0;
    for (const auto& users : uses)
        for (const auto& use : users) transformed_uses += use.second != nullptr;
    baker.expect_groups(transformed_uses);
    // Each group's place among the current mesh's distinct transforms, valid where its
    // stamp is that mesh (groups are numbered densely, across meshes).
    std::vector<std::pair<size_t, size_t>> slot;  // group → (mesh + 1, place)
    // The current mesh's distinct transforms (transform groups) in order of first use,
    // with the first user and the mesh baked for them, and each use's place among them:
    // flat and kept from mesh to mesh, where a list of users for each was 50,000
    // allocations in a 100,000-node bake.
    struct Distinct {
        size_t group, user, target;
    };
    std::vector<Distinct> distinct;
    std::vector<size_t> place;
    for (size_t m = 0; m < mesh_count; ++m) {
        distinct.clear();
        place.assign(uses[m].size(), 0);
        bool original_taken = false;  // by a user that leaves the mesh as it is
        for (size_t u = 0; u < uses[m].size(); ++u) {
            const auto& [node, transform] = uses[m][u];
            if (!transform) {
                original_taken = true;
                continue;
            }
            const size_t group = baker.group_of(*transform);
            if (group >= slot.size()) slot.resize(group + 1, {0, 0});
            if (slot[group].first != m + 1) {
                slot[group] = {m + 1, distinct.size()};
                distinct.push_back({group, node, m});
            }
            place[u] = slot[group].second;
        }
        for (Distinct& d : distinct) {
            if (original_taken) {
                meshes.push_back(meshes[m]);
                d.target = meshes.size() - 1;
                ++meshes_added;
            }
            original_taken = true;
            work.push_back({d.target, m, d.group, d.user});
        }
        for (size_t u = 0; u < uses[m].size(); ++u)
            if (uses[m][u].second && distinct[place[u]].target != m) new_mesh[uses[m][u].first] = distinct[place[u]].target;
    }
    return work;
}

}  // namespace shrt::bake
