// Reading and writing documents without loss: what tinygltf 2.7.0's writer loses (it drops
// extensions of accessors, bufferViews, buffers and samplers, sorts keys, drops unknown
// properties, loses null, [] and {} in extras, truncates 64-bit integers, writes an empty
// node as null, loses undecoded data-URI images) each has a check here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gltf/document.hpp"
#include "gltf/resources.hpp"
#include "gltf/save_document.hpp"
#include "io/asset_kind.hpp"
#include "io/byte_source.hpp"
#include "text/json_text.hpp"
#include "unit/document_files.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

using test::kData;
using test::load;
using test::read_bytes;
using Output = test::DocumentFiles;

TEST_F(Output, UnchangedDocumentComesBackIdentical) {
    Document doc = load(kData / "embedded.gltf");
    SaveResult r = save_document(doc, (dir / "out.gltf").string(), ContainerFormat::gltf);
    ASSERT_TRUE(r.ok) << r.error;
    json out = json::parse(read_bytes(dir / "out.gltf"));
    // Same keys, same order, same values: compare the serialisations, not just equality.
    EXPECT_EQ(out.dump(), doc.json.dump());
}

TEST_F(Output, WhatTinygltfLosesIsKept) {
    Document doc = load(kData / "embedded.gltf");
    ASSERT_TRUE(save_document(doc, (dir / "out.gltf").string(), ContainerFormat::gltf).ok);
    json out = json::parse(read_bytes(dir / "out.gltf"));
    EXPECT_EQ(out["accessors"][0]["extensions"]["EXT_example_accessor"]["kept"], true);
    EXPECT_EQ(out["bufferViews"][0]["extensions"]["EXT_example_view"]["kept"], 1);
    EXPECT_EQ(out["buffers"][0]["extensions"]["EXT_example_buffer"]["kept"], true);
    EXPECT_TRUE(out["samplers"][0]["extensions"]["EXT_example_sampler"].is_object());
    EXPECT_EQ(out["x_unknown_top_level"]["kept"], "verbatim");
    EXPECT_TRUE(out["asset"]["extras"]["nothing"].is_null());
    EXPECT_EQ(out["asset"]["extras"]["empty_list"], json::array());
    EXPECT_EQ(out["asset"]["extras"]["empty_object"], json::object());
    EXPECT_EQ(out["scenes"][0]["extras"]["id"].get<int64_t>(), 9007199254740993LL);  // not representable as a double
    EXPECT_EQ(out["nodes"][0]["extras"]["weight_class"].get<uint64_t>(), 18446744073709551615ULL);
    EXPECT_EQ(out["nodes"][10], json::object());
    EXPECT_EQ(out["images"][0]["uri"], doc.json["images"][0]["uri"]);
    std::vector<std::string> keys;
    for (auto it = out["asset"].begin(); it != out["asset"].end(); ++it) keys.push_back(it.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"version", "generator", "extras"}));  // not sorted
    // Raw text checks: the 64-bit integers are written as integers.
    std::string text = read_bytes(dir / "out.gltf");
    EXPECT_NE(text.find("9007199254740993"), std::string::npos);
    EXPECT_NE(text.find("18446744073709551615"), std::string::npos);
}

TEST_F(Output, NegativeZeroKeepsItsSign) {
    std::string error;
    json j = json::parse(R"({"asset": {"version": "2.0", "extras": {"z": -0.0, "one": 1.5}}})");
    std::optional<Document> doc = load_document_from(memory_source(j.dump()), "mem", dir, LoadOptions{}, error);
    ASSERT_TRUE(doc) << error;
    ASSERT_TRUE(save_document(*doc, (dir / "z.gltf").string(), ContainerFormat::gltf).ok);
    std::string text = read_bytes(dir / "z.gltf");
    EXPECT_NE(text.find("\"z\": -0.0"), std::string::npos) << text;
    EXPECT_TRUE(std::signbit(json::parse(text)["asset"]["extras"]["z"].get<double>()));
}

