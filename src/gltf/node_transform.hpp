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

}  // namespace shrt
