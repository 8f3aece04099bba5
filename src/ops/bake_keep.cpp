#include "ops/bake_keep.hpp"

#include <cmath>

#include "math/compose.hpp"
#include "math/decompose.hpp"

namespace shrt {
namespace {

// A decomposition's rounding: scale and shear of a rigid matrix come out within a few ulps
// of 1 and 0; anything a real transform means is far above.
constexpr double kRoundingOfIdentity = 1e-14;
// A decomposition that gives its matrix back to rounding; one that does not misses by far
// more (a column folded onto another: by the column's length).
constexpr double kExactReconstruction = 1e-12;

bool near_identity(const mat3& a) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::fabs(a[c][r] - (c == r ? 1.0 : 0.0)) > kRoundingOfIdentity) return false;
    return true;
}

}  // namespace

std::optional<BakeKeep> parse_bake_keep(std::string_view text) {
    if (text == "none") return BakeKeep::none;
    if (text == "translation") return BakeKeep::translation;
    if (text == "translation,rotation") return BakeKeep::translation_rotation;
    return std::nullopt;
}

KeepSplit split_for_keep(const mat4& e, BakeKeep keep) {
    KeepSplit s;
    s.baked = e;
    if (keep == BakeKeep::none) return s;
    s.kept.translation = translation_part(e);
    s.baked[3] = vec4(0, 0, 0, 1);
    if (keep == BakeKeep::translation_rotation) {
        // B = H·S of the decomposition where T·R·H·S gives E back (its zeros exact, so the
        // vertex data gains no rounding noise), else Rᵀ·A with R as the node will hold it:
        // where T·R·H·S has no exact form (a zero scale under a column that is not
        // negligible, CONVENTIONS §3.5) K·B is still E.
        const Decomposition d = decompose(e);
        s.kept.rotation = d.quaternion;
        // A rotation within rounding of none is none (B then carries the rounding): what a
        // shear and scale handed down leave in a node without a rotation of its own.
        const quat& q = s.kept.rotation;
        const bool no_rotation = std::fabs(q.x) <= kRoundingOfIdentity && std::fabs(q.y) <= kRoundingOfIdentity &&
                                 std::fabs(q.z) <= kRoundingOfIdentity;
        if (no_rotation) s.kept.rotation = quat(1, 0, 0, 0);
        const mat3 rest = no_rotation ? linear_part(e)
                          : reconstruction_error(e, d) <= kExactReconstruction
                              ? compose_linear(mat3(1.0), d.shear, d.scale)
                              : glm::transpose(glm::mat3_cast(s.kept.rotation)) * linear_part(e);
        s.baked = near_identity(rest) ? mat4(1.0) : affine(rest, vec3(0.0));
    }
    s.keeps = s.kept.translation != vec3(0.0) || s.kept.rotation != quat(1, 0, 0, 0);
    return s;
}

}  // namespace shrt
