// Euler angles along curves of rotation keys: exact cases, then random smooth paths in
// all 24 conventions checked against a brute-force search for the nearest triple.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "math/euler_curve.hpp"
#include "math/quaternion.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

constexpr double deg = pi / 180.0;


double rebuild_error(Sequence seq, Frame frame, const vec3& radians, const mat3& r) {
    return static_cast<double>(test::max_abs_diff<3>(euler_to_matrix(seq, frame, radians, AngleUnit::radians), r));
}

double l1(const vec3& a, const vec3& b) { return std::fabs(a.x - b.x) + std::fabs(a.y - b.y) + std::fabs(a.z - b.z); }

// Middle angle's distance to lock, from the canonical triple.
double lock_distance(const mat3& r, Sequence seq, Frame frame) {
    double beta = matrix_to_euler(r, seq, frame, 0.0).radians.y;
    return seq.proper() ? std::fmin(beta, pi - beta) : pi / 2 - std::fabs(beta);
}

TEST(EulerCurveExact, AKeyThatIsNoRotationDoesNotSpoilTheKeysAfterIt) {
    // A zero quaternion (or NaN in the file) gives NaN angles for that key; the next key
    // starts the curve again, canonical, instead of being made nearest to NaN.
    const Sequence xyz{{0, 1, 2}};
    EulerCurve curve(xyz, Frame::extrinsic);
    curve.next(matrix_from_quaternion(quat(std::cos(0.3), 0, 0, std::sin(0.3))));
    const EulerAngles none = curve.next(matrix_from_quaternion(quat(0, 0, 0, 0)));
    EXPECT_TRUE(std::isnan(none.radians.x) || std::isnan(none.radians.y) || std::isnan(none.radians.z));
    const double angle = 3.0;  // about z: canonically (0, 0, 3)
    const EulerAngles after = curve.next(matrix_from_quaternion(quat(std::cos(angle / 2), 0, 0, std::sin(angle / 2))));
    EXPECT_NEAR(after.radians.z, angle, 1e-12);
    EXPECT_NEAR(after.radians.x, 0.0, 1e-12);
    EXPECT_NEAR(after.radians.y, 0.0, 1e-12);
}

TEST(EulerCurveExact, TurnsAboutZPastHalfTurnWithoutWrapping) {
    Sequence xyz{{0, 1, 2}};
    EulerCurve curve(xyz, Frame::extrinsic);
    for (int k = 0; k <= 72; ++k) {
        mat3 r = euler_to_matrix(xyz, Frame::extrinsic, vec3(0, 0, 10.0 * k), AngleUnit::degrees);
        EulerAngles e = curve.next(r);
        EXPECT_NEAR(e.radians.x, 0.0, 1e-12) << k;
        EXPECT_NEAR(e.radians.y, 0.0, 1e-12) << k;
        EXPECT_NEAR(e.radians.z, 10.0 * k * deg, 1e-12) << k;
    }
}

// Ry(θ)·Rx(5°) is (5°, θ, 0); past 90° the canonical triple is (−175°, 180° − θ, 180°).
TEST(EulerCurveExact, MiddleAnglePassesNinetyDegreesThroughTheSecondSolution) {
    Sequence xyz{{0, 1, 2}};
    EulerCurve curve(xyz, Frame::extrinsic);
    for (int theta = 80; theta <= 100; ++theta) {
        mat3 r = euler_to_matrix(xyz, Frame::extrinsic, vec3(5, theta, 0), AngleUnit::degrees);
        EulerAngles e = curve.next(r);
        EXPECT_EQ(e.gimbal_lock, theta == 90) << theta;
        EXPECT_NEAR(e.radians.x, 5 * deg, 1e-12) << theta;
        EXPECT_NEAR(e.radians.y, theta * deg, 1e-12) << theta;
        EXPECT_NEAR(e.radians.z, 0.0, 1e-12) << theta;
    }
}

// At exact lock the third angle keeps its value and the first takes the rest of the
// rotation; in every convention, so every axis of the first angle's fit is exercised.
TEST(EulerCurveExact, AtGimbalLockTheThirdAngleKeepsThePreviousValue) {
    Sequence xyz{{0, 1, 2}};
    vec3 previous(30 * deg + 2 * pi, 80 * deg, 40 * deg + 4 * pi);
    mat3 at = euler_to_matrix(xyz, Frame::extrinsic, vec3(50, 90, 25), AngleUnit::degrees);
    EulerAngles e = nearest_euler(at, xyz, Frame::extrinsic, previous);
    ASSERT_TRUE(e.gimbal_lock);
    EXPECT_EQ(e.radians.z, previous.z);
    EXPECT_NEAR(e.radians.y, 90 * deg, 1e-12);
    EXPECT_NEAR(e.radians.x, 65 * deg + 2 * pi, 1e-12);  // α − γ = 25°, nearest 30° + 2π

    for (Frame frame : {Frame::extrinsic, Frame::intrinsic})
        for (Sequence seq : all_sequences()) {
            double lock = seq.proper() ? 180 : -90;
            mat3 r = euler_to_matrix(seq, frame, vec3(-120, lock, 70), AngleUnit::degrees);
            vec3 before(2.0, (lock + 3) * deg, -2.5);
            EulerAngles got = nearest_euler(r, seq, frame, before);
            ASSERT_TRUE(got.gimbal_lock) << test::order_name(seq, frame);
            EXPECT_EQ(got.radians.z, before.z) << test::order_name(seq, frame);
            EXPECT_LE(std::fabs(got.radians.x - before.x), pi) << test::order_name(seq, frame);
            EXPECT_LE(rebuild_error(seq, frame, got.radians, r), 1e-12) << test::order_name(seq, frame);
        }
}

