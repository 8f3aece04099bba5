#include "report/transform_report.hpp"

#include <ostream>

#include "text/number_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// -0 becomes 0: these values also go into documents (--extras), which keep signs as read.
double unsigned_zero(double v) { return v + 0.0; }

json array3(const vec3& v) { return json::array({unsigned_zero(v.x), unsigned_zero(v.y), unsigned_zero(v.z)}); }

std::string_view unit_name(AngleUnit unit) { return unit == AngleUnit::degrees ? "deg" : "rad"; }

void write_row(std::ostream& out, std::string_view label, const std::string& values) {
    constexpr size_t width = 22;
    out << label;
    for (size_t i = label.size(); i < width; ++i) out << ' ';
    out << values << '\n';
}


}  // namespace

double angle_out(double radians, AngleUnit unit) {
    return unit == AngleUnit::degrees ? radians_to_degrees(radians) : radians;
}

TransformReport report_transform(const mat4& m, const Convention& c) {
    Decomposition d = decompose(m, c.reflection);
    return report_parts(d, reconstruction_error(m, d), c);
}

TransformReport report_parts(const Decomposition& parts, double reconstruction_error, const Convention& c) {
    TransformReport r;
    r.decomposition = parts;
    r.reconstruction_error = reconstruction_error;
    bool locked = false;
    if (r.decomposition.affine) {
        for (Sequence seq : c.orders) {
            r.euler.push_back(matrix_to_euler(r.decomposition.rotation, seq, c.frame, c.gimbal_tolerance));
            locked = locked || r.euler.back().gimbal_lock;
        }
    }
    r.flags = transform_flags(r.decomposition, c.tolerances, locked);
    return r;
}

json convention_json(const Convention& c) {
    json orders = json::array();
    for (Sequence seq : c.orders) orders.push_back(sequence_name(seq));
    return json{{"order", orders},
                {"frame", frame_name(c.frame)},
                {"unit", unit_name(c.unit)},
                {"reflection", reflection_policy_name(c.reflection)}};
}

json transform_json(const TransformReport& r, const Convention& c) {
    const Decomposition& d = r.decomposition;
    json out;
    if (!d.affine) {
        out["translation"] = nullptr;
        out["rotation"] = nullptr;
        out["scale"] = nullptr;
        out["shear"] = nullptr;
        out["bottom_row"] = json::array({d.bottom_row.x, d.bottom_row.y, d.bottom_row.z,
                                         d.bottom_row.w});
    } else {
        out["translation"] = array3(d.translation);
        json euler = json::object();
        for (size_t i = 0; i < c.orders.size(); ++i) {
            vec3 a = r.euler[i].radians;
            euler[sequence_name(c.orders[i])] = array3(vec3(angle_out(a.x, c.unit), angle_out(a.y, c.unit),
                                                            angle_out(a.z, c.unit)));
        }
        const quat& q = d.quaternion;
        out["rotation"] = json{{"quaternion", json::array({q.x, q.y, q.z, q.w})},
                               {"euler", euler}};
        out["scale"] = array3(d.scale);
        out["shear"] = json{{"xy", unsigned_zero(d.shear.xy)}, {"xz", unsigned_zero(d.shear.xz)},
                            {"yz", unsigned_zero(d.shear.yz)}};
    }
    out["determinant"] = d.determinant;
    out["reconstruction_error"] = r.reconstruction_error;  // NaN is written as null
    out["flags"] = r.flags;
    return out;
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
    for (const std::string& f : r.flags) flags += (flags.empty() ? "" : " ") + f;
    write_row(out, "flags", flags.empty() ? "-" : flags);
}

}  // namespace shrt
