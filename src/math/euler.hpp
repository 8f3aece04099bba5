// Euler angles in all 12 sequences, extrinsic or intrinsic (CONVENTIONS §4).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "math/angle.hpp"
#include "math/types.hpp"

namespace shrt {

// Axes of a sequence in written order, 0 = x, 1 = y, 2 = z. first == third for proper
// Euler sequences (xyx ...), all distinct for Tait-Bryan ones (xyz ...).
struct Sequence {
    std::array<int, 3> axes;
    bool proper() const { return axes[0] == axes[2]; }
    friend bool operator==(const Sequence&, const Sequence&) = default;
};

enum class Frame { extrinsic, intrinsic };

// The 12 sequences in the order of CONVENTIONS §4: xyz xzy yxz yzx zxy zyx, then
// xyx xzx yxy yzy zxz zyz.
const std::array<Sequence, 12>& all_sequences();

std::optional<Sequence> parse_sequence(std::string_view name);  // case-insensitive
std::string sequence_name(Sequence seq);
std::string_view frame_name(Frame frame);

// Elementary right-handed rotation about one coordinate axis.
mat3 axis_rotation(int axis, SinCos sc);

// Rotation matrix of the angles (in written order). Extrinsic abc: Rc(γ)·Rb(β)·Ra(α);
// intrinsic abc: Ra(α)·Rb(β)·Rc(γ).
mat3 euler_to_matrix(Sequence seq, Frame frame, vec3 angles, AngleUnit unit);

struct EulerAngles {
    vec3 radians;       // in written order, canonical ranges
    bool gimbal_lock;   // middle angle within the tolerance of lock: third angle is 0
};

// Angles of a proper rotation matrix. atan2 only; the third angle is taken after the
// first has been undone, so the angles reconstruct R to a few ulps however close to lock.
// Within gimbal_tolerance (radians) of lock the third angle is 0 and the first is fitted
// to the whole remaining rotation.
EulerAngles matrix_to_euler(const mat3& rotation, Sequence seq, Frame frame,
                            double gimbal_tolerance = 1e-7);

}  // namespace shrt