// 5e-8 rad from lock, inside the band, the two solutions' middle angles lie either side
// of it; the one on the previous key's side is nearer.
TEST(EulerCurveExact, InsideTheLockBandTheMiddleAngleStaysOnThePreviousKeysSide) {
    for (Frame frame : {Frame::extrinsic, Frame::intrinsic})
        for (Sequence seq : all_sequences()) {
            double lock = seq.proper() ? pi : pi / 2;
            mat3 r = euler_to_matrix(seq, frame, vec3(0.4, lock - 5e-8, -1.1), AngleUnit::radians);
            vec3 before(0.3, lock + 3 * deg, -1.0);
            EulerAngles got = nearest_euler(r, seq, frame, before);
            ASSERT_TRUE(got.gimbal_lock) << test::order_name(seq, frame);
            EXPECT_GT(got.radians.y, lock) << test::order_name(seq, frame);
            EXPECT_EQ(got.radians.z, before.z) << test::order_name(seq, frame);
            EXPECT_LE(rebuild_error(seq, frame, got.radians, r), 2.2 * 5e-8) << test::order_name(seq, frame);
        }
}

// Keys 9.99° apart on a path that stays 5° or more from lock, and yet an angle steps by
// more than 90°: the path passes the lock at 5°, and the outer angles turn about the lock
// by 2·atan(tan(9.99°/2) / sin 5°) = 90.16° between the two keys.
TEST(EulerCurveExact, TenDegreeKeysFiveDegreesFromLockCanStepMoreThanNinetyDegrees) {
    Sequence xyz{{0, 1, 2}};
    // R·x̂ of the middle key is 5° from ẑ, where β = −90°; turning about n moves it on a
    // great circle whose nearest point to ẑ it is.
    mat3 middle = euler_to_matrix(xyz, Frame::extrinsic, vec3(0, -85, 180), AngleUnit::degrees);
    vec3 n(std::sin(85 * deg), 0, std::cos(85 * deg));
    auto key = [&](double t) { return matrix_from_quaternion(glm::angleAxis(t * deg, n)) * middle; };
    double nearest = INFINITY;
    for (int s = 0; s <= 1000; ++s)
        nearest = std::fmin(nearest, lock_distance(key(-4.995 + 9.99 * s / 1000), xyz, Frame::extrinsic));
    EXPECT_NEAR(nearest, 5 * deg, 1e-12);
    EulerCurve curve(xyz, Frame::extrinsic);
    vec3 before = curve.next(key(-4.995)).radians;
    vec3 after = curve.next(key(4.995)).radians;
    vec3 jump = glm::abs(after - before) / deg;
    std::printf("steps %.4f° %.4f° %.4f°\n", jump.x, jump.y, jump.z);
    EXPECT_GT(std::max({jump.x, jump.y, jump.z}), 90.0);
}

// The brute force of property (b): both solutions of the canonical triple, each angle
// ± 2πk for k in −3..3 around the previous angle's turn.
double nearest_by_search(Sequence seq, const vec3& canonical, const vec3& previous) {
    const vec3 second(canonical.x + pi, seq.proper() ? -canonical.y : pi - canonical.y, canonical.z + pi);
    double best = INFINITY;
    for (const vec3& base : {canonical, second})
        for (int i = -3; i <= 3; ++i)
            for (int j = -3; j <= 3; ++j)
                for (int k = -3; k <= 3; ++k) {
                    vec3 turns = glm::round(previous / (2 * pi)) + vec3(i, j, k);
                    best = std::fmin(best, l1(base + 2 * pi * turns, previous));
                }
    return best;
}

struct Path {
    quat base;
    vec3 axis;
    double start, step;  // radians along the path: key k is angleAxis(start + k·step, axis)·base
    int keys;
    mat3 at(double t) const { return matrix_from_quaternion(glm::angleAxis(t, axis) * base); }
};

