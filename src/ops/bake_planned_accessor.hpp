// An accessor the bake makes: what it is made from (decided while walking the meshes),
// then its bytes and members (made on a worker thread), written into the document in
// order.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "math/triangle_winding.hpp"
#include "ops/bake_roles.hpp"
#include "ops/bake_where.hpp"

namespace shrt::bake {

struct Made {
    size_t accessor = 0;  // its index, reserved while walking
    Where where;          // for messages: the attribute, or the primitive whose faces turn
    // Vertex attributes: `source` transformed for `role` under `group`; `base`, for a
    // normal or tangent delta, the accessor of its base values (-1 for none).
    bool indices = false;
    size_t source = 0;
    Role role = Role::position;
    int64_t base = -1;
    size_t group = 0;
    // Reversed faces: of accessor `source` when `indexed`, else of `count` vertices; or,
    // without `reverse`, the indices copied as they are (a Draco primitive's).
    bool indexed = false;
    size_t count = 0;
    int mode = kModeTriangles;
    bool reverse = true;
    // The result.
    std::string error;
    std::vector<std::string> warnings;
    std::string bytes;
    // Or, for float data, bytes made in place: a string would be zeroed before it is
    // written (40 MB written twice in a 1,000,000-vertex bake).
    std::shared_ptr<char[]> floats;
    size_t floats_size = 0;
    bool later = false;  // made while the output is written (Baker::make_all)
    uint64_t stride = 0;
    int type = 5126;
    bool promoted = false;
    size_t elements = 0;
    nlohmann::ordered_json min, max;
};

}  // namespace shrt::bake
