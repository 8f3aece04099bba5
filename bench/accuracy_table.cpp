// Worst reconstruction and orthogonality errors of shrt::decompose and glm::decompose
// against the condition number of the linear part.
//
// Usage: bench_accuracy [samples_per_row [seed]]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <glm/gtx/matrix_decompose.hpp>

#include "bench_random.hpp"
#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/quaternion.hpp"

namespace {

using real = long double;  // the measurement must not round like the thing measured

// max_ij |a − b|_ij / max_ij |a_ij|
real relative_error(const shrt::mat3& a, const shrt::mat3& b) {
    real err = 0, mag = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) {
            err = std::max(err, std::fabs(static_cast<real>(a[c][r]) - b[c][r]));
            mag = std::max(mag, std::fabs(static_cast<real>(a[c][r])));
        }
    return err / mag;
}

// max_ij |RᵀR − I|_ij
real orthogonality_error(const shrt::mat3& m) {
    real err = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            real dot = 0;
            for (int k = 0; k < 3; ++k) dot += static_cast<real>(m[i][k]) * m[j][k];
            err = std::max(err, std::fabs(dot - (i == j ? 1 : 0)));
        }
    return err;
}

shrt::mat3 diagonal(const shrt::vec3& d) {
    shrt::mat3 m(0.0);
    for (int k = 0; k < 3; ++k) m[k][k] = d[k];
    return m;
}

// A = R1·diag(σ)·R2 with σ = c·(1, σ2, 1/cond), σ2 log-uniform in [1/cond, 1], so the
// condition number is cond (up to the rounding of A). c makes |det A| = 1: glm::decompose refuses any
// |det| below DBL_EPSILON, an absolute test, and this table is about accuracy, not
// about that refusal. Half of the matrices are mirrored.
shrt::mat3 conditioned_matrix(bench::Random& rng, double cond) {
    double s2 = rng.log_uniform(1.0 / cond, 1.0);
    double c = std::cbrt(cond / s2);
    shrt::mat3 sigma = diagonal(shrt::vec3(c, c * s2, c / cond));
    shrt::mat3 r1 = rng.rotation();
    if (rng.chance(0.5)) r1[rng.index(3)] *= -1.0;
    return r1 * sigma * rng.rotation();
}

// GLM's decomposition is M = T·R(orientation)·H·S with its Skew = (yz, xz, xy) and, on
// reflection, all three scales negated with R = −Q (gtx/matrix_decompose.inl); GLM
// 0.9.9.8 ships no recompose, so this is it.
shrt::mat3 glm_recompose(const glm::dmat3& rotation, const glm::dvec3& scale, const glm::dvec3& skew) {
    glm::dmat3 h(1.0);
    h[1][0] = skew.z;  // xy
    h[2][0] = skew.y;  // xz
    h[2][1] = skew.x;  // yz
    return rotation * h * diagonal(scale);
}

// Worst relative reconstruction error of each library's recomposition on well-conditioned
// matrices with shear in every slot and mirrors: where both must be exact to a few ulps,
// so a wrong skew order or reflection rule in glm_recompose would show here.
struct Check {
    real shrt = 0, glm = 0;
    long glm_refused = 0;
};

Check check_recompositions(bench::Random& rng, long samples) {
    Check out;
    for (long n = 0; n < samples; ++n) {
        shrt::Shear h{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
        shrt::vec3 s(rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2));
        if (rng.chance(0.5)) s[rng.index(3)] *= -1.0;
        shrt::mat3 a = rng.rotation() * shrt::shear_matrix(h) * diagonal(s);
        shrt::Decomposition d = shrt::decompose(shrt::mat4(a));
        out.shrt = std::max(out.shrt, relative_error(a, shrt::compose_linear(d.rotation, d.shear, d.scale)));

        glm::dvec3 scale, translation, skew;
        glm::dquat orientation;
        glm::dvec4 perspective;
        if (!glm::decompose(shrt::mat4(a), scale, orientation, translation, skew, perspective)) {
            ++out.glm_refused;
            continue;
        }
        out.glm = std::max(out.glm, relative_error(a, glm_recompose(glm::mat3_cast(orientation), scale, skew)));
    }
    return out;
}

struct Row {
    real shrt_recon_rot = 0, shrt_recon_quat = 0, shrt_orth_rot = 0, shrt_orth_quat = 0;
    real glm_recon = 0, glm_orth = 0;            // the quaternion as returned, unnormalised
    real glm_recon_unit = 0, glm_orth_unit = 0;  // normalised first, as a careful caller would
    long shrt_singular = 0, glm_refused = 0;
};

