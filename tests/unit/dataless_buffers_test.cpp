// Buffers without data (buffer_has_no_data): EXT_meshopt_compression's fallback buffer, or
// a placeholder. Writing and repacking keep them, and the views of them, and never read them;
// the compressed data the extension names is carried over byte for byte.
#include <gtest/gtest.h>

#include <filesystem>

#include "gltf/accessor.hpp"
#include "gltf/document.hpp"
#include "gltf/repack_buffers.hpp"
#include "gltf/resources.hpp"
#include "gltf/save_document.hpp"
#include "unit/document_files.hpp"

namespace shrt {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

using test::load;
using test::read_bytes;
using DatalessBuffers = test::DocumentFiles;

// Buffer 0: bytes 0..7; buffer 1: the fallback (no data); buffer 2: bytes 10..17 (base64
// "CgsMDQ4PEBE="). View 0 is plain, view 1 is compressed: its data is bytes 4..7 of buffer 2.
const char* kMeshopt = R"({"asset": {"version": "2.0"},
    "extensionsUsed": ["EXT_meshopt_compression"],
    "buffers": [{"uri": "data:application/octet-stream;base64,AAECAwQFBgc=", "byteLength": 8},
                {"byteLength": 24, "extensions": {"EXT_meshopt_compression": {"fallback": true}}},
                {"uri": "data:application/octet-stream;base64,CgsMDQ4PEBE=", "byteLength": 8}],
    "bufferViews": [{"buffer": 0, "byteOffset": 2, "byteLength": 4},
                    {"buffer": 1, "byteOffset": 12, "byteLength": 12, "byteStride": 4,
                     "extensions": {"EXT_meshopt_compression": {"buffer": 2, "byteOffset": 4, "byteLength": 4,
                                    "byteStride": 4, "count": 3, "mode": "ATTRIBUTES"}}}]})";

TEST_F(DatalessBuffers, TellsWhichBuffersHaveNoData) {
    Document gltf = from_json(R"({"asset": {"version": "2.0"},
        "buffers": [{"byteLength": 4}, {"uri": "a.bin", "byteLength": 4}, {"byteLength": 4}, 7]})");
    EXPECT_TRUE(buffer_has_no_data(gltf, 0));  // no uri, and a .gltf has no BIN chunk
    EXPECT_FALSE(buffer_has_no_data(gltf, 1));
    EXPECT_TRUE(buffer_has_no_data(gltf, 2));
    EXPECT_FALSE(buffer_has_no_data(gltf, 3));  // not a buffer: left to the readers
    EXPECT_FALSE(buffer_has_no_data(gltf, 4));  // no such buffer
    gltf.held_buffers[2] = HeldBuffer(std::string(4, 'x'));
    EXPECT_FALSE(buffer_has_no_data(gltf, 2));  // held by an operation
    EXPECT_EQ(packed_buffer_indices(gltf), (std::vector<size_t>{1, 0, 0, 0}));

    Document glb = from_json(R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4}, {"byteLength": 4}]})");
    glb.format = ContainerFormat::glb;
    EXPECT_FALSE(buffer_has_no_data(glb, 0));  // the BIN chunk
    EXPECT_TRUE(buffer_has_no_data(glb, 1));
    EXPECT_EQ(packed_buffer_indices(glb), (std::vector<size_t>{0, 1}));
}

