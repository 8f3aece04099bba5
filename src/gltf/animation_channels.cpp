#include "gltf/animation_channels.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

std::string channel_name(size_t a, size_t c) {
    return "animations[" + std::to_string(a) + "].channels[" + std::to_string(c) + "]";
}

// A member that must be an index below `limit`; `what` names what it indexes.
bool index_member(const json& object, const char* key, size_t limit, const std::string& where, const char* what,
                  size_t& out, std::string& error) {
    auto it = object.find(key);
    if (it == object.end() || !it->is_number_unsigned()) {
        error = where + "." + key + ": missing or not an index";
        return false;
    }
    out = it->get<size_t>();
    if (out >= limit) {
        error = where + "." + key + ": " + std::to_string(out) + " is not " + what;
        return false;
    }
    return true;
}

size_t array_size(const json& doc, const char* key) {
    auto it = doc.find(key);
    return it != doc.end() && it->is_array() ? it->size() : 0;
}

}  // namespace

std::string AnimationChannel::place() const { return channel_name(animation, channel); }

std::vector<AnimationChannel> animation_channels(const json& doc, size_t nodes, std::vector<std::string>& errors) {
    std::vector<AnimationChannel> out;
    auto anims = doc.find("animations");
    if (anims == doc.end() || !anims->is_array()) return out;
    const size_t accessors = array_size(doc, "accessors");
    for (size_t a = 0; a < anims->size(); ++a) {
        const json& anim = (*anims)[a];
        const std::string aname = "animations[" + std::to_string(a) + "]";
        if (!anim.is_object()) {
            errors.push_back(aname + ": not an object");
            continue;
        }
        auto channels = anim.find("channels");
        auto samplers = anim.find("samplers");
        if (channels == anim.end() || !channels->is_array()) {
            errors.push_back(aname + ".channels: missing or not an array");
            continue;
        }
        const size_t sampler_count = samplers != anim.end() && samplers->is_array() ? samplers->size() : 0;
        std::optional<std::string> name;
        if (auto n = anim.find("name"); n != anim.end() && n->is_string()) name = n->get<std::string>();
        for (size_t c = 0; c < channels->size(); ++c) {
            const json& ch = (*channels)[c];
            const std::string where = channel_name(a, c);
            std::string error;
            AnimationChannel row;
            row.animation = a, row.channel = c, row.animation_name = name;
            size_t sampler = 0;
            if (!ch.is_object()) {
                errors.push_back(where + ": not an object");
                continue;
            }
            if (!index_member(ch, "sampler", sampler_count, where, ("a sampler of " + aname).c_str(), sampler, error)) {
                errors.push_back(error);
                continue;
            }
            auto target = ch.find("target");
            if (target == ch.end() || !target->is_object() || !target->contains("path") || !(*target)["path"].is_string()) {
                errors.push_back(where + ".target: missing, or without a path");
                continue;
            }
            row.path = (*target)["path"].get<std::string>();
            if (target->contains("node")) {
                size_t node = 0;
                if (!index_member(*target, "node", nodes, where + ".target", "a node", node, error)) {
                    errors.push_back(error);
                    continue;
                }
                row.node = static_cast<int>(node);
            }
            const json& s = (*samplers)[sampler];
            const std::string swhere = aname + ".samplers[" + std::to_string(sampler) + "]";
            if (!s.is_object()) {
                errors.push_back(swhere + ": not an object");
                continue;
            }
            if (!index_member(s, "input", accessors, swhere, "an accessor", row.input, error) ||
                !index_member(s, "output", accessors, swhere, "an accessor", row.output, error)) {
                errors.push_back(error);
                continue;
            }
            row.interpolation = "LINEAR";
            if (auto i = s.find("interpolation"); i != s.end()) {
                if (!i->is_string()) {
                    errors.push_back(swhere + ".interpolation: not a string");
                    continue;
                }
                row.interpolation = i->get<std::string>();
            }
            const json& input = doc.at("accessors").at(row.input);
            if (!input.is_object() || !input.contains("count") || !input["count"].is_number_unsigned()) {
                errors.push_back("accessors[" + std::to_string(row.input) + "].count: missing or not a count");
                continue;
            }
            row.key_count = input["count"].get<size_t>();
            out.push_back(std::move(row));
        }
    }
    return out;
}

std::optional<AnimationKeys> read_animation_keys(const Document& doc, BufferCache& buffers, const AnimationChannel& channel,
                                                 std::string& error) {
    const std::string where = channel.place();
    // The types first, from the JSON: no data is read for a channel that cannot hold keys.
    const json& accessors = doc.json.at("accessors");  // animation_channels checked the indices
    auto type_of = [&](size_t i) {
        const json& a = accessors.at(i);
        auto t = a.is_object() ? a.find("type") : a.end();
        return a.is_object() && t != a.end() && t->is_string() ? t->get<std::string>() : std::string();
    };
    if (type_of(channel.input) != "SCALAR") {
        error = where + ": input accessors[" + std::to_string(channel.input) + "] is not SCALAR";
        return std::nullopt;
    }
    int expected = 0;
    if (channel.path == "translation" || channel.path == "scale") expected = 3;
    if (channel.path == "rotation") expected = 4;
    if (channel.path == "weights") expected = 1;
    const int components = component_count(type_of(channel.output));
    if (expected && components != expected) {
        error = where + ": output accessors[" + std::to_string(channel.output) + "] has " + std::to_string(components) +
                " components, " + channel.path + " needs " + std::to_string(expected);
        return std::nullopt;
    }
    std::optional<AccessorData> input = read_accessor(doc, buffers, channel.input, error);
    std::optional<AccessorData> output;
    if (input) output = read_accessor(doc, buffers, channel.output, error);
    if (!output) {
        error = where + ": " + error;  // two channels may share the accessor
        return std::nullopt;
    }
    AnimationKeys keys;
    keys.times = std::move(input->values);
    const size_t n = keys.times.size();
    const size_t per_key = channel.cubic() ? 3 : 1;
    size_t width = static_cast<size_t>(output->components);
    if (channel.path == "weights") {
        // One value a morph target a key: the output holds as many for each key.
        width = n ? output->count / (n * per_key) : 0;
    }
    if (n == 0 || width == 0 || output->count * static_cast<size_t>(output->components) != n * per_key * width) {
        error = where + ": output accessors[" + std::to_string(channel.output) + "] has " +
                std::to_string(output->count) + " elements for " + std::to_string(n) + " keys" +
                (channel.cubic() ? " (CUBICSPLINE: 3 a key)" : "");
        return std::nullopt;
    }
    keys.width = static_cast<int>(width);
    keys.values = std::move(output->values);
    return keys;
}

}  // namespace shrt
