// bake reads float vertex data a range of elements at a time and everything else whole;
// both ways must give the same document, messages and counts, across range boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "gltf/uri.hpp"
#include "io/byte_source.hpp"
#include "ops/bake_transforms.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

constexpr uint32_t kSeed = 20261217;

// Appends `values` as float32 (or uint16/uint32 for indices) and a view + accessor of them.
struct Builder {
    json doc = {{"asset", {{"version", "2.0"}}}, {"scene", 0u}, {"scenes", json::array({{{"nodes", json::array()}}})}};
    std::string bin;

    size_t floats(const std::vector<float>& values, const char* type, bool bounds) {
        const size_t components = std::string(type) == "VEC4" ? 4 : 3;
        json accessor = {{"bufferView", add_view(values.data(), values.size() * 4)},
                         {"componentType", 5126u},
                         {"count", values.size() / components},
                         {"type", type}};
        if (bounds) {
            accessor["min"] = json::array();
            accessor["max"] = json::array();
            for (size_t c = 0; c < components; ++c) {
                float lo = values[c], hi = values[c];
                for (size_t i = c; i < values.size(); i += components) lo = std::min(lo, values[i]), hi = std::max(hi, values[i]);
                accessor["min"].push_back(lo);
                accessor["max"].push_back(hi);
            }
        }
        doc["accessors"].push_back(accessor);
        return doc["accessors"].size() - 1;
    }
    template <typename T>
    size_t indices(const std::vector<T>& values) {
        doc["accessors"].push_back({{"bufferView", add_view(values.data(), values.size() * sizeof(T))},
                                    {"componentType", sizeof(T) == 2 ? 5123u : 5125u},
                                    {"count", values.size()},
                                    {"type", "SCALAR"}});
        return doc["accessors"].size() - 1;
    }
    size_t add_view(const void* data, size_t bytes) {
        while (bin.size() % 4) bin.push_back('\0');
        doc["bufferViews"].push_back({{"buffer", 0u}, {"byteOffset", bin.size()}, {"byteLength", bytes}});
        bin.append(static_cast<const char*>(data), bytes);
        return doc["bufferViews"].size() - 1;
    }
    void node(json n) {
        doc["nodes"].push_back(std::move(n));
        doc["scenes"][0]["nodes"].push_back(doc["nodes"].size() - 1);
    }
    Document document() {
        doc["buffers"] = json::array({{{"byteLength", bin.size()},
                                       {"uri", "data:application/octet-stream;base64," + encode_base64(bin)}}});
        Document d;
        d.name = "ranged.gltf";
        d.base_dir = ".";
        d.json = json::parse(doc.dump());  // as read from a file
        d.source = memory_source("");
        return d;
    }
};

std::vector<float> random_floats(std::mt19937& rng, size_t n, float scale) {
    std::uniform_real_distribution<float> u(-scale, scale);
    std::vector<float> v(n);
    for (float& x : v) x = u(rng);
    return v;
}

// A mesh of `vertices` vertices (several ranges of 4096) with normals, tangents, morph
// targets with normal and tangent deltas, and 16- and 32-bit indices, drawn under an
// identity, a mirror with non-uniform scale and a shear. Some normals are zero, in
// different ranges, so the counts of those left as they were add up across ranges.
Builder big_mesh(std::mt19937& rng, size_t vertices) {
    Builder b;
    std::vector<float> normals = random_floats(rng, 3 * vertices, 1.0f);
    for (size_t i : {size_t{5}, size_t{4100}, vertices - 1}) normals[3 * i] = normals[3 * i + 1] = normals[3 * i + 2] = 0;
    std::vector<float> tangents = random_floats(rng, 4 * vertices, 1.0f);
    for (size_t i = 3; i < tangents.size(); i += 4) tangents[i] = i % 8 == 3 ? 1.0f : -1.0f;
    std::vector<uint16_t> short_indices(3 * (vertices / 3));
    std::vector<uint32_t> int_indices(short_indices.size());
    for (size_t i = 0; i < short_indices.size(); ++i)
        short_indices[i] = static_cast<uint16_t>(int_indices[i] = static_cast<uint32_t>((i * 7919) % vertices));
    const size_t p = b.floats(random_floats(rng, 3 * vertices, 10.0f), "VEC3", true);
    const size_t n = b.floats(normals, "VEC3", false);
    const size_t t = b.floats(tangents, "VEC4", false);
    const size_t dp = b.floats(random_floats(rng, 3 * vertices, 0.5f), "VEC3", true);
    const size_t dn = b.floats(random_floats(rng, 3 * vertices, 0.1f), "VEC3", false);
    const size_t dt = b.floats(random_floats(rng, 3 * vertices, 0.1f), "VEC3", false);
    const json attributes = {{"POSITION", p}, {"NORMAL", n}, {"TANGENT", t}};
    const json targets = json::array({{{"POSITION", dp}, {"NORMAL", dn}, {"TANGENT", dt}}});
    b.doc["meshes"] = json::array(
        {{{"primitives", json::array({{{"attributes", attributes}, {"targets", targets}, {"indices", b.indices(short_indices)}}})}},
         {{"primitives", json::array({{{"attributes", attributes}, {"indices", b.indices(int_indices)}},
                                      {{"attributes", attributes}, {"mode", 5u}}})}}});
    for (size_t mesh : {0u, 1u}) {
        b.node({{"mesh", mesh}});
        b.node({{"mesh", mesh}, {"translation", {1.5, -2, 3}}, {"scale", {-1.0, 2.5, 0.25}}});
        b.node({{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0.25, 2, 0, 4, 5, 6, 1}}});
    }
    return b;
}

