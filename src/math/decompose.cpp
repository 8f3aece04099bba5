#include "math/decompose.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "math/compose.hpp"
#include "math/quaternion.hpp"

namespace shrt {
namespace {


// |v| for a v whose squares over- or underflow.
double scaled_norm(const vec3& v) {
    double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (m == 0.0 || !std::isfinite(m)) return m;
    vec3 u = v / m;
    return m * std::sqrt(glm::dot(u, u));
}

// |v| without overflow or underflow in the squares.
inline double norm(const vec3& v) {
    double n2 = glm::dot(v, v);
    return n2 > 1e-300 && n2 < 1e300 ? std::sqrt(n2) : scaled_norm(v);
}

// Coordinate axis least parallel to the unit vector q. Ties go to `preferred`, then to
// the axis after it, so a known column along a coordinate axis completes to the
// coordinate basis itself.
vec3 least_parallel_axis(const vec3& q, int preferred) {
    int best = preferred;
    for (int step = 1; step < 3; ++step) {
        int axis = (preferred + step) % 3;
        if (std::fabs(q[axis]) < std::fabs(q[best])) best = axis;
    }
    vec3 e(0.0);
    e[best] = 1.0;
    return e;
}

struct GramSchmidt {
    std::array<vec3, 3> q{};
    double u[3][3]{};  // u[i][k]: row i, column k of U
    std::array<bool, 3> zero{};
};

// Modified Gram-Schmidt over the columns not marked zero, each projected twice.
// A column whose residual vanishes exactly is marked zero on the way.
GramSchmidt orthogonalise(const mat3& a, std::array<bool, 3> zero) {
    GramSchmidt g;
    g.zero = zero;
    for (int k = 0; k < 3; ++k) {
        if (g.zero[k]) continue;
        vec3 v = a[k];
        double before = glm::dot(v, v);
        double n2 = before;
        for (int pass = 0; pass < 2 && k > 0; ++pass) {
            for (int i = 0; i < k; ++i) {
                if (g.zero[i]) continue;
                double c = glm::dot(g.q[i], v);
                v -= c * g.q[i];
                g.u[i][k] += c;
            }
            // Cancellation is what costs orthogonality: with more than half the squared
            // norm left (Kahan's criterion), one pass was exact to a few ulps.
            n2 = glm::dot(v, v);
            if (n2 >= 0.5 * before) break;
            before = n2;
        }
        double n = n2 > 1e-300 && n2 < 1e300 ? std::sqrt(n2) : scaled_norm(v);
        if (n == 0.0) {
            g.zero[k] = true;
            continue;
        }
        g.u[k][k] = n;
        g.q[k] = v / n;
    }
    return g;
}

// Fills the undetermined columns of Q so that it is a right-handed orthonormal basis.
void complete_basis(GramSchmidt& g) {
    int known = 0;
    for (bool z : g.zero) known += z ? 0 : 1;
    if (known == 3) return;
    if (known == 0) {
        g.q = {vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)};
        return;
    }
    if (known == 1) {
        int i = g.zero[0] ? (g.zero[1] ? 2 : 1) : 0;
        int j = (i + 1) % 3;
        vec3 e = least_parallel_axis(g.q[i], j);
        vec3 v = e - glm::dot(g.q[i], e) * g.q[i];
        v -= glm::dot(g.q[i], v) * g.q[i];
        g.q[j] = v / norm(v);
        g.zero[j] = false;
    }
    // Exactly one column is missing now: the cross product of the other two, in cyclic
    // order, makes the basis right-handed.
    int m = g.zero[0] ? 0 : g.zero[1] ? 1 : 2;
    g.q[m] = glm::cross(g.q[(m + 1) % 3], g.q[(m + 2) % 3]);
}

// The largest of U's diagonal: what "negligible" is measured against (CONVENTIONS §3.5).
double largest_scale(const GramSchmidt& g) { return std::max({g.u[0][0], g.u[1][1], g.u[2][2]}); }

// max_j |U_jk|: a column of A lies along the kept columns of Q with these coefficients.
double column_magnitude(const GramSchmidt& g, int k) {
    double m = 0.0;
    for (int j = 0; j <= k; ++j) m = std::max(m, std::fabs(g.u[j][k]));
    return m;
}

}  // namespace

