// The scene the bake tests run on (tests/data/bake.gltf, written by make_test_scenes and
// built in memory by the unit tests): every case CONVENTIONS §5 and the bake issue name.
//
// Scene 0 (default), roots 0, 3–12:
//   0 Root (TRS: translation, 30° about y, scale 1,2,1) → 1 Mid (sheared matrix) → 2 Leaf
//     (90° about z) draws Quad: three levels that do not commute.
//   3 MirrorX (scale -1,1,1) draws Quad too: a mesh shared by a mirrored and a plain node.
//   4 MirrorY draws Strip (TRIANGLE_STRIP, no indices); 5 MirrorZ draws Fan (TRIANGLE_FAN,
//     uint8 indices).
//   6 QuantMirror (scale -1,1,1) and 7 QuantTurn (40° about x) draw Quantized: int16
//     positions, int8 normalized normals, int16 normalized tangents (KHR_mesh_quantization);
//     the mirror keeps every value integral, the turn does not.
//   8 Morph (translation, scale 1,3,0.5) draws Morph: a target with POSITION, NORMAL and
//     TANGENT deltas.
//   9 Zero (scale 1,0,1) draws Quad: normals that map to zero length.
//   10 Lines (mirror) draws Lines (LINES): winding does not apply.
//   11 Sparse (translation) draws SparseQuad: POSITION with sparse substitution.
//   12 Spin (animated rotation) → 13 UnderSpin (scale 2) draws Quad.
// Scene 1: 14 Elsewhere (translation) draws Quad, outside the default scene.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace shrt::test {

struct BuiltScene {
    nlohmann::ordered_json json;  // its buffer 0 has no uri yet
    std::string bin;
};

BuiltScene build_bake_scene();

}  // namespace shrt::test
