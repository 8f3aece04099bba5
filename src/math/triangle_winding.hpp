// Reversing the winding of triangle primitives, for transforms with a negative determinant
// (CONVENTIONS §5). Modes are glTF's (§3.7.2.1): 4 TRIANGLES, 5 TRIANGLE_STRIP, 6 TRIANGLE_FAN.
#pragma once

#include <cstdint>
#include <vector>

namespace shrt {

constexpr int kModeTriangles = 4, kModeTriangleStrip = 5, kModeTriangleFan = 6;

inline bool is_triangle_mode(int mode) { return mode >= kModeTriangles && mode <= kModeTriangleFan; }

// The faces of a triangle primitive as a TRIANGLES index list with every face reversed
// (2nd and 3rd vertex swapped). `indices` are the primitive's vertex indices in draw order
// (0, 1, 2, … for a non-indexed one). Strips and fans use repeated vertices to join
// runs; those degenerate triangles draw nothing and are left out of the list. An
// incomplete last triangle of a list is kept as it is. A list is reversed in the vector it
// is given (move it in: an index buffer is not copied).
std::vector<uint32_t> reversed_triangle_list(int mode, std::vector<uint32_t> indices);

}  // namespace shrt
