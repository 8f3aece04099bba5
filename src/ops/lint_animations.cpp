#include "ops/lint_animations.hpp"

#include <cmath>

#include "gltf/animation_channels.hpp"
#include "gltf/node_queries.hpp"
#include "math/euler.hpp"
#include "math/quaternion.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

constexpr double kGimbalDegrees = 1.0;         // animation-gimbal: a channel passing this near lock
constexpr double kSampleDegrees = 0.5;         // LINEAR segments sampled this finely for it
constexpr int kMostSamplesPerSegment = 360;    // a segment of 180° at 0.5°
// animation-rotation-step: keys exactly 90° apart, as float keys hold them, are not
// more than 90° apart (a float quaternion's angle is off by about 1e-7).
constexpr double kStepSlack = 1e-6;


struct Place {
    std::string location, pointer;
};

Place place_of(const AnimationChannel& c, const NodeTable& nodes) {
    Place p;
    p.location = c.place();
    if (c.node >= 0) {
        const std::optional<std::string>& name = nodes.nodes[c.node].name;
        p.location += " (" + node_label(c.node, name) + " " + c.path + ")";
    }
    p.pointer = "/animations/" + std::to_string(c.animation) + "/channels/" + std::to_string(c.channel);
    return p;
}

quat key_quaternion(const AnimationKeys& keys, size_t k, bool cubic) {
    const double* v = keys.value(k, cubic);
    return quat(v[3], v[0], v[1], v[2]);
}

// How far a rotation is from gimbal lock of `order` (extrinsic, as lint's gimbal-lock
// check reads --order), in radians: the middle angle's distance to ±90° (Tait-Bryan) or
// to 0°/180° (proper Euler).
double distance_to_lock(const quat& q, Sequence order) {
    const double middle = matrix_to_euler(matrix_from_quaternion(q), order, Frame::extrinsic, 0.0).radians.y;
    return order.proper() ? std::fmin(middle, pi - middle) : pi / 2 - std::fabs(middle);
}

// The pairs (k, k + 1) of keys a check finds, with the worst.
struct PairCount {
    size_t count = 0, worst_at = 0;
    double worst = 0;
    void add(size_t k, double value, bool worse) {
        if (count++ == 0 || worse) worst_at = k, worst = value;
    }
};

