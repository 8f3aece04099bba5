// A node's local transform as glTF states it (§5.25): `matrix`, or any of `translation`,
// `rotation`, `scale`, or neither (identity).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "gltf/node_table.hpp"

#include "math/types.hpp"

namespace shrt {

enum class TransformSource { none, matrix, trs };

std::string_view transform_source_name(TransformSource source);

struct NodeTransform {
    TransformSource source = TransformSource::none;
    bool has_matrix = false;
    bool has_trs = false;  // both: invalid (NODE_MATRIX_TRS); the matrix is used
    mat4 matrix{1.0};      // the local matrix in effect
    // As written, defaults where absent (only meaningful when has_trs).
    vec3 translation{0.0};
    quat rotation{1, 0, 0, 0};  // not normalised
    vec3 scale{1.0};
};

// Reads and checks the members; `error` names the member, e.g. "matrix: expected 16
// numbers, got 12".
std::optional<NodeTransform> read_node_transform(const NodeRecord& node, std::string& error);
std::optional<NodeTransform> read_node_transform(const nlohmann::ordered_json& node, std::string& error);

// Writing transforms back. Numbers are written as computed, -0 as 0.
nlohmann::ordered_json quaternion_json(const quat& q);  // [x, y, z, w]
nlohmann::ordered_json matrix_json(const mat4& m);      // 16 numbers, column-major
// {"translation", "rotation", "scale"} with members equal to their default left out,
// exactly: a translation of 5e-6 is kept.
nlohmann::ordered_json trs_members(const vec3& translation, const quat& rotation, const vec3& scale);
// A sheared affine M as two TRS transforms, exactly (to rounding): outer T·R(U)·S(Σ) and
// inner R(Vᵀ), from the singular value decomposition of its linear part A = U·Σ·Vᵀ
// (math/svd3.hpp); a node carrying `inner` below one carrying `outer` is placed by M.
struct ShearSplit {
    nlohmann::ordered_json outer, inner;  // trs_members of each
};
ShearSplit split_shear(const mat4& m);

// The node with its transform members replaced by those of `transform`, placed where the
// first old transform member was (at the end if it had none), every other member in its
// place. Members are moved out of `node` (pass it moved when it is not needed again).
nlohmann::ordered_json with_transform(nlohmann::ordered_json node, const nlohmann::ordered_json& transform);

// with_transform(node, {}) in place: the node without its transform members.
void clear_transform(nlohmann::ordered_json& node);

}  // namespace shrt
