// The GLB container checks (glTF 2.0 §4.4), on hand-built byte strings.
#include <gtest/gtest.h>

#include "gltf/glb.hpp"

namespace shrt {
namespace {

void put32(std::string& s, size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) s[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}

std::string error_of(const std::string& bytes) {
    std::string error;
    auto layout = read_glb_layout(*memory_source(bytes), error);
    return layout ? "" : error;
}

const std::string kJson = R"({"asset":{"version":"2.0"}})";  // 27 bytes, padded to 28

TEST(Glb, WriteThenReadLayout) {
    std::string bin = "abcde";
    std::string glb = write_glb(kJson, &bin);
    EXPECT_EQ(glb.size(), 12u + 8 + 28 + 8 + 8);
    std::string error;
    auto layout = read_glb_layout(*memory_source(glb), error);
    ASSERT_TRUE(layout) << error;
    EXPECT_EQ(layout->json.offset, 20u);
    EXPECT_EQ(layout->json.length, 28u);
    ASSERT_TRUE(layout->bin);
    EXPECT_EQ(layout->bin->offset, 56u);
    EXPECT_EQ(layout->bin->length, 8u);
    EXPECT_EQ(glb.substr(20 + 27, 1), " ");  // JSON padded with spaces
    EXPECT_EQ(glb.substr(56 + 5, 3), std::string(3, '\0'));  // BIN with zeros
}

TEST(Glb, BinIsOptional) {
    std::string error;
    auto layout = read_glb_layout(*memory_source(write_glb(kJson, nullptr)), error);
    ASSERT_TRUE(layout) << error;
    EXPECT_FALSE(layout->bin);
}

TEST(Glb, TruncatedAtEveryChunkBoundaryIsRefused) {
    std::string bin = "12345678";
    std::string glb = write_glb(kJson, &bin);
    for (size_t cut : {size_t{0}, size_t{4}, size_t{11}, size_t{12}, size_t{16}, size_t{20}, size_t{47}, size_t{48},
                       size_t{52}, size_t{56}, glb.size() - 1}) {
        std::string part = glb.substr(0, cut);
        EXPECT_NE(error_of(part), "") << "cut at " << cut;
    }
}

TEST(Glb, HeaderChecks) {
    std::string glb = write_glb(kJson, nullptr);
    std::string bad = glb;
    bad[0] = 'x';
    EXPECT_EQ(error_of(bad), "GLB: bad magic 0x46546C78");
    bad = glb;
    put32(bad, 4, 1);
    EXPECT_EQ(error_of(bad), "GLB: version 1, only 2 is supported");
    bad = glb;
    put32(bad, 8, 1000);
    EXPECT_EQ(error_of(bad), "GLB: header declares 1000 bytes, file has 48");
    EXPECT_EQ(error_of(glb.substr(0, 10)), "GLB: file of 10 bytes is shorter than the 12-byte header");
}

TEST(Glb, ChunkChecks) {
    std::string glb = write_glb(kJson, nullptr);
    std::string bad = glb;
    put32(bad, 12, 1000);
    EXPECT_EQ(error_of(bad), "GLB: chunk 0 at byte 12: length 1000 runs past the end of the file");
    bad = glb;
    put32(bad, 16, kChunkBin);
    EXPECT_EQ(error_of(bad), "GLB: chunk 0 at byte 12: first chunk is 0x004E4942, not JSON");
    // A chunk length that is not a multiple of 4.
    bad = glb;
    put32(bad, 12, 27);
    bad.resize(12 + 8 + 27);
    put32(bad, 8, static_cast<uint32_t>(bad.size()));
    EXPECT_EQ(error_of(bad), "GLB: chunk 0 at byte 12: length 27 is not a multiple of 4");
    // BIN as a third chunk, after an unknown one.
    std::string two = write_glb(kJson, nullptr);
    std::string extra(8, '\0'), binchunk(8, '\0');
    put32(extra, 0, 0), put32(extra, 4, 0x12345678);
    put32(binchunk, 0, 0), put32(binchunk, 4, kChunkBin);
    two += extra + binchunk;
    put32(two, 8, static_cast<uint32_t>(two.size()));
    EXPECT_EQ(error_of(two), "GLB: chunk 2 at byte 56: BIN chunk must be the second chunk");
    // Unknown chunks alone are ignored.
    std::string ignored = write_glb(kJson, nullptr) + extra;
    put32(ignored, 8, static_cast<uint32_t>(ignored.size()));
    EXPECT_EQ(error_of(ignored), "");
}

// The pieces around the JSON and the BIN bytes, spelled out byte by byte (glTF 2.0 §4.4:
// the JSON padded with spaces, the BIN with zeros, each chunk to 4 bytes), for every
// padding of each; write_glb joins the same pieces.
TEST(Glb, PiecesAroundTheJsonAndTheBinFrameThemAsTheSpecSays) {
    auto le32 = [](uint32_t v) {
        std::string out(4, '\0');
        for (int i = 0; i < 4; ++i) out[static_cast<size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xFF);
        return out;
    };
    for (size_t j = 1; j <= 4; ++j) {
        const std::string json = "{" + std::string(j - 1, ' ');  // 1 to 4 bytes: every padding
        const uint32_t json_padded = 4;
        for (size_t n = 0; n <= 5; ++n) {
            const std::string bin(n, 'b');
            const uint64_t size = n;
            const uint32_t bin_padded = static_cast<uint32_t>((n + 3) / 4 * 4);
            const std::string expected = "glTF" + le32(2) + le32(12 + 8 + json_padded + 8 + bin_padded) + le32(json_padded) +
                                         "JSON" + json + std::string(json_padded - j, ' ') + le32(bin_padded) +
                                         std::string("BIN\0", 4) + bin + std::string(bin_padded - n, '\0');
            EXPECT_EQ(glb_before_json(j, &size) + json + glb_after_json(j, &size) + bin + std::string(glb_tail(size)),
                      expected)
                << j << " " << n;
            EXPECT_EQ(write_glb(json, &bin), expected) << j << " " << n;
        }
        const std::string alone = "glTF" + le32(2) + le32(12 + 8 + json_padded) + le32(json_padded) + "JSON" + json +
                                  std::string(json_padded - j, ' ');
        EXPECT_EQ(glb_before_json(j, nullptr) + json + glb_after_json(j, nullptr), alone) << j;
        EXPECT_EQ(write_glb(json, nullptr), alone) << j;
    }
}

}  // namespace
}  // namespace shrt
