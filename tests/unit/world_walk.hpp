// World matrices of a glTF document by walking each node's parents directly: an oracle
// independent of NodeGraph and of the operations under test.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/node_transform.hpp"

namespace shrt::test {

inline std::vector<mat4> walk_world_matrices(const nlohmann::ordered_json& doc) {
    using json = nlohmann::ordered_json;
    size_t n = doc["nodes"].size();
    std::vector<int> parent(n, -1);
    for (size_t i = 0; i < n; ++i)
        for (const json& c : doc["nodes"][i].value("children", json::array())) parent[c.get<int>()] = static_cast<int>(i);
    std::vector<mat4> world(n);
    for (size_t i = 0; i < n; ++i) {
        std::string error;
        mat4 m(1.0);
        for (int k = static_cast<int>(i); k >= 0; k = parent[k]) m = read_node_transform(doc["nodes"][k], error)->matrix * m;
        world[i] = m;
    }
    return world;
}

}  // namespace shrt::test
