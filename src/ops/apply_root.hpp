// shrt apply's change to a glTF document: one transform M placed above everything each
// scene shows, exactly and without touching any existing node's transform.
//
// Each scene gets a root that carries M, with the scene's former roots as its children:
// a new node appended to `nodes` (so no index moves), or, when the scene has a single
// root that is the identity and nothing else refers to, that node itself (see
// free_identity_root). Scenes listing the same roots share one such root. M is written
// as translation/rotation/scale when its shear and its TRS reconstruction error are
// within the tolerance; a sheared M, which a glTF node matrix may not hold (it must be
// decomposable to TRS), takes two TRS nodes, outer T·R(U)·S(Σ) and inner R(Vᵀ) (the
// inner one may be the reused root). A non-affine M is refused. Nodes in no scene are
// left as they are (and listed in a warning); the rest of the document is untouched.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "math/decompose.hpp"
#include "math/types.hpp"

namespace shrt {

struct ApplyRootOptions {
    double shear_tolerance = 1e-6;  // CONVENTIONS §3.8
    ReflectionPolicy reflection = ReflectionPolicy::automatic;  // which scale axis carries a mirror
};

struct ApplyRootResult {
    bool ok = true;                     // false: invalid document (node graph, scenes) or M; write nothing
    std::vector<std::string> errors;    // with JSON paths
    std::vector<std::string> warnings;  // nodes in no scene, no scenes at all
    std::vector<int> carriers;          // per scene, its root now, carrying M (-1: the scene is empty)
    size_t added = 0;                   // nodes appended
    size_t reused = 0;                  // identity roots that took M (or its inner part)
    bool split = false;                 // M is sheared: two nodes carry it
};

ApplyRootResult apply_root(nlohmann::ordered_json& doc, const mat4& m, const ApplyRootOptions& options = {});

// Why node `index` cannot take M in place of a new parent, or "" when it can: it must be
// the identity (no transform, or one equal to the identity) and carry nothing (no mesh,
// camera, skin, weights or extensions), and nothing else may refer to it: no animation
// channel, no skin (joint or skeleton), no JSON pointer ("/nodes/INDEX..." as
// KHR_animation_pointer writes), no MSFT_lod list. Its name, extras and children are
// allowed.
std::string free_identity_root(const nlohmann::ordered_json& doc, int index);

}  // namespace shrt
