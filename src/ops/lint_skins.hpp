// shrt lint's checks of skins (CLI.md): skin-bind-matrix, each joint's inverse bind
// matrix (not affine or singular: error; sheared or mirrored: warning), and
// skin-bind-pose, one skin's joints against its first at the rest pose. Inverse bind
// matrices that cannot be read are invalid-accessor findings, and those that hold NaN or
// infinity non-finite ones.
#pragma once

#include <optional>
#include <vector>

#include "gltf/document.hpp"
#include "gltf/node_graph.hpp"
#include "gltf/node_table.hpp"
#include "math/types.hpp"
#include "ops/lint_collector.hpp"

namespace shrt {

// skin-bind-pose: a joint's jointWorld · inverseBind differs from the first joint's when
// some entry of their upper three rows does by more than this times the largest absolute
// entry of those rows in the skin's world and inverse bind matrices (at least 1). Float
// data holds 6e-8 of its magnitude; this leaves room for some 80 roundings along a chain
// of joints, and is a hundredth of a millimetre on a skeleton of metres.
constexpr double kBindPoseTolerance = 1e-5;

// `graph` and `world` are those of `nodes` at the rest pose.
void lint_skins(const Document& doc, const NodeTable& nodes, const NodeGraph& graph,
                const std::vector<std::optional<mat4>>& world, LintCollector& out);

}  // namespace shrt
