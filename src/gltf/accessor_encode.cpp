#include "gltf/accessor_encode.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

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

std::string encode_values(const std::vector<double>& values, int component_type, bool normalized) {
    const int size = component_size(component_type);
    std::string out(values.size() * size, '\0');
    const Range r = range_of(component_type);
    char* p = out.data();
    for (double v : values) {
        switch (component_type) {
            case 5120: {
                int8_t c = static_cast<int8_t>(to_integer(v, r, normalized));
                std::memcpy(p, &c, 1);
                break;
            }
            case 5121: {
                uint8_t c = static_cast<uint8_t>(to_integer(v, r, normalized));
                std::memcpy(p, &c, 1);
                break;
            }
            case 5122: {
                int16_t c = static_cast<int16_t>(to_integer(v, r, normalized));
                std::memcpy(p, &c, 2);
                break;
            }
            case 5123: {
                uint16_t c = static_cast<uint16_t>(to_integer(v, r, normalized));
                std::memcpy(p, &c, 2);
                break;
            }
            case 5125: {
                uint32_t c = static_cast<uint32_t>(to_integer(v, r, normalized));
                std::memcpy(p, &c, 4);
                break;
            }
            default: {
                float c = static_cast<float>(v);
                std::memcpy(p, &c, 4);
                break;
            }
        }
        p += size;
    }
    return out;
}

}  // namespace shrt