// A third of the paths random, a third through a point near lock, a third through a
// rotation of 180° (the quaternion's w changes sign).
Path random_path(test::Random& rnd, int kind, Sequence seq, Frame frame) {
    Path p{};
    p.axis = rnd.unit_vector();
    p.step = rnd.uniform(0.5, 9.5) * deg;
    p.keys = rnd.integer(20, 60);
    if (kind == 0) {
        p.base = rnd.rotation();
        p.start = 0;
    } else if (kind == 1) {
        double lock = seq.proper() ? (rnd.coin() ? 0.0 : pi) : (rnd.coin() ? pi / 2 : -pi / 2);
        double toward = seq.proper() ? (lock == 0.0 ? 1.0 : -1.0) : (lock > 0 ? -1.0 : 1.0);
        vec3 near(rnd.uniform(-pi, pi), lock + toward * rnd.log_uniform(1e-5, 0.2), rnd.uniform(-pi, pi));
        p.base = quaternion_from_matrix(euler_to_matrix(seq, frame, near, AngleUnit::radians));
        p.start = -(rnd.integer(5, p.keys - 5) + rnd.uniform(0, 1)) * p.step;
    } else {
        p.base = quat(1, 0, 0, 0);
        p.start = rnd.uniform(120, 175) * deg;
        p.keys = std::max(p.keys, static_cast<int>((190 * deg - p.start) / p.step) + 2);
    }
    return p;
}

TEST(EulerCurveProperty, SmoothPathsInEveryConvention) {
    const uint64_t seed = 0x5eed0c01;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    const double tolerance = 1e-7;
    const int substeps = 16;
    long keys = 0, locked = 0, guarded_steps = 0;
    double worst_rebuild = 0, worst_ratio = 0, worst_step_5_10 = 0;
    for (Frame frame : {Frame::extrinsic, Frame::intrinsic})
        for (Sequence seq : all_sequences())
            for (int n = 0; n < 300; ++n) {
                Path path = random_path(rnd, n % 3, seq, frame);
                EulerCurve curve(seq, frame, tolerance);
                vec3 previous{};
                bool previous_locked = false;
                for (int k = 0; k < path.keys; ++k) {
                    double t = path.start + k * path.step;
                    mat3 r = path.at(t);
                    EulerAngles e = curve.next(r);
                    ++keys;
                    auto where = [&] {
                        return test::order_name(seq, frame) + " path " + std::to_string(n) + " key " + std::to_string(k);
                    };
                    // (a) the triple is the key's rotation.
                    double err = rebuild_error(seq, frame, e.radians, r);
                    if (e.gimbal_lock) {
                        ++locked;
                        ASSERT_LE(err, 2.2 * lock_distance(r, seq, frame) + 1e-12) << where();
                    } else {
                        ASSERT_LE(err, 1e-12) << where();
                        worst_rebuild = std::max(worst_rebuild, err);
                    }
                    if (k > 0 && !e.gimbal_lock) {
                        // (b) no equivalent triple is nearer the previous one.
                        vec3 canonical = matrix_to_euler(r, seq, frame, tolerance).radians;
                        ASSERT_LE(l1(e.radians, previous), nearest_by_search(seq, canonical, previous) + 1e-9) << where();
                    }
                    if (k > 0 && !e.gimbal_lock && !previous_locked) {
                        // (c) The outer angles turn at most |ω|/sin d, the middle one at |ω|
                        // (d the distance to lock): the triple that follows the path moves by
                        // at most step·(1 + 2/sin d) in L1, the nearest one no more. A bound of
                        // 90° for keys under 10° apart 5° from lock is false (exact test above).
                        double d = INFINITY;
                        for (int s = 0; s <= substeps; ++s)
                            d = std::fmin(d, lock_distance(path.at(t - path.step * s / substeps), seq, frame));
                        d -= path.step / (2 * substeps);  // the distance moves no faster than the rotation
                        vec3 jump = glm::abs(e.radians - previous);
                        double largest = std::max({jump.x, jump.y, jump.z});
                        if (d > 0) {
                            ++guarded_steps;
                            double bound = path.step * (1 + 2 / std::sin(d));
                            ASSERT_LE(largest, bound * (1 + 1e-9)) << where() << " distance to lock " << d / deg << "°";
                            worst_ratio = std::max(worst_ratio, largest / (path.step / std::sin(d)));
                        }
                        if (d >= 5 * deg && path.step < 10 * deg) worst_step_5_10 = std::max(worst_step_5_10, largest);
                    }
                    previous = e.radians;
                    previous_locked = e.gimbal_lock;
                }
            }
    std::printf("%ld keys, %ld in the lock band; worst rebuild %.3g; %ld steps checked, worst step / (step/sin d) "
                "%.4g; worst step 5° from lock, keys under 10° apart: %.4g°\n",
                keys, locked, worst_rebuild, guarded_steps, worst_ratio, worst_step_5_10 / deg);
    EXPECT_EQ(locked, 0);
}

}  // namespace
}  // namespace shrt
