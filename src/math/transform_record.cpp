#include "math/transform_record.hpp"

#include "math/angle.hpp"

namespace shrt {

double angle_out(double radians, AngleUnit unit) {
    return unit == AngleUnit::degrees ? radians_to_degrees(radians) : radians;
}

TransformReport report_transform(const mat4& m, const Convention& c) {
    TransformReport r;
    report_transform(m, c, r);
    return r;
}

TransformReport report_parts(const Decomposition& parts, double reconstruction_error, const Convention& c) {
    TransformReport r;
    report_parts(parts, reconstruction_error, c, r);
    return r;
}

void report_transform(const mat4& m, const Convention& c, TransformReport& out) {
    Decomposition d = decompose(m, c.reflection);
    report_parts(d, reconstruction_error(m, d), c, out);
}

void report_parts(const Decomposition& parts, double reconstruction_error, const Convention& c, TransformReport& r) {
    r.decomposition = parts;
    r.reconstruction_error = reconstruction_error;
    r.euler.clear();
    bool locked = false;
    if (r.decomposition.affine) {
        for (Sequence seq : c.orders) {
            r.euler.push_back(matrix_to_euler(r.decomposition.rotation, seq, c.frame, c.gimbal_tolerance));
            locked = locked || r.euler.back().gimbal_lock;
        }
    }
    r.flags = transform_flag_set(r.decomposition, c.tolerances, locked);
}

}  // namespace shrt
