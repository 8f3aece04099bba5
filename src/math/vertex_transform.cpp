#include "math/vertex_transform.hpp"

#include <cmath>

#include "math/decompose.hpp"
#include "math/normal_matrix.hpp"

namespace shrt {
namespace {

vec3 load3(const std::vector<double>& v, size_t i, size_t stride) {
    return vec3(v[i * stride], v[i * stride + 1], v[i * stride + 2]);
}

void store3(std::vector<double>& v, size_t i, size_t stride, const vec3& x) {
    v[i * stride] = x.x;
    v[i * stride + 1] = x.y;
    v[i * stride + 2] = x.z;
}

// Δ' = F·Δ / |F·base| for each delta; F·base of zero length leaves the delta.
size_t transform_deltas_by_base(const mat3& f, const std::vector<double>& base, size_t base_stride,
                                std::vector<double>& deltas) {
    size_t skipped = 0;
    const size_t n = deltas.size() / 3;
    for (size_t i = 0; i < n; ++i) {
        const double len = (i + 1) * base_stride <= base.size() ? glm::length(f * load3(base, i, base_stride)) : 0.0;
        if (!(len > 0.0) || !std::isfinite(len)) {
            ++skipped;
            continue;
        }
        store3(deltas, i, 3, f * load3(deltas, i, 3) / len);
    }
    return skipped;
}

}  // namespace

VertexTransform vertex_transform(const mat4& m) {
    VertexTransform t;
    t.m = m;
    t.a = mat3(m);
    t.normal = normal_matrix(t.a);
    t.det = determinant3(t.a);
    return t;
}

void transform_positions(const VertexTransform& t, std::vector<double>& values) {
    const vec3 offset(t.m[3]);
    for (size_t i = 0, n = values.size() / 3; i < n; ++i) store3(values, i, 3, t.a * load3(values, i, 3) + offset);
}

void transform_position_deltas(const VertexTransform& t, std::vector<double>& values) {
    for (size_t i = 0, n = values.size() / 3; i < n; ++i) store3(values, i, 3, t.a * load3(values, i, 3));
}

size_t transform_normals(const VertexTransform& t, std::vector<double>& values) {
    size_t skipped = 0;
    for (size_t i = 0, n = values.size() / 3; i < n; ++i) {
        vec3 v = load3(values, i, 3);
        if (transform_normal(t.normal, v))
            store3(values, i, 3, v);
        else
            ++skipped;
    }
    return skipped;
}

size_t transform_tangents(const VertexTransform& t, std::vector<double>& values) {
    size_t skipped = 0;
    for (size_t i = 0, n = values.size() / 4; i < n; ++i) {
        vec4 v(values[4 * i], values[4 * i + 1], values[4 * i + 2], values[4 * i + 3]);
        if (!transform_tangent(t.a, t.det, v)) {
            ++skipped;
            continue;
        }
        for (int c = 0; c < 4; ++c) values[4 * i + c] = v[c];
    }
    return skipped;
}

size_t transform_normal_deltas(const VertexTransform& t, const std::vector<double>& base, std::vector<double>& deltas) {
    return transform_deltas_by_base(t.normal, base, 3, deltas);
}

size_t transform_tangent_deltas(const VertexTransform& t, const std::vector<double>& base, std::vector<double>& deltas) {
    return transform_deltas_by_base(t.a, base, 4, deltas);
}

}  // namespace shrt
