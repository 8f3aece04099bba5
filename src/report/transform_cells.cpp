#include "report/transform_cells.hpp"

#include "text/number_text.hpp"

namespace shrt {

void append_joined(std::string& out, std::initializer_list<double> values, int digits) {
    bool first = true;
    for (double v : values) {
        if (!first) out += ' ';
        append_significant(out, v, digits);
        first = false;
    }
}

void append_flags(std::string& out, FlagSet flags, const char* sep) {
    bool first = true;
    flags.for_each_name([&](std::string_view name) {
        if (!first) out += sep;
        out += name;
        first = false;
    });
}

void transform_cells(Table& t, const TransformReport& r, const Convention& c, int digits) {
    const Decomposition& d = r.decomposition;
    std::string& s = t.cell_text();
    if (!d.affine) {
        for (size_t i = 0; i < 4 + c.orders.size(); ++i) t.cell("-");
    } else {
        append_joined(s, {d.translation.x, d.translation.y, d.translation.z}, digits), t.end_cell();
        append_joined(s, {d.quaternion.x, d.quaternion.y, d.quaternion.z, d.quaternion.w}, digits), t.end_cell();
        for (const EulerAngles& e : r.euler) {
            append_joined(s, {angle_out(e.radians.x, c.unit), angle_out(e.radians.y, c.unit), angle_out(e.radians.z, c.unit)},
                          digits);
            t.end_cell();
        }
        append_joined(s, {d.scale.x, d.scale.y, d.scale.z}, digits), t.end_cell();
        append_joined(s, {d.shear.xy, d.shear.xz, d.shear.yz}, digits), t.end_cell();
    }
    append_significant(s, d.determinant, digits), t.end_cell();
    if (d.affine)
        append_significant(s, r.reconstruction_error, digits), t.end_cell();
    else
        t.cell("-");
    if (r.flags.empty())
        t.cell("-");
    else
        append_flags(s, r.flags, ","), t.end_cell();
}

void append_transform_headers(std::vector<std::string>& header, const Convention& c) {
    header.emplace_back("translation");
    header.emplace_back("quaternion xyzw");
    for (Sequence seq : c.orders)
        header.push_back("euler " + sequence_name(seq) + (c.unit == AngleUnit::degrees ? " (deg)" : " (rad)"));
    for (const char* name : {"scale", "shear xy xz yz", "det", "error", "flags"}) header.emplace_back(name);
}

void csv_columns(std::string& line, const Convention& c, const char* prefix) {
    auto name = [&](std::string_view n) {
        line += ',';
        line += prefix;
        line += n;
    };
    for (const char* n : {"tx", "ty", "tz", "qx", "qy", "qz", "qw"}) name(n);
    for (Sequence seq : c.orders)
        for (int i = 1; i <= 3; ++i) name("euler_" + sequence_name(seq) + "_" + std::to_string(i));
    for (const char* n : {"sx", "sy", "sz", "shear_xy", "shear_xz", "shear_yz", "determinant", "reconstruction_error",
                          "flags"})
        name(n);
}

void csv_transform_cells(std::string& line, const TransformReport* r, const Convention& c) {
    const size_t count = 7 + 3 * c.orders.size() + 9;
    if (!r) {
        line.append(count, ',');
        return;
    }
    const Decomposition& d = r->decomposition;
    auto num = [&](double v) {
        line += ',';
        append_shortest(line, v);
    };
    if (d.affine) {
        for (int i = 0; i < 3; ++i) num(d.translation[i]);
        num(d.quaternion.x), num(d.quaternion.y), num(d.quaternion.z), num(d.quaternion.w);
        for (const EulerAngles& e : r->euler)
            for (int i = 0; i < 3; ++i) num(angle_out(e.radians[i], c.unit));
        for (int i = 0; i < 3; ++i) num(d.scale[i]);
        num(d.shear.xy), num(d.shear.xz), num(d.shear.yz);
    } else {
        line.append(7 + 3 * c.orders.size() + 6, ',');
    }
    num(d.determinant);
    if (d.affine)
        num(r->reconstruction_error);
    else
        line += ',';
    line += ',';
    append_flags(line, r->flags, ";");  // flag names need no CSV quoting
}

}  // namespace shrt
