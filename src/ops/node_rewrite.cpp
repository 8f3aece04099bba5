#include "ops/trs_from_matrix.hpp"

#include "math/decompose.hpp"
#include "math/transform_flags.hpp"
#include "text/number_text.hpp"

namespace shrt {

std::string shear_text(const Shear& h) {
    return "shear xy=" + format_significant(h.xy, 6) + " xz=" + format_significant(h.xz, 6) +
           " yz=" + format_significant(h.yz, 6);
}

TrsFromMatrix trs_from_matrix(const NodeTransform& t, const std::string& label, const RewriteOptions& options,
                              RewriteResult& result) {
    const Convention& c = options.convention;
    TrsFromMatrix out;
    out.decomposition = decompose(t.matrix, c.reflection);
    const Decomposition& d = out.decomposition;
    if (t.has_trs) result.warnings.push_back(label + ": had both matrix and TRS; the matrix is used");
    if (!d.affine) {
        result.errors.push_back(label + ".matrix: bottom row is not 0 0 0 1");
        result.ok = false;
        out.outcome = TrsOutcome::invalid;
        return out;
    }
    // Representable as TRS: no shear, and a zero scale that loses nothing.
    const double trs_error = error_without_shear(t.matrix, d);
    const bool sheared = has_shear(d.shear, c.tolerances.shear) || trs_error > c.tolerances.shear;
    if (!sheared || options.shear == ShearPolicy::drop) {
        if (sheared)
            result.warnings.push_back(label + ": " + shear_text(d.shear) + " dropped, error " +
                                      format_significant(trs_error, 3));
        out.outcome = TrsOutcome::replace;
        out.members = trs_members(d.translation, d.quaternion, d.scale);
        ++result.changed;
    } else if (options.shear == ShearPolicy::error) {
        result.errors.push_back(label + ": " + shear_text(d.shear) + " cannot be TRS (--shear error)");
        result.ok = false;
        out.outcome = TrsOutcome::refuse;
    } else if (options.shear == ShearPolicy::split) {
        out.outcome = TrsOutcome::split;
    } else {
        result.warnings.push_back(label + ": " + shear_text(d.shear) +
                                  " kept as matrix (--shear split makes it exact TRS)");
        out.outcome = TrsOutcome::keep;
    }
    return out;
}

}  // namespace shrt
