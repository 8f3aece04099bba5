#include "ops/bake_float_data.hpp"

#include <cmath>

#include "gltf/accessor_encode.hpp"
#include "ops/bake_where.hpp"

namespace shrt::bake {

namespace {

// Whether no value is NaN or infinite. No early exit, so that the loop vectorizes: it
// reads every value a bake transforms.
bool all_finite(const std::vector<double>& values) {
    unsigned bad = 0;
    for (double v : values) bad |= !(std::fabs(v) <= std::numeric_limits<double>::max());
    return bad == 0;
}

}  // namespace

bool make_floats(BufferCache& buffers, const FloatSource& s, Bounds* bounds, const WhereText& where,
                 std::shared_ptr<char[]>& out, std::string& error, std::vector<std::string>& warnings) {
    constexpr size_t kChunk = 4096;
    const size_t count = s.layout.count;
    const size_t components = static_cast<size_t>(s.layout.components);
    std::shared_ptr<char[]> bytes = std::make_shared_for_overwrite<char[]>(float_size(s.layout));
    std::vector<double> values, base_values;
    size_t skipped = 0;
    for (size_t first = 0; first < count; first += kChunk) {
        const size_t n = std::min(kChunk, count - first);
        if (!read_accessor_range(buffers, s.layout, first, n, values, error) ||
            (s.base && !read_accessor_range(buffers, *s.base, first, n, base_values, error)))
            return false;
        if (!all_finite(values)) {
            error = non_finite_error(where(), s.accessor, first + *first_element(values, components, non_finite));
            return false;
        }
        skipped += transform_values(s.transform, s.role, base_values, values);
        char* at = bytes.get() + first * components * sizeof(float);
        if (!encode_floats_into(values.data(), values.size(), at)) {
            error = past_float_error(where(), s.accessor, first + *first_element(values, components, past_float));
            return false;
        }
        if (bounds) bounds->extend_floats(at, values.size());
    }
    warn_zero_length(warnings, where, s.role, skipped, count);
    out = std::move(bytes);
    return true;
}

bool non_finite(double v) { return !std::isfinite(v); }

bool past_float(double v) { return !std::isfinite(static_cast<float>(v)); }

std::string past_float_error(const std::string& where, size_t accessor, size_t element) {
    return where + ": " + accessor_label(accessor) + " element " + std::to_string(element) +
           " does not fit a float once transformed, which cannot be baked";
}

std::string non_finite_error(const std::string& where, size_t accessor, size_t element) {
    return where + ": " + accessor_label(accessor) + " element " + std::to_string(element) +
           " holds NaN or infinity, which cannot be baked";
}

size_t transform_values(const VertexTransform& t, Role role, const std::vector<double>& base,
                        std::vector<double>& values) {
    switch (role) {
        case Role::position: transform_positions(t, values); return 0;
        case Role::position_delta: transform_position_deltas(t, values); return 0;
        case Role::normal: return transform_normals(t, values);
        case Role::tangent: return transform_tangents(t, values);
        case Role::normal_delta: return transform_normal_deltas(t, base, values);
        case Role::tangent_delta: return transform_tangent_deltas(t, base, values);
        case Role::copy: return 0;
    }
    return 0;
}

void warn_zero_length(std::vector<std::string>& warnings, const WhereText& where, Role role, size_t skipped,
                      size_t count) {
    if (skipped)
        warnings.push_back(where() + ": " + std::to_string(skipped) + " of " + std::to_string(count) + " " +
                           role_name(role) + " values map to zero length and were left as they were");
}

}  // namespace shrt::bake
