// Shared test helpers: seeded random transforms and exact-ish error measures.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "math/euler.hpp"
#include "math/types.hpp"

namespace shrt::test {

// The asset member every hand-written glTF text of the tests starts with.
inline const std::string kAsset = R"("asset": {"version": "2.0"})";

#ifdef SHRT_TEST_DATA_DIR
inline const std::filesystem::path kData = SHRT_TEST_DATA_DIR;  // tests/data
#endif

// The files of `dir` whose extension is `ext` (".gltf"), path and bytes, in name order.
inline std::vector<std::pair<std::filesystem::path, std::string>> files_in(const std::filesystem::path& dir,
                                                                           const std::string& ext) {
    std::vector<std::pair<std::filesystem::path, std::string>> out;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ext) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        out.push_back({entry.path(), text.str()});
    }
    std::sort(out.begin(), out.end());
    return out;
}

// "xyz extrinsic": an Euler order as a test names it in its messages.
inline std::string order_name(Sequence s, Frame f) { return sequence_name(s) + " " + std::string(frame_name(f)); }

// Every random test names its seed, so a failure can be replayed.
inline std::string seed_note(uint64_t seed) { return "random seed " + std::to_string(seed); }

class Random {
public:
    explicit Random(uint64_t seed) : gen_(seed) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
    double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    bool coin() { return uniform(0.0, 1.0) < 0.5; }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
    // Uniformly distributed unit quaternion (Shoemake, Graphics Gems III).
    quat rotation() {
        double u1 = uniform(0, 1), u2 = uniform(0, 2 * M_PI), u3 = uniform(0, 2 * M_PI);
        double a = std::sqrt(1 - u1), b = std::sqrt(u1);
        return quat(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
    }
    vec3 unit_vector() {
        for (;;) {
            vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
            double n = glm::length(v);
            if (n > 0.1 && n <= 1.0) return v / n;
        }
    }

    // Rotation matrix of a random unit quaternion, computed in long double and rounded
    // once, so it is orthonormal to half an ulp per element.
    mat3 rotation_matrix() {
        quat q = rotation();
        long double x = q.x, y = q.y, z = q.z, w = q.w;
        long double n = std::sqrt(x * x + y * y + z * z + w * w);
        x /= n, y /= n, z /= n, w /= n;
        mat3 m;
        m[0][0] = static_cast<double>(1 - 2 * (y * y + z * z));
        m[0][1] = static_cast<double>(2 * (x * y + z * w));
        m[0][2] = static_cast<double>(2 * (x * z - y * w));
        m[1][0] = static_cast<double>(2 * (x * y - z * w));
        m[1][1] = static_cast<double>(1 - 2 * (x * x + z * z));
        m[1][2] = static_cast<double>(2 * (y * z + x * w));
        m[2][0] = static_cast<double>(2 * (x * z + y * w));
        m[2][1] = static_cast<double>(2 * (y * z - x * w));
        m[2][2] = static_cast<double>(1 - 2 * (x * x + y * y));
        return m;
    }

private:
    std::mt19937_64 gen_;
};

using ld = long double;

// max_ij |a − b| in long double.
template <int N, typename A, typename B>
ld max_abs_diff(const A& a, const B& b) {
    ld m = 0;
    for (int c = 0; c < N; ++c)
        for (int r = 0; r < N; ++r) m = std::max(m, std::fabs(static_cast<ld>(a[c][r]) - static_cast<ld>(b[c][r])));
    return m;
}

template <int N, typename A>
ld max_abs(const A& a) {
    ld m = 0;
    for (int c = 0; c < N; ++c)
        for (int r = 0; r < N; ++r) m = std::max(m, std::fabs(static_cast<ld>(a[c][r])));
    return m;
}

// Product of 3×3 matrices (m[c][r]) in long double, so the test's own rounding does not
// hide or add to the error being measured.
struct LMat3 {
    ld m[3][3]{};
    const ld* operator[](int c) const { return m[c]; }
    ld* operator[](int c) { return m[c]; }
};

inline LMat3 to_long(const mat3& a) {
    LMat3 out;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) out[c][r] = a[c][r];
    return out;
}

inline LMat3 mul(const LMat3& a, const LMat3& b) {
    LMat3 out;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) {
            ld s = 0;
            for (int k = 0; k < 3; ++k) s += a[k][r] * b[c][k];
            out[c][r] = s;
        }
    return out;
}

inline LMat3 transpose(const LMat3& a) {
    LMat3 out;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) out[c][r] = a[r][c];
    return out;
}

inline LMat3 identity_long() {
    LMat3 out;
    for (int i = 0; i < 3; ++i) out[i][i] = 1;
    return out;
}

}  // namespace shrt::test