Row measure(bench::Random& rng, double cond, long samples) {
    Row row;
    for (long n = 0; n < samples; ++n) {
        shrt::mat3 a = conditioned_matrix(rng, cond);
        shrt::mat4 m(a);

        shrt::Decomposition d = shrt::decompose(m);
        shrt::mat3 from_quat = shrt::matrix_from_quaternion(d.quaternion);
        row.shrt_singular += d.singular ? 1 : 0;
        row.shrt_recon_rot = std::max(row.shrt_recon_rot,
                                      relative_error(a, shrt::compose_linear(d.rotation, d.shear, d.scale)));
        row.shrt_recon_quat = std::max(row.shrt_recon_quat,
                                       relative_error(a, shrt::compose_linear(from_quat, d.shear, d.scale)));
        row.shrt_orth_rot = std::max(row.shrt_orth_rot, orthogonality_error(d.rotation));
        row.shrt_orth_quat = std::max(row.shrt_orth_quat, orthogonality_error(from_quat));

        glm::dvec3 scale, translation, skew;
        glm::dquat orientation;
        glm::dvec4 perspective;
        if (!glm::decompose(m, scale, orientation, translation, skew, perspective)) {
            ++row.glm_refused;
            continue;
        }
        glm::dmat3 raw = glm::mat3_cast(orientation);
        glm::dmat3 unit = glm::mat3_cast(glm::normalize(orientation));
        row.glm_recon = std::max(row.glm_recon, relative_error(a, glm_recompose(raw, scale, skew)));
        row.glm_orth = std::max(row.glm_orth, orthogonality_error(raw));
        row.glm_recon_unit = std::max(row.glm_recon_unit, relative_error(a, glm_recompose(unit, scale, skew)));
        row.glm_orth_unit = std::max(row.glm_orth_unit, orthogonality_error(unit));
    }
    return row;
}

}  // namespace

int main(int argc, char** argv) {
    long samples = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 20000;
    std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 20240611;
    if (samples <= 0) {
        std::fprintf(stderr, "usage: %s [samples_per_row [seed]]\n", argv[0]);
        return 2;
    }
    bench::Random rng(seed);

    std::printf("Decomposition accuracy against condition number. seed %llu, %ld matrices per row.\n",
                static_cast<unsigned long long>(seed), samples);
    std::printf("A = R1*diag(s)*R2: R1, R2 uniform random rotations, R1 mirrored in half of the\n"
                "matrices, s = c*(1, log-uniform in [1/cond, 1], 1/cond) with |det A| = 1.\n"
                "Worst over each row, measured in long double:\n"
                "  recon = max|A - R*H*S| / max|A|     orth = max|R^T*R - I|   where R is\n"
                "  rot   shrt: d.rotation\n"
                "  quat  shrt: shrt::matrix_from_quaternion(d.quaternion)\n"
                "  quat  glm:  glm::mat3_cast(orientation), the quaternion as returned (GLM returns no matrix)\n"
                "  unit  glm:  glm::mat3_cast(glm::normalize(orientation))\n"
                "  H*S:  shrt: d.shear, d.scale via shrt::compose_linear; glm: skew (yz, xz, xy), diag(scale).\n\n");
    const char* rule =
        "-------+-----------------------------------------+---------------------+---------------------+---------------------+-----------------\n";
    std::printf("%6s | %-39s | %-19s | %-19s | %-19s | %s\n", "", "shrt::decompose", "glm::decompose",
                "glm, normalised q", "glm/shrt", "shrt     glm");
    std::printf("%6s | %9s %9s %9s %9s | %9s %9s | %9s %9s | %9s %9s | %s\n", "cond", "recon", "recon",
                "orth", "orth", "recon", "orth", "recon", "orth", "orth", "recon", "singular refused");
    std::printf("%6s | %9s %9s %9s %9s | %9s %9s | %9s %9s | %9s %9s |\n", "", "rot", "quat", "rot", "quat",
                "quat", "quat", "unit", "unit", "quat/rot", "quat/quat");
    std::printf("%s", rule);

    for (int e = 0; e <= 12; e += 2) {
        Row r = measure(rng, std::pow(10.0, e), samples);
        std::printf("  1e%-2d | %9.1Le %9.1Le %9.1Le %9.1Le | %9.1Le %9.1Le | %9.1Le %9.1Le | %9.1Le %9.1Le | %8ld %7ld\n",
                    e, r.shrt_recon_rot, r.shrt_recon_quat, r.shrt_orth_rot, r.shrt_orth_quat, r.glm_recon,
                    r.glm_orth, r.glm_recon_unit, r.glm_orth_unit, r.glm_orth / r.shrt_orth_rot,
                    r.glm_recon / r.shrt_recon_quat, r.shrt_singular, r.glm_refused);
    }

    Check check = check_recompositions(rng, samples);
    const real limit = 1e-14L;
    bool trusted = check.shrt < limit && check.glm < limit && check.glm_refused == 0;
    std::printf("\ncheck: on %ld well-conditioned, sheared, half mirrored matrices the worst recon is\n"
                "%.1Le (shrt), %.1Le (glm): %s\n",
                samples, check.shrt, check.glm, trusted ? "both recompositions verified" : "FAILED, the table cannot be trusted");
    return trusted ? 0 : 1;
}
