#include "text/transform_json.hpp"

#include <ostream>

#include "text/json_writer.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

std::string_view unit_name(AngleUnit unit) { return unit == AngleUnit::degrees ? "deg" : "rad"; }

void write_row(std::ostream& out, std::string_view label, const std::string& values) {
    constexpr size_t width = 22;
    out << label;
    for (size_t i = label.size(); i < width; ++i) out << ' ';
    out << values << '\n';
}


}  // namespace

void write_convention_json(JsonWriter& w, const Convention& c) {
    w.begin_object();
    w.key("order").begin_array(true);
    for (Sequence seq : c.orders) w.value(sequence_name(seq));
    w.end_array();
    w.key("frame").value(frame_name(c.frame));
    w.key("unit").value(unit_name(c.unit));
    w.key("reflection").value(reflection_policy_name(c.reflection));
    w.end_object();
}

void write_transform_json(JsonWriter& w, const TransformReport& r, const Convention& c) {
    const Decomposition& d = r.decomposition;
    auto numbers = [&w](std::initializer_list<double> values) {
        w.begin_array(true);
        for (double v : values) w.value(v);
        w.end_array();
    };
    if (!d.affine) {
        for (const char* name : {"translation", "rotation", "scale", "shear"}) w.key(name).null();
        w.key("bottom_row");
        numbers({d.bottom_row.x, d.bottom_row.y, d.bottom_row.z, d.bottom_row.w});
    } else {
        w.key("translation");
        numbers({d.translation.x, d.translation.y, d.translation.z});
        w.key("rotation").begin_object();
        w.key("quaternion");
        numbers({d.quaternion.x, d.quaternion.y, d.quaternion.z, d.quaternion.w});
        w.key("euler").begin_object();
        for (size_t i = 0; i < c.orders.size(); ++i) {
            vec3 a = r.euler[i].radians;
            w.key(sequence_name(c.orders[i]));
            numbers({angle_out(a.x, c.unit), angle_out(a.y, c.unit), angle_out(a.z, c.unit)});
        }
        w.end_object();
        w.end_object();
        w.key("scale");
        numbers({d.scale.x, d.scale.y, d.scale.z});
        w.key("shear").begin_object();
        w.key("xy").value(d.shear.xy);
        w.key("xz").value(d.shear.xz);
        w.key("yz").value(d.shear.yz);
        w.end_object();
    }
    w.key("determinant").value(d.determinant);
    w.key("reconstruction_error").value(r.reconstruction_error);  // NaN is written as null
    w.key("flags").begin_array(true);
    r.flags.for_each_name([&w](std::string_view name) { w.value(name); });
    w.end_array();
}

// The document forms are read back from the written text, so that there is one rendering.
json convention_json(const Convention& c) {
    std::string text;
    JsonWriter w(text);
    write_convention_json(w, c);
    return json::parse(text);
}

json transform_json(const TransformReport& r, const Convention& c) {
    std::string text;
    JsonWriter w(text);
    w.begin_object();
    write_transform_json(w, r, c);
    w.end_object();
    return json::parse(text);
}

void write_transform_text(std::ostream& out, const TransformReport& r, const Convention& c, int digits) {
    const Decomposition& d = r.decomposition;
    if (!d.affine) {
        const vec4& b = d.bottom_row;
        write_row(out, "bottom row", join_significant({b.x, b.y, b.z, b.w}, digits) + "  (not affine: no decomposition)");
    } else {
        const vec3& t = d.translation;
        const quat& q = d.quaternion;
        write_row(out, "translation", join_significant({t.x, t.y, t.z}, digits));
        write_row(out, "quaternion xyzw", join_significant({q.x, q.y, q.z, q.w}, digits));
        for (size_t i = 0; i < c.orders.size(); ++i) {
            vec3 a = r.euler[i].radians;
            std::string label = "euler " + sequence_name(c.orders[i]) + " (" + std::string(unit_name(c.unit)) + ")";
            write_row(out, label,
                      join_significant({angle_out(a.x, c.unit), angle_out(a.y, c.unit), angle_out(a.z, c.unit)}, digits) +
                          (r.euler[i].gimbal_lock ? "  gimbal lock" : ""));
        }
        write_row(out, "scale", join_significant({d.scale.x, d.scale.y, d.scale.z}, digits));
        write_row(out, "shear xy xz yz", join_significant({d.shear.xy, d.shear.xz, d.shear.yz}, digits));
    }
    write_row(out, "determinant", format_significant(d.determinant, digits));
    if (d.affine) write_row(out, "reconstruction error", format_significant(r.reconstruction_error, digits));
    std::string flags;
    r.flags.for_each_name([&flags](std::string_view name) {
        if (!flags.empty()) flags += ' ';
        flags += name;
    });
    write_row(out, "flags", flags.empty() ? "-" : flags);
}

}  // namespace shrt
