// Random glTF documents for the tests that hold a text path to its tree path (rewrite,
// flatten): nodes of random members in random order, chained by "children", some
// sheared, mirrored, singular or not affine, some named n0, n1, ...; a scene, and now and
// then a skin and an animation naming nodes.
#pragma once

#include <nlohmann/json.hpp>

#include "math/compose.hpp"
#include "test_support.hpp"

namespace shrt::test {

using json = nlohmann::ordered_json;

// A node of random members in random order; its matrix from random TRS, some sheared,
// mirrored, flattened or not affine.
inline json random_node(Random& rng, int index, int count) {
    std::vector<std::pair<std::string, json>> members;
    if (rng.coin()) members.push_back({"name", "n" + std::to_string(index)});
    if (rng.integer(0, 3) == 0) members.push_back({"mesh", rng.integer(0, 3)});
    if (rng.integer(0, 7) == 0) members.push_back({"camera", 0});
    if (rng.integer(0, 7) == 0) members.push_back({"weights", json::array({0.5, 0.25})});
    const int ext = rng.integer(0, 7);
    if (ext == 0) members.push_back({"extensions", json{{"KHR_lights_punctual", {{"light", 0}}}}});
    if (ext == 1)
        members.push_back({"extensions", json{{"EXT_mesh_gpu_instancing", {{"attributes", json::object()}}},
                                              {"OTHER_vendor", {{"k", 1}}}}});
    if (ext == 2) members.push_back({"extensions", 5});
    if (ext == 3) members.push_back({"extensions", json::object()});
    if (index + 1 < count && rng.coin()) members.push_back({"children", json::array({index + 1})});
    const int kind = rng.integer(0, 9);
    if (kind < 7) {
        vec3 s(rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2));
        if (kind == 1) s.y = -s.y;
        if (kind == 2) s.z = 0;
        Shear h;
        if (kind == 3) h.xy = rng.uniform(-0.5, 0.5);
        mat4 m = compose(vec3(rng.uniform(-9, 9), rng.uniform(-9, 9), rng.uniform(-9, 9)), rng.rotation_matrix(), h, s);
        if (kind == 4) m = mat4(1.0);
        json a = json::array();
        for (int i = 0; i < 16; ++i) a.push_back(m[i / 4][i % 4]);
        if (kind == 5) a[3] = 0.25;  // not affine
        members.push_back({"matrix", a});
        if (kind == 6) members.push_back({"translation", json::array({1, 2, 3})});  // both
    } else if (kind == 7) {
        members.push_back({"translation", json::array({rng.uniform(-1, 1), 0.5, 2})});
        members.push_back({"rotation", json::array({0, 0, 0, 1})});
    }
    const int extras = rng.integer(0, 5);
    if (extras < 2) members.push_back({"extras", json{{"note", "x"}, {"v", json::array({1.5, -0.0})}}});
    if (extras == 2) members.push_back({"extras", json::array({1})});
    for (size_t i = members.size(); i > 1; --i) std::swap(members[i - 1], members[rng.integer(0, static_cast<int>(i) - 1)]);
    json node = json::object();
    for (auto& [key, value] : members) node[key] = value;
    return node;
}

inline json random_document(Random& rng) {
    json doc = {{"asset", {{"version", "2.0"}}}};
    const int count = rng.integer(0, 12);
    json nodes = json::array();
    for (int i = 0; i < count; ++i) nodes.push_back(random_node(rng, i, count));
    doc["nodes"] = nodes;
    doc["scenes"] = json::array({json{{"nodes", json::array({0})}}});
    if (rng.coin()) doc["buffers"] = json::array({json{{"byteLength", 4}}});
    if (count > 0 && rng.integer(0, 3) == 0)
        doc["skins"] = json::array({json{{"joints", json::array({rng.integer(0, count - 1)})}}});
    if (count > 0 && rng.coin()) {
        json channels = json::array();
        for (const char* path : {"translation", "weights"})
            channels.push_back({{"sampler", 0}, {"target", {{"node", rng.integer(0, count - 1)}, {"path", path}}}});
        doc["animations"] = json::array({json{{"channels", channels}}});
    }
    return doc;
}

}  // namespace shrt::test
