// Wavefront OBJ statements under an affine transform M = [A t] (CONVENTIONS §5), one line
// at a time, so a file of any size can be rewritten in pieces:
// - `v x y z [w] [r g b]`: (x, y, z) becomes A·(x, y, z) + w·t, the homogeneous product
//   M·(x, y, z, w) with w = 1 when absent; w' = w, so w and the colours are kept as
//   written.
// - `vn x y z`: normalize(N·n), N = sign(det A)·cof(A); a normal that maps to zero length
//   (a zero scale) is left as it was and counted.
// - `f a b c ...`: when det A < 0, `f a ... c b` (the first vertex stays, the others are
//   reversed), each v/vt/vn group moved whole.
// Only the numbers change: the keyword, the spaces or tabs between tokens, a trailing
// `# comment` and the line ending stay byte for byte, and every other statement (vt, vp,
// l, p, o, g, s, usemtl, mtllib, comments, unknown ones, blank lines) is copied as it
// is. No line is added or removed, so indices (negative ones too) keep their meaning.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "io/parallel_lines.hpp"
#include "math/types.hpp"

namespace shrt {

struct ObjCounts {
    uint64_t vertices = 0;        // v lines rewritten
    uint64_t normals = 0;         // vn lines rewritten
    uint64_t faces_reversed = 0;  // f lines whose order was reversed
    uint64_t zero_normals = 0;    // vn lines left as they were: zero length after N
    ObjCounts& operator+=(const ObjCounts& o);
};

class ObjLineTransform {
public:
    // `m` must be affine (bottom row 0 0 0 1). `precision` 0 writes each number as the
    // shortest text that reads back as the same float32 as the double result (OBJ
    // readers read floats); 1 to 17 writes that many significant digits of the double.
    ObjLineTransform(const mat4& m, int precision);

    // Rewrites whole lines, appending to `out`; the first malformed v or vn line (wrong
    // count, not a number) is reported with its line number within `lines`.
    ChunkOutcome rewrite(std::string_view lines, std::string& out, ObjCounts& counts) const;

private:
    mat3 a_;
    vec3 t_;
    mat3 normal_;
    bool reverse_faces_;
    int precision_;
};

}  // namespace shrt
