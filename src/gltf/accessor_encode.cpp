#include "gltf/accessor_encode.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "gltf/accessor.hpp"

namespace shrt {
namespace {

struct Range {
    double lo, hi, scale;  // integer range and the normalized divisor
};

Range range_of(int component_type) {
    switch (component_type) {
        case 5120: return {-128, 127, 127};
        case 5121: return {0, 255, 255};
        case 5122: return {-32768, 32767, 32767};
        case 5123: return {0, 65535, 65535};
        case 5125: return {0, 4294967295.0, 4294967295.0};
        default: return {0, 0, 0};
    }
}

// The stored integer for a value that fits.
double to_integer(double value, const Range& r, bool normalized) {
    return normalized ? std::round(value * r.scale) : value;
}

}  // namespace

bool values_fit(const std::vector<double>& values, int component_type, bool normalized) {
    if (component_type == 5126) return true;
    const Range r = range_of(component_type);
    for (double v : values) {
        if (!std::isfinite(v)) return false;
        if (normalized) {
            if (v < (r.lo < 0 ? -1.0 : 0.0) || v > 1.0) return false;
        } else if (v != std::nearbyint(v) || v < r.lo || v > r.hi) {
            return false;
        }
    }
    return true;
}

double buffer_value(double value, int component_type, bool normalized) {
    if (component_type == 5126) return static_cast<float>(value);
    return to_integer(value, range_of(component_type), normalized);
}

namespace {

// The switch on the component type is outside the loop: this is the inner loop of every
// bake. Values are doubles (vertex data) or uint32 (indices, which always fit).
template <typename T, typename V>
void encode_all(const std::vector<V>& values, const Range& r, bool normalized, char* p) {
    for (V v : values) {
        T c;
        if constexpr (std::is_floating_point_v<T>)
            c = static_cast<T>(v);
        else
            c = static_cast<T>(to_integer(static_cast<double>(v), r, normalized));
        std::memcpy(p, &c, sizeof c);
        p += sizeof c;
    }
}

template <typename V>
void encode_typed(const std::vector<V>& values, int component_type, bool normalized, char* p) {
    const Range r = range_of(component_type);
    switch (component_type) {
        case 5120: encode_all<int8_t>(values, r, normalized, p); break;
        case 5121: encode_all<uint8_t>(values, r, normalized, p); break;
        case 5122: encode_all<int16_t>(values, r, normalized, p); break;
        case 5123: encode_all<uint16_t>(values, r, normalized, p); break;
        case 5125: encode_all<uint32_t>(values, r, normalized, p); break;
        default: encode_all<float>(values, r, normalized, p); break;
    }
}

}  // namespace

void encode_values_into(const std::vector<double>& values, int component_type, bool normalized, char* out) {
    encode_typed(values, component_type, normalized, out);
}

std::string encode_values(const std::vector<double>& values, int component_type, bool normalized) {
    std::string out(values.size() * component_size(component_type), '\0');
    encode_typed(values, component_type, normalized, out.data());
    return out;
}

bool encode_floats_into(const double* values, size_t n, char* out) {
    unsigned bad = 0;
    for (size_t i = 0; i < n; ++i) {
        const float f = static_cast<float>(values[i]);
        bad |= !(std::fabs(f) <= std::numeric_limits<float>::max());
        std::memcpy(out + i * sizeof f, &f, sizeof f);
    }
    return bad == 0;
}

std::string encode_indices(const std::vector<uint32_t>& indices, int component_type) {
    std::string out(indices.size() * component_size(component_type), '\0');
    encode_indices_into(indices, component_type, out.data());
    return out;
}

void encode_indices_into(const std::vector<uint32_t>& indices, int component_type, char* out) {
    encode_typed(indices, component_type, false, out);
}

}  // namespace shrt
