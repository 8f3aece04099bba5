#include "math/triangle_winding.hpp"

#include <cstddef>
#include <utility>

namespace shrt {
namespace {

void push_unless_degenerate(std::vector<uint32_t>& out, uint32_t a, uint32_t b, uint32_t c) {
    if (a == b || b == c || a == c) return;
    out.insert(out.end(), {a, b, c});
}

}  // namespace

std::vector<uint32_t> reversed_triangle_list(int mode, std::vector<uint32_t> v) {
    const std::size_t n = v.size();
    if (mode == kModeTriangles) {
        for (std::size_t i = 0; i + 2 < n; i += 3) std::swap(v[i + 1], v[i + 2]);
        return v;
    }
    std::vector<uint32_t> out;
    if (n < 3) return out;
    out.reserve(3 * (n - 2));
    for (std::size_t i = 0; i + 2 < n; ++i) {
        if (mode == kModeTriangleStrip) {
            // Drawn as (v_i, v_i+1, v_i+2) for even i and (v_i, v_i+2, v_i+1) for odd i.
            if (i % 2 == 0)
                push_unless_degenerate(out, v[i], v[i + 2], v[i + 1]);
            else
                push_unless_degenerate(out, v[i], v[i + 1], v[i + 2]);
        } else {
            // Drawn as (v_i+1, v_i+2, v_0).
            push_unless_degenerate(out, v[i + 1], v[0], v[i + 2]);
        }
    }
    return out;
}

}  // namespace shrt
