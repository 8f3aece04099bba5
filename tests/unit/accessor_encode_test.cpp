#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "gltf/accessor_encode.hpp"
#include "gltf/data_references.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

TEST(AccessorEncode, NormalizedIntegersUseTheSpecFormulas) {
    // glTF 2.0 §3.11: int8 c = round(f·127), uint16 c = round(f·65535).
    std::string b = encode_values({1.0, -1.0, 0.5, 0.0}, 5120, true);
    ASSERT_EQ(b.size(), 4u);
    EXPECT_EQ(static_cast<int8_t>(b[0]), 127);
    EXPECT_EQ(static_cast<int8_t>(b[1]), -127);
    EXPECT_EQ(static_cast<int8_t>(b[2]), 64);
    EXPECT_EQ(static_cast<int8_t>(b[3]), 0);
    std::string u = encode_values({1.0, 0.5}, 5123, true);
    uint16_t v[2];
    std::memcpy(v, u.data(), 4);
    EXPECT_EQ(v[0], 65535);
    EXPECT_EQ(v[1], 32768);
    EXPECT_EQ(buffer_value(0.5, 5120, true), 64.0);  // min/max hold the stored codes
    EXPECT_EQ(buffer_value(0.1, 5126, false), static_cast<double>(0.1f));
}

TEST(AccessorEncode, ValuesFitOnlyWhenTheTypeHoldsThem) {
    EXPECT_TRUE(values_fit({-1.0, 1.0, 0.25}, 5120, true));
    EXPECT_FALSE(values_fit({1.0000001}, 5120, true));
    EXPECT_FALSE(values_fit({-0.5}, 5121, true));  // unsigned normalized: [0, 1]
    EXPECT_TRUE(values_fit({-32768, 32767}, 5122, false));
    EXPECT_FALSE(values_fit({32768}, 5122, false));
    EXPECT_FALSE(values_fit({2.5}, 5122, false));  // unnormalized integers stay whole
    EXPECT_FALSE(values_fit({NAN}, 5121, true));
    EXPECT_TRUE(values_fit({1e30, -0.0}, 5126, false));
}

// What rounds to a finite float is written; what rounds past it, or is NaN, is flagged
// wherever it lies (the loop has no early exit).
TEST(AccessorEncode, FloatsAreWrittenAndThosePastFloatFlagged) {
    const double rounds_to_max = 3.4028235e38;  // above FLT_MAX, below the midpoint to the next
    const std::vector<double> fine = {0.1, -2.5, rounds_to_max, -rounds_to_max, 1e-50, -0.0};
    char out[4 * 6];
    ASSERT_TRUE(encode_floats_into(fine.data(), fine.size(), out));
    float back[6];
    std::memcpy(back, out, sizeof back);
    EXPECT_EQ(back[0], 0.1f);
    EXPECT_EQ(back[1], -2.5f);
    EXPECT_EQ(back[2], std::numeric_limits<float>::max());
    EXPECT_EQ(back[3], -std::numeric_limits<float>::max());
    EXPECT_EQ(back[4], 0.0f);
    EXPECT_TRUE(std::signbit(back[5]));
    for (double bad : {3.5e38, -1e39, static_cast<double>(NAN), static_cast<double>(INFINITY)})
        for (size_t at : {size_t{0}, size_t{5}}) {
            std::vector<double> values = fine;
            values[at] = bad;
            EXPECT_FALSE(encode_floats_into(values.data(), values.size(), out)) << bad << " at " << at;
        }
}

TEST(DataReferences, OrphansAreRemovedAndEveryReferenceRenumbered) {
    json doc = json::parse(R"({
      "accessors": [{"bufferView": 0}, {"bufferView": 1}, {"bufferView": 2}, {"bufferView": 2}],
      "bufferViews": [{}, {}, {}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 2}, "indices": 3}]}],
      "skins": [{"inverseBindMatrices": 2}]
    })");
    const DataReferences before = count_data_references(doc);
    EXPECT_EQ(before.accessors, (std::vector<size_t>{1, 0, 2, 1}));
    // Accessor 0 is replaced by a new one; accessor 1 was unreferenced before and stays.
    doc["accessors"].push_back({{"bufferView", 3}});
    doc["bufferViews"].push_back(json::object());
    doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 4;
    std::string why;
    ASSERT_TRUE(remove_orphaned_data(doc, before, why));
    EXPECT_EQ(doc["accessors"], json::parse(R"([{"bufferView": 0}, {"bufferView": 1}, {"bufferView": 1}, {"bufferView": 2}])"));
    EXPECT_EQ(doc["bufferViews"].size(), 3u);
    EXPECT_EQ(doc["meshes"][0]["primitives"][0], json::parse(R"({"attributes": {"POSITION": 3, "NORMAL": 1}, "indices": 2})"));
    EXPECT_EQ(doc["skins"][0]["inverseBindMatrices"], 1);
}

TEST(DataReferences, UnknownExtensionsKeepEverything) {
    json doc = json::parse(R"({"extensionsUsed": ["EXT_future"], "accessors": [{}], "meshes": []})");
    const DataReferences before{{1}, {}};
    std::string why;
    EXPECT_FALSE(remove_orphaned_data(doc, before, why));
    EXPECT_EQ(why, "extension EXT_future may refer to accessors or bufferViews");
    EXPECT_EQ(doc["accessors"].size(), 1u);
}

}  // namespace
}  // namespace shrt
