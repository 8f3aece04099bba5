// bake reads float vertex data a range of elements at a time and everything else whole;
// both ways must give the same document, messages and counts, across range boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <filesystem>
#include <fstream>

#include "gltf/save_document.hpp"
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
// targets with normal and tangent deltas, and 16- and 32-bit indices (and a strip and a
// list without any), drawn under an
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
                                      {{"attributes", attributes}, {"mode", 5u}},
                                      {{"attributes", attributes}}})}}});
    for (size_t mesh : {0u, 1u}) {
        b.node({{"mesh", mesh}});
        b.node({{"mesh", mesh}, {"translation", {1.5, -2, 3}}, {"scale", {-1.0, 2.5, 0.25}}});
        b.node({{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0.25, 2, 0, 4, 5, 6, 1}}});
    }
    return b;
}

struct RangedBake {
    std::string document;
    BakeResult result;
};

RangedBake bake(Builder b, bool whole) {
    Document doc = b.document();
    BakeOptions options;
    options.whole_accessors = whole;
    options.jobs = 2;
    RangedBake out{"", bake_transforms(doc, options)};
    out.document = doc.json.dump();
    return out;
}

void expect_same(const RangedBake& ranged, const RangedBake& whole, uint32_t seed) {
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
        const RangedBake ranged = bake(b, false), whole = bake(b, true);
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
    const RangedBake ranged = bake(b, false), whole = bake(b, true);
    ASSERT_FALSE(whole.result.ok);
    ASSERT_EQ(ranged.result.errors.size(), 1u);
    EXPECT_NE(ranged.result.errors[0].find("accessors[0] element 4097 holds NaN or infinity"), std::string::npos)
        << ranged.result.errors[0];
    expect_same(ranged, whole, kSeed);
}

// Large float data without min/max (here NORMAL, TANGENT and the normal and tangent
// deltas) is made while the output is written. From a GLB (data in a file, not a data URI)
// to a GLB, as `shrt bake` does it: the file and the result must be those of making
// everything first, for a success, and for failures in data made later, in data made
// first, and in both.
namespace fs = std::filesystem;

struct Written {
    bool made_later = false;  // the bake left data to make while writing
    BakeResult result;
    std::optional<std::string> bytes;  // of the output, if it exists
    size_t files = 0;                  // in the output's folder, the input included
};

