// Float vertex data transformed for its role, a range at a time (the path nearly every
// attribute takes, and data made later), and the checks and messages every path shares.
#pragma once

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/accessor.hpp"
#include "math/vertex_transform.hpp"
#include "ops/bake_roles.hpp"

namespace shrt::bake {

// A float attribute as the ranged path reads it: its layout, that of its base values (a
// normal or tangent delta's; null for none), and how it transforms.
struct FloatSource {
    const AccessorLayout& layout;
    const AccessorLayout* base;
    const VertexTransform& transform;
    Role role;
    size_t accessor;  // named in messages
};

// What names the data in messages, asked for only when one is written.
using WhereText = std::function<std::string()>;

// Accessor min/max, per component, of the values as the buffer holds them (glTF 2.0
// §5.1.1: the float32 value, or the integer code), gathered over one or more ranges.
struct Bounds {
    explicit Bounds(size_t components)
        : lo(components, std::numeric_limits<double>::infinity()),
          hi(components, -std::numeric_limits<double>::infinity()) {}
    template <typename Stored>
    void extend(const std::vector<double>& values, Stored stored) {
        for (size_t i = 0; i < values.size(); i += lo.size())
            for (size_t c = 0; c < lo.size(); ++c) {
                const double v = stored(values[i + c]);
                lo[c] = std::min(lo[c], v);
                hi[c] = std::max(hi[c], v);
            }
    }
    // The same for `n` float32 values as encode_floats_into wrote them, which are what
    // the buffer will hold: nothing to round, and the bounds kept in locals. Rows of up
    // to 4 (the vertex data a bake transforms has 3 or 4 components).
    void extend_floats(const char* bytes, size_t n) {
        const size_t k = lo.size();
        std::array<double, 4> l{}, h{};
        std::copy(lo.begin(), lo.end(), l.begin());
        std::copy(hi.begin(), hi.end(), h.begin());
        for (size_t i = 0; i < n; i += k)
            for (size_t c = 0; c < k; ++c) {
                const double v = float_at(bytes, i + c);
                l[c] = std::min(l[c], v);
                h[c] = std::max(h[c], v);
            }
        std::copy(l.begin(), l.begin() + k, lo.begin());
        std::copy(h.begin(), h.begin() + k, hi.begin());
    }
    static double float_at(const char* bytes, size_t i) {
        float f;
        std::memcpy(&f, bytes + i * sizeof f, sizeof f);
        return f;
    }
    // Built as vectors and then moved in: json::array() and push_back allocated four
    // times an array, 100,000 times in a bake of 50,000 one-triangle meshes.
    void set(nlohmann::ordered_json& min_out, nlohmann::ordered_json& max_out) const {
        nlohmann::ordered_json::array_t min, max;
        min.reserve(lo.size());
        max.reserve(hi.size());
        for (size_t c = 0; c < lo.size(); ++c) {
            min.emplace_back(lo[c] + 0.0);
            max.emplace_back(hi[c] + 0.0);
        }
        min_out = std::move(min);
        max_out = std::move(max);
    }
    std::vector<double> lo, hi;
};

inline size_t float_size(const AccessorLayout& layout) {
    return layout.count * static_cast<size_t>(layout.components) * sizeof(float);
}

// The float32 bytes of `s` transformed, a few thousand elements at a time: the doubles
// stay in cache and each output byte is written once. `bounds`, unless null, gathers
// their min/max. False, with `error`, for data that cannot be baked; `where()` names
// the attribute in messages. Reads only `buffers` and `s`: data made later
// (Baker::make_all) is made by it while the output is written.
bool make_floats(BufferCache& buffers, const FloatSource& s, Bounds* bounds, const WhereText& where,
                 std::shared_ptr<char[]>& out, std::string& error, std::vector<std::string>& warnings);

// The first element of `values` (rows of `components`) with a component `bad` holds.
template <typename Bad>
std::optional<size_t> first_element(const std::vector<double>& values, size_t components, Bad bad) {
    for (size_t i = 0; i < values.size(); ++i)
        if (bad(values[i])) return i / components;
    return std::nullopt;
}

// NaN or infinity in the input: it cannot be transformed into anything meaningful, nor
// bounded by min/max, and is refused, as lint's non-finite check reports it.
bool non_finite(double v);

// Once transformed, what a float cannot hold: past its range (a huge scale), or NaN (a
// normal matrix that overflowed). Integer data that no longer fits its type is written
// as float, so this is the limit for every type.
bool past_float(double v);

std::string past_float_error(const std::string& where, size_t accessor, size_t element);
std::string non_finite_error(const std::string& where, size_t accessor, size_t element);

// `values` transformed for `role` under `t` (`base`: the base vectors of a normal or
// tangent delta, empty for none); how many were left as they were.
size_t transform_values(const VertexTransform& t, Role role, const std::vector<double>& base,
                        std::vector<double>& values);

void warn_zero_length(std::vector<std::string>& warnings, const WhereText& where, Role role, size_t skipped,
                      size_t count);

}  // namespace shrt::bake