struct Baked {
    std::string document;
    BakeResult result;
};

Baked bake(Builder b, bool whole) {
    Document doc = b.document();
    BakeOptions options;
    options.whole_accessors = whole;
    options.jobs = 2;
    Baked out{"", bake_transforms(doc, options)};
    out.document = doc.json.dump();
    return out;
}

void expect_same(const Baked& ranged, const Baked& whole, uint32_t seed) {
    EXPECT_EQ(ranged.result.ok, whole.result.ok) << "seed " << seed;
    EXPECT_EQ(ranged.result.errors, whole.result.errors) << "seed " << seed;
    EXPECT_EQ(ranged.result.warnings, whole.result.warnings) << "seed " << seed;
    EXPECT_EQ(ranged.result.primitives_reversed, whole.result.primitives_reversed) << "seed " << seed;
    EXPECT_TRUE(ranged.document == whole.document) << "seed " << seed;  // not printed: megabytes
}

TEST(BakeRangedRead, GivesTheDocumentAndMessagesOfWholeReads) {
    for (uint32_t seed = kSeed; seed < kSeed + 3; ++seed) {
        std::mt19937 rng(seed);
        const Builder b = big_mesh(rng, 4096 * 2 + 1000 + seed % 2);
        const Baked ranged = bake(b, false), whole = bake(b, true);
        ASSERT_TRUE(whole.result.ok) << "seed " << seed << ": " << whole.result.errors[0];
        expect_same(ranged, whole, seed);
        // The three zero normals (one accessor for both meshes), and the deltas on them,
        // under the mirror and the shear (the identity node leaves its mesh as it is).
        size_t zero_normals = 0, zero_deltas = 0;
        for (const std::string& w : ranged.result.warnings) {
            zero_normals += w.find(": 3 of " + std::to_string(b.doc["accessors"][1]["count"].get<size_t>()) +
                                   " NORMAL values map to zero length") != std::string::npos;
            zero_deltas += w.find(": 3 of " + std::to_string(b.doc["accessors"][1]["count"].get<size_t>()) +
                                  " target NORMAL values map to zero length") != std::string::npos;
        }
        EXPECT_EQ(zero_normals, 2u) << "seed " << seed;
        EXPECT_EQ(zero_deltas, 2u) << "seed " << seed;
    }
}

// The first element that cannot be baked is named whichever range it lies in.
TEST(BakeRangedRead, NamesTheFirstNonFiniteElementOfAnyRange) {
    std::mt19937 rng(kSeed);
    Builder b = big_mesh(rng, 4096 * 2 + 7);
    float nan = std::nanf(""), inf = INFINITY;
    // POSITION (accessor 0) element 4097 and 8000: the first is reported.
    std::memcpy(b.bin.data() + 4097 * 12 + 4, &nan, 4);
    std::memcpy(b.bin.data() + 8000 * 12, &inf, 4);
    const Baked ranged = bake(b, false), whole = bake(b, true);
    ASSERT_FALSE(whole.result.ok);
    ASSERT_EQ(ranged.result.errors.size(), 1u);
    EXPECT_NE(ranged.result.errors[0].find("accessors[0] element 4097 holds NaN or infinity"), std::string::npos)
        << ranged.result.errors[0];
    expect_same(ranged, whole, kSeed);
}

}  // namespace
}  // namespace shrt
