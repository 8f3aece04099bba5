// A rebuilt buffer is kept as pieces of the memory it came from: these tests check that
// ranges are shared, not copied, that the memory outlives the buffers it came from, and
// that repacking a document's views points into the loaded input instead of copying it.
#include <gtest/gtest.h>

#include "gltf/accessor.hpp"
#include "gltf/document.hpp"
#include "gltf/held_buffer.hpp"
#include "gltf/repack_buffers.hpp"

namespace shrt {
namespace {

bool inside(std::string_view piece, std::string_view whole) {
    return piece.data() >= whole.data() && piece.data() + piece.size() <= whole.data() + whole.size();
}

TEST(HeldBuffer, PaddingAndJoinedBytes) {
    HeldBuffer b(std::string("abc"));
    b.pad_to(4);
    EXPECT_EQ(b.size(), 4u);
    b.pad_to(4);
    EXPECT_EQ(b.size(), 4u);
    static const char xyz[] = "xyz";
    b.append(std::string_view(xyz, 3), nullptr);
    b.pad_to(8);
    EXPECT_EQ(b.size(), 8u);
    EXPECT_EQ(b.bytes(), std::string_view("abc\0xyz\0", 8));
    EXPECT_EQ(b.pieces().size(), 4u);
}

TEST(HeldBuffer, OnePieceIsNotCopiedToJoin) {
    HeldBuffer b(std::string(1000, 'q'));
    EXPECT_EQ(b.bytes().data(), b.pieces()[0].data());
}

TEST(HeldBuffer, RangesAcrossPiecesShareTheMemory) {
    HeldBuffer out;
    std::string_view first, second;
    {
        HeldBuffer from(std::string("abcd"));
        from.append(std::string("efgh"));
        first = from.pieces()[0];
        second = from.pieces()[1];
        out.append(from, 2, 4);
        out.append(from, 7, 1);
        out.append(from, 8, 0);
    }  // `from` is gone: `out` keeps its memory alive (AddressSanitizer checks the reads)
    ASSERT_EQ(out.pieces().size(), 3u);
    EXPECT_EQ(out.pieces()[0].data(), first.data() + 2);
    EXPECT_EQ(out.pieces()[1].data(), second.data());
    EXPECT_EQ(out.pieces()[2].data(), second.data() + 3);
    EXPECT_EQ(out.bytes(), "cdefh");
}

TEST(RepackBuffers, KeptViewsPointIntoTheLoadedInput) {
    std::string error;
    std::optional<Document> doc = load_document(SHRT_TEST_DATA_DIR "/scene.glb", {}, error);
    ASSERT_TRUE(doc) << error;
    BufferCache cache(*doc);
    const std::optional<std::string_view> input = cache.get(0, error);
    ASSERT_TRUE(input) << error;
    const size_t views_before = doc->json["bufferViews"].size();
    NewBufferViews views(*doc);
    const size_t added = views.add(std::string("0123456789"), kArrayBuffer);
    views.finish();
    ASSERT_TRUE(repack_buffers(*doc, cache, error)) << error;
    ASSERT_EQ(doc->held_buffers.size(), 1u);
    const HeldBuffer& packed = doc->held_buffers.at(0);
    EXPECT_EQ(doc->json["buffers"].size(), 1u);
    EXPECT_EQ(doc->json["buffers"][0]["byteLength"].get<uint64_t>(), packed.size());
    size_t from_input = 0;
    for (std::string_view piece : packed.pieces()) from_input += inside(piece, *input) ? piece.size() : 0;
    uint64_t kept = 0;
    for (size_t v = 0; v < views_before; ++v) kept += doc->json["bufferViews"][v]["byteLength"].get<uint64_t>();
    EXPECT_EQ(from_input, kept);
    const uint64_t at = doc->json["bufferViews"][added]["byteOffset"].get<uint64_t>();
    EXPECT_EQ(packed.bytes().substr(at, 10), "0123456789");
}

}  // namespace
}  // namespace shrt