TEST_F(DatalessBuffers, GlbOutputKeepsTheFallbackBufferAndMovesTheCompressedData) {
    ASSERT_TRUE(save_document(from_json(kMeshopt), (dir / "m.glb").string(), ContainerFormat::glb).ok);
    Document glb = load(dir / "m.glb");
    EXPECT_EQ(glb.json["buffers"].dump(),
              R"([{"byteLength":16},{"byteLength":24,"extensions":{"EXT_meshopt_compression":{"fallback":true}}}])");
    EXPECT_EQ(glb.json["bufferViews"][0].dump(), R"({"buffer":0,"byteOffset":2,"byteLength":4})");
    EXPECT_EQ(glb.json["bufferViews"][1].dump(),
              R"({"buffer":1,"byteOffset":12,"byteLength":12,"byteStride":4,"extensions":{"EXT_meshopt_compression":)"
              R"({"buffer":0,"byteOffset":12,"byteLength":4,"byteStride":4,"count":3,"mode":"ATTRIBUTES"}}})");
    std::string error;
    std::optional<std::string> bin = load_buffer(glb, 0, error);
    ASSERT_TRUE(bin) << error;
    EXPECT_EQ(*bin, std::string("\0\1\2\3\4\5\6\7\12\13\14\15\16\17\20\21", 16));
    EXPECT_EQ(bin->substr(12, 4), "\16\17\20\21");  // the compressed bytes, where the extension says
    // Written again as GLB, its JSON is kept as it is.
    EXPECT_TRUE(container_keeps_json(glb, ContainerFormat::glb));
    ASSERT_TRUE(save_document(glb, (dir / "again.glb").string(), ContainerFormat::glb).ok);
    EXPECT_EQ(read_bytes(dir / "again.glb"), read_bytes(dir / "m.glb"));
}

TEST_F(DatalessBuffers, AFallbackBufferFirstGoesAfterTheBinChunk) {
    Document doc = from_json(R"({"asset": {"version": "2.0"},
        "buffers": [{"byteLength": 12, "name": "fallback"},
                    {"uri": "data:application/octet-stream;base64,AAECAw==", "byteLength": 4, "name": "data"}],
        "bufferViews": [{"buffer": 0, "byteLength": 12}, {"buffer": 1, "byteOffset": 1, "byteLength": 2}]})");
    EXPECT_FALSE(container_keeps_json(doc, ContainerFormat::glb));
    ASSERT_TRUE(save_document(doc, (dir / "f.glb").string(), ContainerFormat::glb).ok);
    Document glb = load(dir / "f.glb");
    EXPECT_EQ(glb.json["buffers"].dump(), R"([{"byteLength":4,"name":"data"},{"byteLength":12,"name":"fallback"}])");
    EXPECT_EQ(glb.json["bufferViews"].dump(),
              R"([{"buffer":1,"byteLength":12},{"buffer":0,"byteOffset":1,"byteLength":2}])");
}

TEST_F(DatalessBuffers, WithoutAnyDataTheBinChunkHoldsFourZeroBytes) {
    Document doc = from_json(R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 12}],
        "bufferViews": [{"buffer": 0, "byteLength": 12}]})");
    ASSERT_TRUE(save_document(doc, (dir / "z.glb").string(), ContainerFormat::glb).ok);
    Document glb = load(dir / "z.glb");
    EXPECT_EQ(glb.json["buffers"].dump(), R"([{"byteLength":4},{"byteLength":12}])");
    EXPECT_EQ(glb.json["bufferViews"].dump(), R"([{"buffer":1,"byteLength":12}])");
    std::string error;
    EXPECT_EQ(load_buffer(glb, 0, error), std::string(4, '\0'));
}

TEST_F(DatalessBuffers, GltfOutputKeepsThemAsTheyAre) {
    Document doc = from_json(kMeshopt);
    EXPECT_TRUE(container_keeps_json(doc, ContainerFormat::gltf));
    ASSERT_TRUE(save_document(doc, (dir / "m.gltf").string(), ContainerFormat::gltf).ok);
    EXPECT_EQ(json::parse(read_bytes(dir / "m.gltf")).dump(), doc.json.dump());
    // From a GLB: the BIN chunk goes beside it, the fallback buffer stays without a uri.
    ASSERT_TRUE(save_document(doc, (dir / "m.glb").string(), ContainerFormat::glb).ok);
    Document glb = load(dir / "m.glb");
    ASSERT_TRUE(save_document(glb, (dir / "back.gltf").string(), ContainerFormat::gltf).ok);
    json back = json::parse(read_bytes(dir / "back.gltf"));
    EXPECT_EQ(back["buffers"].dump(),
              R"([{"byteLength":16,"uri":"back.bin"},)"
              R"({"byteLength":24,"extensions":{"EXT_meshopt_compression":{"fallback":true}}}])");
    EXPECT_EQ(back["bufferViews"], glb.json["bufferViews"]);
    EXPECT_EQ(read_bytes(dir / "back.bin"), std::string("\0\1\2\3\4\5\6\7\12\13\14\15\16\17\20\21", 16));
}

