#include "ops/inspect_animations.hpp"

#include "io/file_path.hpp"
#include "math/euler_curve.hpp"
#include "math/quaternion.hpp"

namespace shrt {

const std::optional<std::string>& AnimationInspection::node_name(int node) const {
    static const std::optional<std::string> none;
    const auto& nodes = input.nodes.nodes;
    return node >= 0 && static_cast<size_t>(node) < nodes.size() ? nodes[node].name : none;
}

std::optional<AnimationInspection> inspect_animations(std::shared_ptr<ByteSource> source, const std::string& name,
                                                      const LoadOptions& load, unsigned threads, std::string& error) {
    std::optional<LintInput> input = load_for_lint(std::move(source), name, input_folder(name), load, threads, error);
    if (!input) return std::nullopt;
    AnimationInspection out{std::move(*input), {}, {}};
    out.channels = animation_channels(out.input.doc.json, out.input.nodes.nodes.size(), out.errors);
    return out;
}

std::optional<ChannelKeys> channel_keys(const AnimationInspection& inspection, BufferCache& buffers, size_t k,
                                        const Convention& convention, bool euler, std::string& error) {
    const AnimationChannel& channel = inspection.channels[k];
    std::optional<AnimationKeys> keys = read_animation_keys(inspection.input.doc, buffers, channel, error);
    if (!keys) return std::nullopt;
    ChannelKeys out{std::move(*keys), {}};
    if (!euler || channel.path != "rotation") return out;
    const size_t n = out.keys.times.size();
    for (Sequence order : convention.orders) {
        EulerCurve curve(order, convention.frame, convention.gimbal_tolerance);
        std::vector<EulerAngles>& angles = out.euler.emplace_back();
        angles.reserve(n);
        for (size_t i = 0; i < n; ++i) {
            const double* q = out.keys.value(i, channel.cubic());
            angles.push_back(curve.next(matrix_from_quaternion(quat(q[3], q[0], q[1], q[2]))));
        }
    }
    return out;
}

}  // namespace shrt
