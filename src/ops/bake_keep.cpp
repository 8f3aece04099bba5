#include "ops/bake_keep.hpp"

#include <cmath>

#include "math/compose.hpp"
#include "math/decompose.hpp"

namespace shrt {
namespace {

// A decomposition's rounding: scale and shear of a rigid matrix come out within a few ulps
// of 1 and 0; anything a real transform means is far above.
constexpr double kRoundingOfIdentity = 1e-14;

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
        const Decomposition d = decompose(e);
        s.kept.rotation = d.quaternion;
        const mat3 hs = compose_linear(mat3(1.0), d.shear, d.scale);
        s.baked = near_identity(hs) ? mat4(1.0) : affine(hs, vec3(0.0));
    }
    s.keeps = s.kept.translation != vec3(0.0) || s.kept.rotation != quat(1, 0, 0, 0);
    return s;
}

}  // namespace shrt
