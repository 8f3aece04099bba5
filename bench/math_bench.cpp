// Time per call of the math core, next to GLM's nearest equivalents on the same inputs.
//
// Every benchmark cycles through one pool of random affine matrices, built at run time
// from a printed seed, so the compiler can neither fold the inputs nor hoist the work
// out of the loop, and the branch predictor cannot learn a single input.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include "bench_random.hpp"
#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/euler.hpp"
#include "math/normal_matrix.hpp"
#include "math/quaternion.hpp"

namespace {

constexpr std::uint64_t kSeed = 20240611;
constexpr std::size_t kPoolSize = 1024;  // a power of two: the index wraps with a mask

// One random node transform M = T·R·H·S, kept with the parts it was built from.
struct Sample {
    shrt::mat4 m;
    shrt::mat3 a;  // linear part of m
    shrt::vec3 translation;
    shrt::mat3 rotation;
    shrt::Shear shear;
    shrt::vec3 scale;
};

using Pool = std::array<Sample, kPoolSize>;

Pool make_pool() {
    bench::Random rng(kSeed);
    Pool pool;
    for (Sample& s : pool) {
        s.rotation = rng.rotation();
        for (int k = 0; k < 3; ++k) s.scale[k] = rng.log_uniform(1e-2, 1e2);
        if (rng.chance(0.25)) s.scale[rng.index(3)] *= -1.0;  // a mirror on one axis
        s.shear = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
        for (int k = 0; k < 3; ++k) s.translation[k] = rng.uniform(-10, 10);
        // Built with GLM directly, not shrt::compose, so the inputs do not depend on the
        // code under test.
        shrt::mat3 h(1.0);
        h[1][0] = s.shear.xy;
        h[2][0] = s.shear.xz;
        h[2][1] = s.shear.yz;
        shrt::mat3 diag(0.0);
        for (int k = 0; k < 3; ++k) diag[k][k] = s.scale[k];
        s.a = s.rotation * h * diag;
        s.m = shrt::mat4(s.a);
        s.m[3] = shrt::vec4(s.translation, 1.0);
    }
    return pool;
}

const Pool& pool() {
    static const Pool p = make_pool();
    return p;
}

// Runs body(sample) once per iteration, cycling through the pool.
template <typename Body>
void cycle(benchmark::State& state, Body body) {
    const Pool& p = pool();
    std::size_t i = 0;
    for (auto _ : state) {
        body(p[i]);
        i = (i + 1) & (kPoolSize - 1);
    }
    state.SetItemsProcessed(state.iterations());
}

// Loading a sample and keeping it alive: the floor under every other benchmark.
void BM_baseline_load(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        shrt::mat4 m = s.m;
        benchmark::DoNotOptimize(m);
    });
}

void BM_shrt_compose(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        shrt::mat4 m = shrt::compose(s.translation, s.rotation, s.shear, s.scale);
        benchmark::DoNotOptimize(m);
    });
}

// Includes the quaternion and the reconstruction error, as the CLI reports them.
void BM_shrt_decompose(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        shrt::Decomposition d = shrt::decompose(s.m);
        benchmark::DoNotOptimize(d);
    });
}

// The QR step alone, to show what the rest of decompose() costs.
void BM_shrt_qr_decompose(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        shrt::QrDecomposition qr = shrt::qr_decompose(s.a);
        benchmark::DoNotOptimize(qr);
    });
}

void BM_glm_decompose(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        glm::dvec3 scale, translation, skew;
        glm::dquat orientation;
        glm::dvec4 perspective;
        bool ok = glm::decompose(s.m, scale, orientation, translation, skew, perspective);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(scale);
        benchmark::DoNotOptimize(orientation);
        benchmark::DoNotOptimize(translation);
        benchmark::DoNotOptimize(skew);
        benchmark::DoNotOptimize(perspective);
    });
}

void euler(benchmark::State& state, const char* sequence) {
    const shrt::Sequence seq = *shrt::parse_sequence(sequence);
    cycle(state, [seq](const Sample& s) {
        shrt::EulerAngles e = shrt::matrix_to_euler(s.rotation, seq, shrt::Frame::extrinsic);
        benchmark::DoNotOptimize(e);
    });
}
void BM_shrt_matrix_to_euler_xyz_extrinsic(benchmark::State& state) { euler(state, "xyz"); }
void BM_shrt_matrix_to_euler_zxz_extrinsic(benchmark::State& state) { euler(state, "zxz"); }

// GLM's Tait-Bryan extraction, in its own convention: timed for scale only.
void BM_glm_extractEulerAngleXYZ(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        double x, y, z;
        glm::extractEulerAngleXYZ(glm::dmat4(s.rotation), x, y, z);
        benchmark::DoNotOptimize(x);
        benchmark::DoNotOptimize(y);
        benchmark::DoNotOptimize(z);
    });
}

void BM_shrt_normal_matrix(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        shrt::mat3 n = shrt::normal_matrix(s.a);
        benchmark::DoNotOptimize(n);
    });
}

// The textbook normal matrix, (A⁻¹)ᵀ, which divides by det A.
void BM_glm_inverseTranspose(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        shrt::mat3 n = glm::inverseTranspose(s.a);
        benchmark::DoNotOptimize(n);
    });
}

void BM_shrt_quaternion_from_matrix(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        shrt::quat q = shrt::quaternion_from_matrix(s.rotation);
        benchmark::DoNotOptimize(q);
    });
}

// Unnormalised and without a canonical sign.
void BM_glm_quat_cast(benchmark::State& state) {
    cycle(state, [](const Sample& s) {
        shrt::quat q = glm::quat_cast(s.rotation);
        benchmark::DoNotOptimize(q);
    });
}

}  // namespace

BENCHMARK(BM_baseline_load);
BENCHMARK(BM_shrt_compose);
BENCHMARK(BM_shrt_decompose);
BENCHMARK(BM_glm_decompose);
BENCHMARK(BM_shrt_qr_decompose);
BENCHMARK(BM_shrt_matrix_to_euler_xyz_extrinsic);
BENCHMARK(BM_shrt_matrix_to_euler_zxz_extrinsic);
BENCHMARK(BM_glm_extractEulerAngleXYZ);
BENCHMARK(BM_shrt_normal_matrix);
BENCHMARK(BM_glm_inverseTranspose);
BENCHMARK(BM_shrt_quaternion_from_matrix);
BENCHMARK(BM_glm_quat_cast);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    // In the context block of both the console and the JSON output.
    benchmark::AddCustomContext("seed", std::to_string(kSeed));
    benchmark::AddCustomContext("pool_size", std::to_string(kPoolSize));
    pool();  // built before any timing starts
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