void check_rotation(const AnimationChannel& c, const AnimationKeys& keys, const Place& at, const LintPolicy& policy,
                    LintCollector& out) {
    const size_t n = keys.times.size();
    const bool linear = c.interpolation == "LINEAR";
    PairCount negative, steps;
    double nearest_lock = INFINITY;
    size_t nearest_at = 0;
    const bool gimbal = out.enabled("animation-gimbal");
    // Each key's distance to lock, the next key's made as the loop reaches it.
    double lock_here = gimbal && n ? distance_to_lock(key_quaternion(keys, 0, c.cubic()), policy.order) : 0.0;
    for (size_t k = 0; k < n; ++k) {
        const quat q = key_quaternion(keys, k, c.cubic());
        if (gimbal && lock_here < nearest_lock) nearest_lock = lock_here, nearest_at = k;
        if (k + 1 == n) break;
        const quat next = key_quaternion(keys, k + 1, c.cubic());
        const double lock_next = gimbal ? distance_to_lock(next, policy.order) : 0.0;
        const double lock_before = lock_here;
        lock_here = lock_next;
        if (!linear) continue;
        const double lengths = glm::length(q) * glm::length(next);
        if (!(lengths > 0)) continue;  // a zero quaternion: no rotation to compare
        const double dot = glm::dot(q, next) / lengths;
        if (dot < 0) negative.add(k, dot, dot < negative.worst);
        // The angle between the two rotations, the shorter way round.
        const double angle = 2 * std::acos(std::fmin(1.0, std::fabs(dot)));
        if (angle > pi / 2 + kStepSlack) steps.add(k, angle, angle > steps.worst);
        // Between keys the rotation follows the slerp (the shortest path), sampled; not
        // where the path cannot come near lock: the middle angle moves no faster than the
        // rotation, so no point of it is nearer lock than the nearer key less half the angle.
        if (gimbal && std::fmin(lock_before, lock_next) - angle / 2 <= degrees_to_radians(kGimbalDegrees)) {
            const int samples = std::min(kMostSamplesPerSegment,
                                         static_cast<int>(std::ceil(radians_to_degrees(angle) / kSampleDegrees)));
            const quat a = glm::normalize(q), b = glm::normalize(dot < 0 ? -next : next);
            for (int s = 1; s < samples; ++s) {
                const double d = distance_to_lock(glm::slerp(a, b, static_cast<double>(s) / samples), policy.order);
                if (d < nearest_lock) nearest_lock = d, nearest_at = k;
            }
        }
    }
    const std::string pairs = std::to_string(n ? n - 1 : 0);
    if (negative.count)
        out.add("animation-rotation-hemisphere", at.location, at.pointer,
                std::to_string(negative.count) + " of " + pairs +
                    " consecutive LINEAR keys have a negative dot product (worst " + finding_number(negative.worst) + " at keys " +
                    std::to_string(negative.worst_at) + "-" + std::to_string(negative.worst_at + 1) +
                    "): shortest-path and componentwise players disagree");
    if (steps.count)
        out.add("animation-rotation-step", at.location, at.pointer,
                std::to_string(steps.count) + " of " + pairs + " consecutive LINEAR keys are more than 90 deg apart (worst " +
                    finding_number(radians_to_degrees(steps.worst)) + " deg at keys " + std::to_string(steps.worst_at) + "-" +
                    std::to_string(steps.worst_at + 1) + ")");
    if (gimbal && n && nearest_lock <= degrees_to_radians(kGimbalDegrees))
        out.add("animation-gimbal", at.location, at.pointer,
                "passes " + finding_number(radians_to_degrees(nearest_lock)) + " deg from gimbal lock of " +
                    sequence_name(policy.order) + " (near key " + std::to_string(nearest_at) +
                    "): its Euler curves are unstable there");
}

void check_scale(const AnimationKeys& keys, bool cubic, const Place& at, LintCollector& out) {
    size_t bad = 0, first = 0;
    for (size_t k = 0; k < keys.times.size(); ++k) {
        const double* v = keys.value(k, cubic);
        if (!(v[0] > 0 && v[1] > 0 && v[2] > 0))  // NaN is not a scale either
            if (bad++ == 0) first = k;
    }
    if (!bad) return;
    const double* v = keys.value(first, cubic);
    out.add("animation-scale-sign", at.location, at.pointer,
            std::to_string(bad) + " of " + std::to_string(keys.times.size()) +
                " keys have a zero or negative scale (first: key " + std::to_string(first) + ", scale " +
                join_significant({v[0], v[1], v[2]}, 6) + "): winding flips or collapses mid-animation");
}

}  // namespace

void lint_animations(const Document& doc, const NodeTable& nodes, const LintPolicy& policy, LintCollector& out) {
    if (!out.enabled("animation-rotation-hemisphere") && !out.enabled("animation-rotation-step") &&
        !out.enabled("animation-gimbal") && !out.enabled("animation-scale-sign") && !out.enabled("invalid-animation"))
        return;
    std::vector<std::string> errors;
    const std::vector<AnimationChannel> channels = animation_channels(doc.json, nodes.nodes.size(), errors);
    for (const std::string& e : errors) out.add("invalid-animation", "", "/animations", e);
    BufferCache buffers(doc);
    for (const AnimationChannel& c : channels) {
        const bool rotation = c.path == "rotation", scale = c.path == "scale";
        if (!rotation && !scale) continue;
        const Place at = place_of(c, nodes);
        std::string error;
        std::optional<AnimationKeys> keys = read_animation_keys(doc, buffers, c, error);
        if (!keys) {
            out.add("invalid-animation", at.location, at.pointer, error);
            continue;
        }
        if (rotation) check_rotation(c, *keys, at, policy, out);
        if (scale && out.enabled("animation-scale-sign")) check_scale(*keys, c.cubic(), at, out);
    }
}

}  // namespace shrt
