// Animation channels as read (gltf/animation_channels), and lint's animation checks on
// tests/data/animations.gltf, a channel for each trap, and on scene.gltf, which has none.
#include <gtest/gtest.h>

#include <cstring>

#include "gltf/animation_channels.hpp"
#include "gltf/uri.hpp"
#include "ops/lint_checks.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

Document load(const std::string& name) {
    std::string error;
    std::optional<Document> doc = load_document(std::string(SHRT_TEST_DATA_DIR) + "/" + name, LoadOptions{}, error);
    EXPECT_TRUE(doc) << error;
    return doc ? std::move(*doc) : Document{};
}

std::vector<AnimationChannel> channels_of(const Document& doc, std::vector<std::string>& errors) {
    return animation_channels(doc.json, doc.json.value("nodes", json::array()).size(), errors);
}

TEST(AnimationChannels, ListsEveryChannelWithItsTargetAndSampler) {
    const Document doc = load("animations.gltf");
    std::vector<std::string> errors;
    const std::vector<AnimationChannel> channels = channels_of(doc, errors);
    EXPECT_TRUE(errors.empty());
    ASSERT_EQ(channels.size(), 8u);
    const char* paths[] = {"rotation", "rotation", "rotation", "rotation", "scale", "translation", "rotation", "weights"};
    const size_t keys[] = {9, 3, 2, 7, 3, 2, 2, 2};
    for (size_t i = 0; i < channels.size(); ++i) {
        EXPECT_EQ(channels[i].animation, 0u);
        EXPECT_EQ(channels[i].channel, i);
        EXPECT_EQ(channels[i].node, static_cast<int>(i));
        EXPECT_EQ(channels[i].path, paths[i]);
        EXPECT_EQ(channels[i].key_count, keys[i]);
        EXPECT_EQ(channels[i].animation_name, std::optional<std::string>("Traps"));
    }
    EXPECT_EQ(channels[5].interpolation, "CUBICSPLINE");
    EXPECT_EQ(channels[0].interpolation, "LINEAR");
}

TEST(AnimationChannels, KeysAreDecodedAsTheSpecSays) {
    const Document doc = load("animations.gltf");
    std::vector<std::string> errors;
    const std::vector<AnimationChannel> channels = channels_of(doc, errors);
    BufferCache buffers(doc);
    std::string error;
    // Normalized shorts: c / 32767.
    std::optional<AnimationKeys> q = read_animation_keys(doc, buffers, channels[6], error);
    ASSERT_TRUE(q) << error;
    EXPECT_EQ(q->width, 4);
    EXPECT_EQ(q->times, (std::vector<double>{0, 1}));
    EXPECT_EQ(q->values, (std::vector<double>{0, 0, 0, 1, 23170 / 32767.0, 0, 0, 23170 / 32767.0}));
    // CUBICSPLINE: in-tangent, value, out-tangent a key.
    std::optional<AnimationKeys> cubic = read_animation_keys(doc, buffers, channels[5], error);
    ASSERT_TRUE(cubic) << error;
    EXPECT_EQ(cubic->width, 3);
    EXPECT_EQ(cubic->value(1, true)[1], 1.0);
    EXPECT_EQ(cubic->value(1, true)[-2], -2.0);  // the in-tangent's y
    EXPECT_EQ(cubic->value(0, true)[3 + 1], 2.0);  // the out-tangent's y
    // Weights: as many a key as the output holds, two targets here.
    std::optional<AnimationKeys> weights = read_animation_keys(doc, buffers, channels[7], error);
    ASSERT_TRUE(weights) << error;
    EXPECT_EQ(weights->width, 2);
    EXPECT_EQ(weights->value(1, false)[1], 0.5);
}

// A document of one channel whose sampler reads 2 key times and `output_count` values, all
// zero, from a data URI; through text, so that its integers are unsigned as a file's are.
json one_channel(const char* path, const char* type, int output_count, json target_node = 0) {
    std::string bin(4 * 64, '\0');
    json doc = {{"asset", {{"version", "2.0"}}},
                {"nodes", {json::object()}},
                {"buffers", {{{"byteLength", bin.size()},
                              {"uri", "data:application/octet-stream;base64," + encode_base64(bin)}}}},
                {"bufferViews", {{{"buffer", 0}, {"byteLength", bin.size()}}}},
                {"accessors",
                 {{{"bufferView", 0}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}},
                  {{"bufferView", 0}, {"componentType", 5126}, {"count", output_count}, {"type", type}}}},
                {"animations",
                 {{{"channels", {{{"sampler", 0}, {"target", {{"node", target_node}, {"path", path}}}}}},
                   {"samplers", {{{"input", 0}, {"output", 1}}}}}}}};
    return json::parse(doc.dump());
}

std::string keys_error(json doc) {
    Document d;
    d.json = std::move(doc);
    std::vector<std::string> errors;
    std::vector<AnimationChannel> channels = animation_channels(d.json, d.json["nodes"].size(), errors);
    if (!errors.empty()) return errors[0];
    BufferCache buffers(d);
    std::string error;
    if (read_animation_keys(d, buffers, channels.at(0), error)) return "read";
    return error;
}

