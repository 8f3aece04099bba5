// bake --keep: what a node that gives up its transform keeps of it (its translation, or
// its translation and rotation), and what goes into its mesh and its children instead.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "math/types.hpp"

namespace shrt {

enum class BakeKeep : uint8_t { none, translation, translation_rotation };

std::optional<BakeKeep> parse_bake_keep(std::string_view text);  // none, translation, translation,rotation

// E = K·B: K what the node keeps, T (E's translation) or T·R (R of E's decomposition,
// CONVENTIONS §3, so that B = Rᵀ·A is the shear and scale H·S to rounding), B what its mesh
// and children take. A B within rounding of the identity (a rigid E, whose decomposition leaves a scale
// of 1 ± a few ulps) is the identity, so that a mesh under rigid nodes is not copied per
// node for noise.
struct KeptTrs {
    vec3 translation{0.0};
    quat rotation{1, 0, 0, 0};
};
struct KeepSplit {
    bool keeps = false;  // K is not the identity
    KeptTrs kept;        // K
    mat4 baked{1.0};     // B
};
KeepSplit split_for_keep(const mat4& e, BakeKeep keep);

}  // namespace shrt