TEST_F(Output, GlbOutputMergesBuffersIntoOneBinChunk) {
    Document doc = load(kData / "scene.gltf");
    ASSERT_TRUE(save_document(doc, (dir / "out.glb").string(), ContainerFormat::glb).ok);
    Document glb = load(dir / "out.glb");
    EXPECT_EQ(glb.format, ContainerFormat::glb);
    ASSERT_EQ(glb.json["buffers"].size(), 1u);
    EXPECT_FALSE(glb.json["buffers"][0].contains("uri"));
    EXPECT_EQ(glb.json["buffers"][0]["extensions"], doc.json["buffers"][0]["extensions"]);
    std::string error;
    std::optional<std::string> bin = load_buffer(glb, 0, error);
    ASSERT_TRUE(bin) << error;
    EXPECT_EQ(bin->substr(0, 380), read_bytes(kData / "scene.bin"));  // then the image (embed_images_test)
    EXPECT_FALSE(fs::exists(dir / "checker tex.png"));
}

TEST_F(Output, MergingSeveralBuffersMovesViewOffsets) {
    json j = json::parse(R"({"asset": {"version": "2.0"},
        "buffers": [{"uri": "data:application/octet-stream;base64,AAEC", "byteLength": 3},
                    {"uri": "data:application/octet-stream;base64,BAUGBw==", "byteLength": 4}],
        "bufferViews": [{"buffer": 1, "byteLength": 4}, {"buffer": 0, "byteOffset": 1, "byteLength": 2}]})");
    std::string error;
    std::optional<Document> doc = load_document_from(memory_source(j.dump()), "mem", dir, LoadOptions{}, error);
    ASSERT_TRUE(doc) << error;
    ASSERT_TRUE(save_document(*doc, (dir / "m.glb").string(), ContainerFormat::glb).ok);
    Document glb = load(dir / "m.glb");
    EXPECT_EQ(glb.json["bufferViews"][0]["byteOffset"], 4);  // 3 bytes padded to 4
    EXPECT_EQ(glb.json["bufferViews"][0]["buffer"], 0);
    EXPECT_EQ(glb.json["bufferViews"][1]["byteOffset"], 1);
    EXPECT_EQ(*load_buffer(glb, 0, error), std::string("\0\1\2\0\4\5\6\7", 8));
}

TEST_F(Output, GltfFromGlbPutsBinBesideIt) {
    Document doc = load(kData / "scene.glb");
    ASSERT_TRUE(save_document(doc, (dir / "x.gltf").string(), ContainerFormat::gltf).ok);
    json out = json::parse(read_bytes(dir / "x.gltf"));
    EXPECT_EQ(out["buffers"][0]["uri"], "x.bin");
    EXPECT_EQ(read_bytes(dir / "x.bin"), read_bytes(kData / "scene.bin"));
}

TEST_F(Output, MovedGltfCopiesExternalFiles) {
    Document doc = load(kData / "scene.gltf");
    ASSERT_TRUE(save_document(doc, (dir / "moved.gltf").string(), ContainerFormat::gltf).ok);
    EXPECT_EQ(read_bytes(dir / "scene.bin"), read_bytes(kData / "scene.bin"));
    EXPECT_EQ(read_bytes(dir / "checker tex.png"), read_bytes(kData / "checker tex.png"));
}

TEST(Document, ReadsOnlyTheJsonChunkOfAGlb) {
    std::string error;
    std::optional<Document> doc = load_document((kData / "scene.glb").string(), LoadOptions{}, error);
    ASSERT_TRUE(doc) << error;
    ASSERT_TRUE(doc->bin);
    EXPECT_EQ(doc->bin->length, 380u);
}

TEST(Document, ErrorsNameTheProblem) {
    std::string error;
    auto load_text = [&](const std::string& text) {
        return load_document_from(memory_source(text), "mem", ".", LoadOptions{}, error);
    };
    EXPECT_FALSE(load_text("{"));
    EXPECT_EQ(error.substr(0, 18), "JSON: parse error ");
    EXPECT_FALSE(load_text("[]"));
    EXPECT_EQ(error, "not glTF: neither JSON ('{') nor GLB ('glTF' magic)");
    LoadOptions as_gltf;
    as_gltf.format = ContainerFormat::gltf;
    EXPECT_FALSE(load_document_from(memory_source("[]"), "mem", ".", as_gltf, error));
    EXPECT_EQ(error, "JSON: the document is not an object");
    EXPECT_FALSE(load_text(R"({"asset": {"version": "1.0"}})"));
    EXPECT_EQ(error, "asset.version: '1.0', only glTF 2.x is supported");
    EXPECT_FALSE(load_text("{}"));
    EXPECT_EQ(error, "asset: missing (not a glTF 2.0 document)");
    EXPECT_FALSE(load_document("/nonexistent/x.gltf", LoadOptions{}, error));
    EXPECT_EQ(error, "cannot open: No such file or directory");
}

