// Facts about nodes that several operations need: which are animated, which are skin
// joints, and how to name a node in a message.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/node_graph.hpp"
#include "math/types.hpp"

namespace shrt {

// Nodes an animation moves in translation, rotation or scale (glTF requires TRS there).
std::set<int> animated_nodes(const nlohmann::ordered_json& doc);

// Nodes an animation targets by any path (morph weights too), by target.node or by a
// KHR_animation_pointer pointer "/nodes/N/...".
std::set<int> animation_target_nodes(const nlohmann::ordered_json& doc);

// Nodes a skin uses as joints or skeleton root.
std::set<int> joint_nodes(const nlohmann::ordered_json& doc);

// "nodes[3] \"Wheel.L\"": how every message names a node, as the other paths into the
// document ("meshes[0].primitives[1]") are named.
std::string node_label(int index, const nlohmann::ordered_json& node);
std::string node_label(int index, const std::optional<std::string>& name);

// World matrices, parent × local, for the nodes the graph can order and whose local
// matrix (and every ancestor's) is known; nullopt elsewhere.
std::vector<std::optional<mat4>> world_matrices(const NodeGraph& graph, const std::vector<std::optional<mat4>>& local);

}  // namespace shrt