// Modified Gram-Schmidt with the singular cases: the path for everything fast_qr leaves.
QrDecomposition qr_decompose_general(const mat3& a) {
    GramSchmidt g = orthogonalise(a, {});
    // Only a column negligible as a whole is dropped (its direction then means nothing). A
    // small U_kk under a column that is not negligible is kept with its large shears: a third
    // column nearly in the plane of the other two is still reproduced exactly. What counts as
    // negligible depends on the largest scale, known only now; dropping a column can only
    // enlarge the others, so this settles within three rounds.
    for (int round = 0; round < 3; ++round) {
        const double negligible = kZeroScaleRatio * largest_scale(g);
        std::array<bool, 3> zero = g.zero;
        for (int k = 0; k < 3; ++k) zero[k] = zero[k] || column_magnitude(g, k) <= negligible;
        if (zero == g.zero) break;
        g = orthogonalise(a, zero);
    }
    QrDecomposition out;
    const std::array<bool, 3> zero = g.zero;  // complete_basis fills these columns in
    const double small = kZeroScaleRatio * largest_scale(g);
    for (int k = 0; k < 3; ++k) out.singular = out.singular || zero[k] || g.u[k][k] <= small;
    complete_basis(g);
    out.q = mat3(g.q[0], g.q[1], g.q[2]);
    out.scale = vec3(g.u[0][0], g.u[1][1], g.u[2][2]);
    // A dropped column, or one whose residual vanished exactly (no exact T·R·H·S exists then),
    // reports shears 0: the reconstruction error tells how far that is from A.
    if (!zero[1]) out.shear.xy = g.u[0][1] / g.u[1][1];
    if (!zero[2]) {
        out.shear.xz = g.u[0][2] / g.u[2][2];
        out.shear.yz = g.u[1][2] / g.u[2][2];
    }
    return out;
}

namespace {

// The fast path: orthogonalise() and qr_decompose_general() recoded in straight lines
// for the case they settle in one round, with no zero column and no scaled norm; when it
// returns true its results are theirs, bit for bit (the same operations in the same
// order). The general code's loops over passes, columns and zero flags, its rounds and
// its copies of GramSchmidt cost more than the arithmetic they wrap.
struct FastQr {
    vec3 q0, q1, q2;
    double u00, u01, u11, u02, u12, u22;  // U, as GramSchmidt::u
    bool mirrored;                         // det Q < 0
};

// The norms orthogonalise() takes without scaled_norm().
inline bool plain_norm(double n2) { return n2 > 1e-300 && n2 < 1e300; }

[[gnu::always_inline]] inline bool fast_qr(const mat3& a, FastQr& f) {
    const vec3 a0 = a[0], a1 = a[1], a2 = a[2];
    const double d00 = glm::dot(a0, a0), d11 = glm::dot(a1, a1), d22 = glm::dot(a2, a2);

    f.u00 = std::sqrt(d00);
    f.q0 = a0 / f.u00;

    // Column 1: project, and again when the first pass cost more than half the squared
    // norm (Kahan's criterion, as in orthogonalise()).
    const double c1 = glm::dot(f.q0, a1);
    vec3 v = a1 - c1 * f.q0;
    f.u01 = 0.0 + c1;
    double e11 = glm::dot(v, v);
    if (!(e11 >= 0.5 * d11)) {
        const double c1b = glm::dot(f.q0, v);
        v -= c1b * f.q0;
        f.u01 += c1b;
        e11 = glm::dot(v, v);
    }
    f.u11 = std::sqrt(e11);
    f.q1 = v / f.u11;

    // Column 2: modified Gram-Schmidt against q0 then q1, each pass.
    const double c02 = glm::dot(f.q0, a2);
    vec3 w = a2 - c02 * f.q0;
    const double c12 = glm::dot(f.q1, w);
    w -= c12 * f.q1;
    f.u02 = 0.0 + c02;
    f.u12 = 0.0 + c12;
    double e22 = glm::dot(w, w);
    if (!(e22 >= 0.5 * d22)) {
        const double c02b = glm::dot(f.q0, w);
        w -= c02b * f.q0;
        const double c12b = glm::dot(f.q1, w);
        w -= c12b * f.q1;
        f.u02 += c02b;
        f.u12 += c12b;
        e22 = glm::dot(w, w);
    }
    f.u22 = std::sqrt(e22);
    f.q2 = w / f.u22;
    // det Q = q0·(q1 × q2) is ±1 within a few ulps and q2 = w / |w|, so the sign of
    // (q0 × q1)·w is that of det Q, and known before the square root and division.
    f.mirrored = glm::dot(glm::cross(f.q0, f.q1), w) < 0.0;

    const double smax = std::max({f.u00, f.u11, f.u22});
    const double zero_below = kZeroScaleRatio * smax;
    // Non-short-circuit: one predictable branch for the caller (as integers, which clang's
    // -Wbitwise-instead-of-logical accepts).
    auto bit = [](bool b) { return static_cast<unsigned>(b); };
    return (bit(plain_norm(d00)) & bit(plain_norm(e11)) & bit(plain_norm(e22)) & bit(f.u00 > zero_below) &
            bit(f.u11 > zero_below) & bit(f.u22 > zero_below)) != 0;
}

inline Shear fast_shear(const FastQr& f) { return Shear{f.u01 / f.u11, f.u02 / f.u22, f.u12 / f.u22}; }

void negate_axis(Decomposition& d, int k) {
    d.rotation[k] = -d.rotation[k];
    d.scale[k] = -d.scale[k];
    if (k != 2) d.shear.xy = -d.shear.xy;  // xy has exactly one index equal to k for k = 0, 1
    if (k != 1) d.shear.xz = -d.shear.xz;
    if (k != 0) d.shear.yz = -d.shear.yz;
}

void apply_reflection(Decomposition& d, ReflectionPolicy policy) {
    switch (policy) {
        case ReflectionPolicy::automatic: {
            // The axis with the smallest Q_kk leaves the smallest rotation angle.
            int k = 0;
            for (int i = 1; i < 3; ++i)
                if (d.rotation[i][i] < d.rotation[k][k]) k = i;
            negate_axis(d, k);
            break;
        }
        case ReflectionPolicy::x: negate_axis(d, 0); break;
        case ReflectionPolicy::y: negate_axis(d, 1); break;
        case ReflectionPolicy::z: negate_axis(d, 2); break;
        case ReflectionPolicy::all:
            d.rotation = -d.rotation;
            d.scale = -d.scale;
            break;
    }
}

}  // namespace

