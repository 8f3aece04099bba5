// Baker's vertex attributes: each planned POSITION, NORMAL, TANGENT or target delta made
// from its source accessor, a range at a time for float data (bake_float_data.hpp) or
// read whole, checked, and encoded in its own type while the values fit it.
#include <utility>

#include "gltf/accessor_encode.hpp"
#include "ops/bake_accessors.hpp"
#include "ops/bake_float_data.hpp"

namespace shrt::bake {

namespace {

// The messages of bake_float_data.hpp, naming a planned accessor.
std::string past_float_error(const Made& m, size_t element) {
    return bake::past_float_error(m.where.text(), m.source, element);
}

std::string non_finite_error(const Made& m, size_t element) {
    return bake::non_finite_error(m.where.text(), m.source, element);
}

}  // namespace

// The layouts of float attributes that are not sparse, nearly every one, which are
// made a range at a time (make_floats); false for any other accessor, or one whose
// base is sparse, of another shape or shorter, or that does not check out:
// make_attribute reads those whole, which also reports what is wrong with them in its
// own order. `base` is null for no base.
bool Baker::float_layouts(const Made& m, const AccessorLayout*& layout, const AccessorLayout*& base) const {
    const std::optional<AccessorLayout>& l = layouts_.at(m.source);
    if (m.role == Role::copy || !l || l->sparse || l->component_type != 5126 || l->components != expected_components(m.role))
        return false;
    base = nullptr;
    if (m.base >= 0) {
        const std::optional<AccessorLayout>& b = layouts_.at(static_cast<size_t>(m.base));
        if (!b || b->sparse || b->count < l->count || b->components != (m.role == Role::normal_delta ? 3 : 4))
            return false;
        base = &*b;
    }
    layout = &*l;
    return true;
}

// The ranged path: bytes, warnings and bounds those of the whole path exactly
// (tests/unit/bake_ranged_read_test.cpp compares the two).
bool Baker::make_float_attribute(Made& m) {
    const AccessorLayout *layout, *base;
    if (!float_layouts(m, layout, base)) return false;
    const bool bounds = wants_bounds(m);
    Bounds range(static_cast<size_t>(layout->components));
    const FloatSource source{*layout, base, transforms_[m.group], m.role, m.source};
    if (!make_floats(buffers_, source, bounds ? &range : nullptr, [&m] { return m.where.text(); }, m.floats,
                     m.error, m.warnings))
        return true;
    m.type = 5126;
    m.floats_size = float_size(*layout);
    m.elements = layout->count;
    if (bounds && layout->count > 0) range.set(m.min, m.max);
    return true;
}

// Positions always carry min/max (glTF §3.7.2.1), other data when the input gave them.
bool Baker::wants_bounds(const Made& m) const {
    const json& source = std::as_const(doc_.json)["accessors"][m.source];
    return m.role == Role::position || m.role == Role::position_delta || source.contains("min") ||
           source.contains("max");
}

void Baker::make_attribute(Made& m) {
    if (!whole_attributes_ && make_float_attribute(m)) return;
    std::optional<AccessorData> data = read(m.source, m);
    if (!data) return;
    if (m.role != Role::copy && data->components != expected_components(m.role)) {
        m.error = m.where.text() + ": " + accessor_label(m.source) + " has " + std::to_string(data->components) +
                  " components, " + role_name(m.role) + " needs " + std::to_string(expected_components(m.role));
        return;
    }
    if (std::optional<size_t> bad = first_element(data->values, static_cast<size_t>(data->components), non_finite)) {
        m.error = non_finite_error(m, *bad);
        return;
    }
    std::optional<AccessorData> b;
    const bool delta = m.role == Role::normal_delta || m.role == Role::tangent_delta;
    if (delta && m.base >= 0 && !(b = read(static_cast<size_t>(m.base), m))) return;
    static const std::vector<double> none;
    const size_t skipped = transform_values(transforms_[m.group], m.role, b ? b->values : none, data->values);
    if (b && b->count < data->count) {
        m.error = m.where.text() + ": " + accessor_label(m.source) + " has more deltas than the primitive has vertices";
        return;
    }
    if (std::optional<size_t> bad = first_element(data->values, static_cast<size_t>(data->components), past_float)) {
        m.error = past_float_error(m, *bad);
        return;
    }
    warn_zero_length(m.warnings, [&m] { return m.where.text(); }, m.role, skipped, data->count);
    encode(m, *data, wants_bounds(m));
}

// The bytes of `data`, in its own component type while the values fit it, else as
// float; with min/max when `bounds`.
void Baker::encode(Made& m, const AccessorData& data, bool bounds) {
    m.type = data.component_type;
    bool normalized = data.normalized;
    if (!values_fit(data.values, m.type, normalized)) {
        m.warnings.push_back(m.where.text() + ": " + accessor_label(m.source) +
                             "'s values no longer fit component type " + std::to_string(m.type) +
                             (normalized ? " (normalized)" : "") + "; written as float");
        m.promoted = true;
        m.type = 5126;
        normalized = false;
    }
    const size_t size = static_cast<size_t>(component_size(m.type));
    const size_t element = size * data.components;
    const size_t stride = (element + 3) / 4 * 4;  // vertex attributes are 4-byte aligned (§3.6.2.4)
    m.bytes = encode_values(data.values, m.type, normalized);
    if (stride != element) {
        std::string padded(stride * data.count, '\0');
        for (size_t i = 0; i < data.count; ++i) padded.replace(i * stride, element, m.bytes, i * element, element);
        m.bytes = std::move(padded);
        m.stride = stride;
    }
    m.elements = data.count;
    if (bounds && data.count > 0) {
        Bounds range(static_cast<size_t>(data.components));
        range.extend(data.values, [&](double v) { return buffer_value(v, m.type, normalized); });
        range.set(m.min, m.max);
    }
}

}  // namespace shrt::bake
