// Animation channels (glTF 2.0 §3.11): each channel's target and sampler, and its keys
// read through the accessors, normalized integers decoded (KHR_mesh_quantization).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gltf/accessor.hpp"
#include "gltf/document.hpp"

namespace shrt {

struct AnimationChannel {
    size_t animation = 0, channel = 0;  // animations[animation].channels[channel]
    std::optional<std::string> animation_name;
    int node = -1;              // -1 when the target names no node (an extension's target)
    std::string path;           // "translation", "rotation", "scale", "weights", or another
    std::string interpolation;  // "LINEAR" (the default), "STEP", "CUBICSPLINE", or another
    size_t input = 0, output = 0;  // the sampler's accessors
    size_t key_count = 0;          // the input accessor's count
    bool cubic() const { return interpolation == "CUBICSPLINE"; }
    std::string place() const;  // "animations[0].channels[2]", for messages
};

// Every channel, in file order; `nodes` is the document's node count. A channel whose members cannot be read is left out with
// an error naming it, e.g. "animations[0].channels[2].sampler: 5 is not a sampler of
// animations[0]"; the others are listed.
std::vector<AnimationChannel> animation_channels(const nlohmann::ordered_json& doc, size_t nodes,
                                                std::vector<std::string>& errors);

struct AnimationKeys {
    std::vector<double> times;
    // Numbers a value: 3 for translation and scale, 4 for rotation (x, y, z, w), the morph
    // target count for weights, the output accessor's components otherwise.
    int width = 0;
    // times.size() × width numbers; CUBICSPLINE: in-tangent, value, out-tangent a key,
    // so 3 × width a key (§3.11.2).
    std::vector<double> values;
    const double* value(size_t key, bool cubic) const { return &values[(cubic ? 3 * key + 1 : key) * width]; }
};

// Errors name the channel and what does not fit, e.g. "animations[0].channels[1]: output
// accessors[4] has 9 elements for 4 keys".
std::optional<AnimationKeys> read_animation_keys(const Document& doc, BufferCache& buffers, const AnimationChannel& channel,
                                                 std::string& error);

}  // namespace shrt