Written bake_to_file(Builder b, bool later, const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("shrt-later-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string input = (dir / "in.glb").string(), output = (dir / "out.glb").string();
    std::string error;
    EXPECT_TRUE(save_document(b.document(), input, ContainerFormat::glb, {}).ok);
    std::optional<Document> doc = load_document(input, LoadOptions{}, error);
    EXPECT_TRUE(doc) << error;
    BakeOptions options;
    options.jobs = 2;
    options.make_later = later;
    Written w;
    w.result = bake_transforms(*doc, options);
    w.made_later = w.result.later != nullptr;
    if (w.result.ok) {
        const SaveResult saved = save_document(*doc, output, ContainerFormat::glb, {});
        finish_later(w.result);
        EXPECT_EQ(saved.ok, w.result.ok) << saved.error;
    }
    if (fs::exists(output)) {
        std::ifstream in(output, std::ios::binary);
        w.bytes = std::string(std::istreambuf_iterator<char>(in), {});
    }
    w.files = static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
    doc.reset();  // Windows removes no file that is open or mapped
    fs::remove_all(dir);
    return w;
}

void expect_same(const Written& later, const Written& first, const std::string& what) {
    EXPECT_EQ(later.result.ok, first.result.ok) << what;
    EXPECT_EQ(later.result.errors, first.result.errors) << what;
    EXPECT_EQ(later.result.warnings, first.result.warnings) << what;
    EXPECT_EQ(later.result.meshes_baked, first.result.meshes_baked) << what;
    EXPECT_EQ(later.result.primitives_reversed, first.result.primitives_reversed) << what;
    EXPECT_EQ(later.result.accessors_promoted, first.result.accessors_promoted) << what;
    EXPECT_EQ(later.result.kept.size(), first.result.kept.size()) << what;
    EXPECT_EQ(later.bytes.has_value(), first.bytes.has_value()) << what;
    EXPECT_TRUE(later.bytes == first.bytes) << what;  // not printed: megabytes
    EXPECT_EQ(later.files, first.files) << what;
}

TEST(BakeLater, WritesWhatMakingAllFirstWrites) {
    for (uint32_t seed = kSeed; seed < kSeed + 2; ++seed) {
        std::mt19937 rng(seed);
        // Large enough for the index lists to be made later too (64 KiB of 16-bit ones).
        const Builder b = big_mesh(rng, 33000 + seed % 2);
        const Written later = bake_to_file(b, true, "a"), first = bake_to_file(b, false, "b");
        EXPECT_TRUE(later.made_later) << "seed " << seed;
        EXPECT_FALSE(first.made_later) << "seed " << seed;
        ASSERT_TRUE(first.result.ok) << "seed " << seed << ": " << first.result.errors[0];
        EXPECT_EQ(later.files, 2u);
        // The zero normals' warnings come from data made later, among others made first.
        EXPECT_EQ(later.result.warnings.size(), 4u) << "seed " << seed;
        expect_same(later, first, "seed " + std::to_string(seed));
    }
}

TEST(BakeLater, FailsAsMakingAllFirstFails) {
    std::mt19937 rng(kSeed);
    Builder clean = big_mesh(rng, 4096 * 2 + 1000);
    // And last, a triangle made first, with a zero normal: its warning comes after any
    // failure in the meshes before it, and must not be reported with that failure.
    const size_t p = clean.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    const size_t n = clean.floats({0, 0, 1, 0, 0, 0, 0, 0, 1}, "VEC3", false);
    clean.doc["meshes"].push_back({{"primitives", json::array({{{"attributes", {{"POSITION", p}, {"NORMAL", n}}}}})}});
    clean.node({{"mesh", 2u}, {"scale", {-1.0, 1.0, 1.0}}});
    // And first in mesh 0, a triangle of int8 positions (KHR_mesh_quantization), promoted
    // to float under the scales: a count the result keeps up to a failure.
    const int8_t q[] = {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
    clean.doc["accessors"].push_back({{"bufferView", clean.add_view(q, sizeof q)},
                                      {"componentType", 5120u},
                                      {"count", 3u},
                                      {"type", "VEC3"},
                                      {"min", {0, 0, 0}},
                                      {"max", {1, 1, 0}}});
    clean.doc["bufferViews"].back()["byteStride"] = 4u;
    json& first_primitives = clean.doc["meshes"][0]["primitives"];
    first_primitives.insert(first_primitives.begin(),
                            json{{"attributes", {{"POSITION", clean.doc["accessors"].size() - 1}}}});
    const float nan = std::nanf(""), inf = INFINITY;
    // Accessors: 0 POSITION, 1 NORMAL, 2 TANGENT, 3 4 5 the target's. Planned after the
    // int8 triangle, targets first: 3 (made first, with min/max), 4 and 5 (made later:
    // their zero normals warn), then 0 (made first), 1 and 2 (later).
    struct Damage {
        const char* what;
        std::vector<std::pair<size_t, size_t>> at;  // (accessor, float index)
        bool made_later;                            // the failure is met while writing
        std::string error;                          // what the failure names
        size_t warnings;                            // before it (the promotion, zero normals)
    };
    const Damage cases[] = {
        {"made later", {{2, 4 * 5000 + 1}}, true, "accessors[2] element 5000", 4},
        {"made first, after data made later", {{0, 3 * 7}}, false, "accessors[0] element 7", 2},
        {"made later, then made first", {{4, 3 * 9000}, {0, 3 * 10}}, false, "accessors[4] element 9000", 1},
        {"made first, then made later", {{3, 3 * 6000}, {2, 4 * 5000 + 1}}, false, "accessors[3] element 6000", 1},
    };
    for (const Damage& d : cases) {
        Builder b = clean;
        for (auto [accessor, index] : d.at) {
            const size_t view = b.doc["accessors"][accessor]["bufferView"].get<size_t>();
            const size_t at = b.doc["bufferViews"][view]["byteOffset"].get<size_t>() + 4 * index;
            std::memcpy(b.bin.data() + at, index % 2 ? &nan : &inf, 4);
        }
        const Written later = bake_to_file(b, true, "c"), first = bake_to_file(b, false, "d");
        ASSERT_FALSE(first.result.ok) << d.what;
        ASSERT_EQ(first.result.errors.size(), 1u) << d.what;
        EXPECT_NE(first.result.errors[0].find(d.error), std::string::npos) << d.what << ": " << first.result.errors[0];
        EXPECT_EQ(later.made_later, d.made_later) << d.what;
        EXPECT_EQ(first.result.warnings.size(), d.warnings) << d.what;
        EXPECT_EQ(first.result.accessors_promoted, 1u) << d.what;
        EXPECT_FALSE(later.bytes) << d.what;
        EXPECT_EQ(later.files, 1u) << d.what;  // the input alone: no output, no temporary file
        expect_same(later, first, d.what);
    }
}

}  // namespace
}  // namespace shrt
