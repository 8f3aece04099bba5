// Every animation channel of a glTF document for `inspect --animations`, and each
// channel's keys with their rotations as continuous Euler curves.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gltf/animation_channels.hpp"
#include "ops/lint_input.hpp"
#include "math/transform_record.hpp"

namespace shrt {

struct AnimationInspection {
    LintInput input;  // the nodes as a table, the rest as a tree
    std::vector<AnimationChannel> channels;
    std::vector<std::string> errors;  // channels left out, with JSON paths
    const std::optional<std::string>& node_name(int node) const;
};

// nullopt with `error` for a file that cannot be loaded.
std::optional<AnimationInspection> inspect_animations(std::shared_ptr<ByteSource> source, const std::string& name,
                                                      const LoadOptions& load, unsigned threads, std::string& error);

struct ChannelKeys {
    AnimationKeys keys;
    // Rotation keys as Euler angles, for each of the convention's orders, key after key:
    // the first canonical, each later one the equivalent triple nearest the one before
    // (math/euler_curve), so that no curve jumps by 360° or flips between keys.
    std::vector<std::vector<EulerAngles>> euler;
};

// The keys of channels[k]; nullopt with `error` when its data cannot be read. With
// `euler` false, only the keys (for the time range).
std::optional<ChannelKeys> channel_keys(const AnimationInspection& inspection, BufferCache& buffers, size_t k,
                                        const Convention& convention, bool euler, std::string& error);

}  // namespace shrt