TEST_F(DatalessBuffers, RepackCopiesTheCompressedDataAndKeepsTheViewOnTheFallback) {
    Document doc = from_json(kMeshopt);
    BufferCache cache(doc);
    std::string error;
    ASSERT_TRUE(repack_buffers(doc, cache, error)) << error;
    // View 0's 4 bytes at 0, then the compressed 4 at 4; every input buffer was a data URI.
    EXPECT_EQ(doc.json["buffers"].dump(),
              R"([{"uri":"data:application/octet-stream;base64,AgMEBQ4PEBE=","byteLength":8},)"
              R"({"byteLength":24,"extensions":{"EXT_meshopt_compression":{"fallback":true}}}])");
    EXPECT_EQ(doc.json["bufferViews"][0].dump(), R"({"buffer":0,"byteOffset":0,"byteLength":4})");
    EXPECT_EQ(doc.json["bufferViews"][1].dump(),
              R"({"buffer":1,"byteOffset":12,"byteLength":12,"byteStride":4,"extensions":{"EXT_meshopt_compression":)"
              R"({"buffer":0,"byteOffset":4,"byteLength":4,"byteStride":4,"count":3,"mode":"ATTRIBUTES"}}})");
}

TEST_F(DatalessBuffers, RepackDropsAFallbackBufferNoViewNamesAnyMore) {
    Document doc = from_json(kMeshopt);
    doc.json["bufferViews"].erase(1);  // as a bake leaves it once it replaced the compressed view
    BufferCache cache(doc);
    std::string error;
    ASSERT_TRUE(repack_buffers(doc, cache, error)) << error;
    EXPECT_EQ(doc.json["buffers"].dump(), R"([{"uri":"data:application/octet-stream;base64,AgMEBQ==","byteLength":4}])");
}

TEST_F(DatalessBuffers, RepackOfAViewWithDataAndCompressedDataPacksBoth) {
    Document doc = from_json(R"({"asset": {"version": "2.0"},
        "buffers": [{"uri": "data:application/octet-stream;base64,AAECAwQFBgc=", "byteLength": 8}],
        "bufferViews": [{"buffer": 0, "byteOffset": 4, "byteLength": 3,
                         "extensions": {"EXT_meshopt_compression": {"buffer": 0, "byteOffset": 1, "byteLength": 2}}}]})");
    doc.held_buffers[1] = HeldBuffer(std::string("\x30\x31", 2));  // as an operation's new views hold theirs
    doc.json["buffers"].push_back({{"byteLength", 2u}});
    doc.json["bufferViews"].push_back({{"buffer", 1u}, {"byteLength", 2u}});
    BufferCache cache(doc);
    std::string error;
    ASSERT_TRUE(repack_buffers(doc, cache, error)) << error;
    EXPECT_EQ(doc.json["bufferViews"].dump(),
              R"([{"buffer":0,"byteOffset":0,"byteLength":3,"extensions":{"EXT_meshopt_compression":)"
              R"({"buffer":0,"byteOffset":4,"byteLength":2}}},{"buffer":0,"byteLength":2,"byteOffset":8}])");
    ASSERT_EQ(doc.json["buffers"].size(), 1u);
    EXPECT_EQ(doc.json["buffers"][0]["uri"], "data:application/octet-stream;base64,BAUGAAECAAAwMQ==");
}

TEST_F(DatalessBuffers, RepackOfOnlyViewsWithoutDataKeepsABufferZero) {
    Document doc = from_json(R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 12}],
        "bufferViews": [{"buffer": 0, "byteLength": 12}]})");
    BufferCache cache(doc);
    std::string error;
    ASSERT_TRUE(repack_buffers(doc, cache, error)) << error;
    EXPECT_EQ(doc.json["buffers"].dump(), R"([{"byteLength":4},{"byteLength":12}])");
    EXPECT_EQ(doc.json["bufferViews"].dump(), R"([{"buffer":1,"byteLength":12}])");
    ASSERT_TRUE(doc.held_buffers.count(0));
    EXPECT_EQ(doc.held_buffers[0].bytes(), std::string(4, '\0'));
}

}  // namespace
}  // namespace shrt