TEST(Document, TellsGltfJsonAndExtensions) {
    EXPECT_TRUE(starts_like_json_object("{}"));
    EXPECT_TRUE(starts_like_json_object(" \r\n\t{"));
    EXPECT_TRUE(starts_like_json_object("\xEF\xBB\xBF{"));
    EXPECT_FALSE(starts_like_json_object("[]"));
    EXPECT_FALSE(starts_like_json_object("v 0 0 0"));
    EXPECT_FALSE(starts_like_json_object(""));
    EXPECT_EQ(kind_from_extension("a/B.GLTF"), AssetKind::gltf);
    EXPECT_EQ(kind_from_extension("x.Glb"), AssetKind::glb);
    EXPECT_EQ(kind_from_extension("mesh.obj"), AssetKind::obj);
    EXPECT_EQ(kind_from_extension("-"), AssetKind::unknown);
    EXPECT_EQ(format_from_extension("out.GLB"), ContainerFormat::glb);
    EXPECT_EQ(format_from_extension("out.obj"), std::nullopt);
}

// Writing a document (rewrite, bake) walks it recursively: 100000 levels overflowed the
// stack there. Refused when read, at the first bracket past 512 levels; brackets in
// strings do not count.
TEST(Document, DeepNestingIsAnErrorNotACrash) {
    const std::string head = R"({"asset": {"version": "2.0"}, "extras": )";
    auto nested = [&](size_t levels) {
        return head + std::string(levels, '[') + R"("[[[{{{\"")" + std::string(levels, ']') + "}";
    };
    std::string error;
    EXPECT_FALSE(load_document_from(memory_source(nested(100000)), "mem", ".", LoadOptions{}, error));
    EXPECT_EQ(error, "JSON: byte " + std::to_string(head.size() + 512) +
                         ": arrays and objects nested deeper than 512 levels");
    EXPECT_FALSE(load_document_from(memory_source(nested(512)), "mem", ".", LoadOptions{}, error));
    std::optional<Document> doc = load_document_from(memory_source(nested(511)), "mem", ".", LoadOptions{}, error);
    ASSERT_TRUE(doc) << error;  // 511 arrays in the top-level object: 512 levels
    EXPECT_EQ(dump_json(doc->json).size(), nested(511).size() - 4);  // written back without the 4 spaces
}

// UTF-16 is named as such, and a file named .glb gets the GLB check's message.
TEST(Document, Utf16AndBadGlbMagicSayWhatIsWrong) {
    std::string error;
    const std::string utf16("\xFF\xFE{\0}\0", 6);
    EXPECT_FALSE(load_document_from(memory_source(utf16), "a.gltf", ".", LoadOptions{}, error));
    EXPECT_EQ(error, "JSON: UTF-16 text (byte-order mark FF FE); glTF JSON must be UTF-8");
    LoadOptions as_gltf;
    as_gltf.format = ContainerFormat::gltf;
    EXPECT_FALSE(load_document_from(memory_source(std::string("\xFE\xFF\0{\0}", 6)), "-", ".", as_gltf, error));
    EXPECT_EQ(error, "JSON: UTF-16 text (byte-order mark FE FF); glTF JSON must be UTF-8");
    EXPECT_FALSE(load_document_from(memory_source(std::string("glTf\2\0\0\0", 8)), "x.GLB", ".", LoadOptions{}, error));
    EXPECT_EQ(error, "GLB: file of 8 bytes is shorter than the 12-byte header");
    EXPECT_FALSE(load_document_from(memory_source(std::string("glTf\2\0\0\0\x0c\0\0\0", 12)), "x.glb", ".",
                                    LoadOptions{}, error));
    EXPECT_EQ(error, "GLB: bad magic 0x66546C67");
    EXPECT_FALSE(load_document_from(memory_source("glTf"), "x.gltf", ".", LoadOptions{}, error));
    EXPECT_EQ(error, "not glTF: neither JSON ('{') nor GLB ('glTF' magic)");
}

}  // namespace
}  // namespace shrt