std::optional<ReflectionPolicy> parse_reflection_policy(std::string_view name) {
    if (name == "auto") return ReflectionPolicy::automatic;
    if (name == "x") return ReflectionPolicy::x;
    if (name == "y") return ReflectionPolicy::y;
    if (name == "z") return ReflectionPolicy::z;
    if (name == "all") return ReflectionPolicy::all;
    return std::nullopt;
}

std::string_view reflection_policy_name(ReflectionPolicy policy) {
    switch (policy) {
        case ReflectionPolicy::automatic: return "auto";
        case ReflectionPolicy::x: return "x";
        case ReflectionPolicy::y: return "y";
        case ReflectionPolicy::z: return "z";
        case ReflectionPolicy::all: return "all";
    }
    return "auto";
}

double determinant3(const mat3& a) { return glm::dot(a[0], glm::cross(a[1], a[2])); }

QrDecomposition qr_decompose(const mat3& a) {
    QrDecomposition out;
    if (FastQr f; fast_qr(a, f)) [[likely]] {
        out.q = mat3(f.q0, f.q1, f.q2);
        out.scale = vec3(f.u00, f.u11, f.u22);
        out.shear = fast_shear(f);
        return out;
    }
    return qr_decompose_general(a);
}

Decomposition decompose(const mat4& m, ReflectionPolicy policy) {
    Decomposition d;
    d.bottom_row = vec4(m[0][3], m[1][3], m[2][3], m[3][3]);
    d.affine = d.bottom_row == vec4(0, 0, 0, 1);
    if (!d.affine) {
        // glTF forbids projective node matrices; there is nothing to decompose.
        d.determinant = glm::determinant(m);
        return d;
    }
    const mat3 a = linear_part(m);
    d.translation = translation_part(m);
    d.determinant = determinant3(a);

    if (FastQr f; fast_qr(a, f)) [[likely]] {
        d.rotation = mat3(f.q0, f.q1, f.q2);
        d.scale = vec3(f.u00, f.u11, f.u22);
        d.shear = fast_shear(f);
        d.reflection = f.mirrored;
        if (d.reflection) apply_reflection(d, policy);
        d.quaternion = quaternion_from_matrix(d.rotation);
        return d;
    }
    QrDecomposition qr = qr_decompose_general(a);
    d.rotation = qr.q;
    d.scale = qr.scale;
    d.shear = qr.shear;
    d.singular = qr.singular;
    // Q completed over a dropped column is right-handed; a small scale kept as computed can
    // still carry a mirror (det A < 0, however small).
    d.reflection = determinant3(qr.q) < 0.0;
    if (d.reflection) apply_reflection(d, policy);

    d.quaternion = quaternion_from_matrix(d.rotation);
    return d;
}

double reconstruction_error(const mat4& m, const Decomposition& d) {
    if (!d.affine) return std::nan("");
    mat4 r = compose(d.translation, matrix_from_quaternion(d.quaternion), d.shear, d.scale);
    double err = 0.0, mag = 1.0;
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            double e = std::fabs(m[c][row] - r[c][row]);
            if (std::isnan(e)) return e;
            err = std::max(err, e);
            mag = std::max(mag, std::fabs(m[c][row]));
        }
    return err / mag;
}

double error_without_shear(const mat4& m, const Decomposition& d) {
    Decomposition without_shear = d;
    without_shear.shear = Shear{};
    return reconstruction_error(m, without_shear);
}

}  // namespace shrt
