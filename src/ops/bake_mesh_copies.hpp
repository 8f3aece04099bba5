// Meshes drawn under several transforms: one mesh a distinct transform, copied where the
// original is taken, and the work of baking each.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "math/types.hpp"
#include "ops/bake_accessors.hpp"

namespace shrt::bake {

// A mesh to bake: meshes[mesh], which is meshes[original] or a copy of it, under
// transform group `group`.
struct MeshWork {
    size_t mesh, original, group;
    size_t user;  // the first node drawing it, named in messages
};

// Each node that draws meshes[m], with the transform it is drawn under (null where the
// mesh stays as it is), in node order.
using MeshUses = std::vector<std::vector<std::pair<size_t, const mat4*>>>;

// The first (or the untouched) users keep the mesh, each further transform gets a copy,
// appended to `meshes`; `new_mesh[node]` is set for each node that draws a copy. Copies
// are made before any primitive is rewritten so that they start from the original data.
// Transform groups are numbered by `baker`.
std::vector<MeshWork> copy_meshes_per_transform(nlohmann::ordered_json& meshes, const MeshUses& uses, Baker& baker,
                                                std::vector<std::optional<size_t>>& new_mesh, size_t& meshes_added);

}  // namespace shrt::bake