TEST(AnimationChannels, ErrorsNameTheChannelAndWhatDoesNotFit) {
    EXPECT_EQ(keys_error(one_channel("rotation", "VEC4", 2)), "read");
    EXPECT_EQ(keys_error(one_channel("rotation", "VEC4", 3)),
              "animations[0].channels[0]: output accessors[1] has 3 elements for 2 keys");
    EXPECT_EQ(keys_error(one_channel("rotation", "VEC3", 2)),
              "animations[0].channels[0]: output accessors[1] has 3 components, rotation needs 4");
    EXPECT_EQ(keys_error(one_channel("weights", "SCALAR", 5)),
              "animations[0].channels[0]: output accessors[1] has 5 elements for 2 keys");
    EXPECT_EQ(keys_error(one_channel("translation", "VEC3", 2, 1)),
              "animations[0].channels[0].target.node: 1 is not a node");
    // An accessor that cannot be read: the error names the channel before the accessor,
    // as two channels may share it.
    json no_view = one_channel("scale", "VEC3", 2);
    no_view["bufferViews"] = json::array();
    EXPECT_EQ(keys_error(no_view).rfind("animations[0].channels[0]: accessors[0]", 0), 0u) << keys_error(no_view);
    // The types are judged from the JSON, before any data is read.
    json matrix_times = one_channel("scale", "VEC3", 2);
    matrix_times["accessors"][0]["type"] = "MAT4";
    EXPECT_EQ(keys_error(matrix_times), "animations[0].channels[0]: input accessors[0] is not SCALAR");
    json bad_sampler = one_channel("scale", "VEC3", 2);
    bad_sampler["animations"][0]["channels"][0]["sampler"] = 3u;
    EXPECT_EQ(keys_error(bad_sampler), "animations[0].channels[0].sampler: 3 is not a sampler of animations[0]");
}

std::vector<std::string> animation_findings(const Document& doc) {
    std::vector<std::string> out;
    for (const Finding& f : lint_document(doc, LintPolicy()))
        if (f.id.rfind("animation-", 0) == 0 || f.id == "invalid-animation") out.push_back(f.id + " " + f.location);
    return out;
}

TEST(AnimationLint, EachTrapIsFoundOnceAndTheCleanChannelsGiveNothing) {
    EXPECT_EQ(animation_findings(load("animations.gltf")),
              (std::vector<std::string>{
                  "animation-rotation-hemisphere animations[0].channels[1] (nodes[1] \"Flipper\" rotation)",
                  "animation-rotation-step animations[0].channels[2] (nodes[2] \"Jumper\" rotation)",
                  "animation-gimbal animations[0].channels[3] (nodes[3] \"Nodder\" rotation)",
                  "animation-scale-sign animations[0].channels[4] (nodes[4] \"Squash\" scale)",
              }));
    EXPECT_EQ(animation_findings(load("scene.gltf")), std::vector<std::string>{});
}

TEST(AnimationLint, ANaNScaleKeyIsNoScale) {
    Document doc;
    doc.json = one_channel("scale", "VEC3", 2);
    std::string bin(4 * 64, '\0');
    const float values[] = {0, 1, 1, 1, 1, 1, NAN, 1};  // times 0 1, then (1 1 1) (1 NaN 1)
    std::memcpy(bin.data(), values, sizeof values);
    doc.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(bin);
    doc.json["accessors"][1]["byteOffset"] = 8u;
    std::vector<std::string> found;
    for (const Finding& f : lint_document(doc, LintPolicy()))
        if (f.id == "animation-scale-sign") found.push_back(f.message);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].rfind("1 of 2 keys have a zero or negative scale (first: key 1, scale 1 nan 1)", 0), 0u) << found[0];
}

TEST(AnimationLint, GimbalIsFoundBetweenKeysOnTheSlerpPath) {
    // Two keys 20° either side of lock of xyz (about y: 70° and 110°): neither key is
    // within 1°, the path between them passes through it.
    Document doc;
    const double a = 35 * 3.14159265358979323846 / 180, b = 55 * 3.14159265358979323846 / 180;
    std::string bin;
    for (float v : {0.0f, 1.0f, 0.0f, static_cast<float>(std::sin(a)), 0.0f, static_cast<float>(std::cos(a)), 0.0f,
                    static_cast<float>(std::sin(b)), 0.0f, static_cast<float>(std::cos(b))}) {
        char c[4];
        std::memcpy(c, &v, 4);
        bin.append(c, 4);
    }
    doc.json = one_channel("rotation", "VEC4", 2);
    doc.json["buffers"][0] = {{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + encode_base64(bin)}};
    doc.json["bufferViews"] = {{{"buffer", 0}, {"byteLength", 8}}, {{"buffer", 0}, {"byteOffset", 8}, {"byteLength", 32}}};
    doc.json["accessors"][1]["bufferView"] = 1u;
    doc.json = json::parse(doc.json.dump());
    EXPECT_EQ(animation_findings(doc), std::vector<std::string>{"animation-gimbal animations[0].channels[0] (nodes[0] rotation)"});
    LintPolicy zyx;
    zyx.order = Sequence{{2, 1, 0}};  // lock of zyx is about y too
    size_t gimbal_zyx = 0;
    for (const Finding& f : lint_document(doc, zyx)) gimbal_zyx += f.id == "animation-gimbal";
    EXPECT_EQ(gimbal_zyx, 1u);
    LintPolicy xzy;
    xzy.order = Sequence{{0, 2, 1}};  // a y rotation is far from lock of xzy
    size_t gimbal = 0;
    for (const Finding& f : lint_document(doc, xzy)) gimbal += f.id == "animation-gimbal";
    EXPECT_EQ(gimbal, 0u);
}

}  // namespace
}  // namespace shrt
