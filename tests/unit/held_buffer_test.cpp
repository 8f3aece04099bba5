// A rebuilt buffer is kept as pieces of the memory it came from: these tests check that
// ranges are shared, not copied, that the memory outlives the buffers it came from, and
// that repacking a document's views reads each kept view from the file once and nothing
// else.
#include <gtest/gtest.h>

#include "gltf/accessor.hpp"
#include "gltf/document.hpp"
#include "gltf/held_buffer.hpp"
#include "gltf/repack_buffers.hpp"
#include "unit/fixed_late_bytes.hpp"

namespace shrt {
namespace {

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

// Late bytes stay late through ranges: whole when a range covers them, as a part of them
// otherwise (never released: the rest may still be written); joining waits for them.
TEST(HeldBuffer, LateBytesStayLateThroughRanges) {
    auto late = std::make_shared<test::FixedLateBytes>("LATE");
    HeldBuffer from(std::string("ab"));
    from.pad_to(4);
    from.append(late);
    from.append(std::string("cd"));
    ASSERT_EQ(from.size(), 10u);
    EXPECT_EQ(from.lates()[2], late);
    EXPECT_EQ(late->waits, 0);
    HeldBuffer whole, part;
    whole.append(from, 4, 4);
    part.append(from, 5, 4);  // "ATE" and "c"
    ASSERT_EQ(whole.pieces().size(), 1u);
    EXPECT_EQ(whole.lates()[0], late);
    ASSERT_EQ(part.pieces().size(), 2u);
    ASSERT_TRUE(part.lates()[0]);
    EXPECT_NE(part.lates()[0], late);
    EXPECT_EQ(part.lates()[0]->size(), 3u);
    std::string error;
    EXPECT_EQ(part.lates()[0]->wait(error), std::optional<std::string_view>("ATE"));
    part.lates()[0]->release();
    EXPECT_EQ(late->releases, 0);
    EXPECT_EQ(from.bytes(), std::string_view("ab\0\0LATEcd", 10));
    EXPECT_EQ(part.bytes(), "ATEc");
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

// A range keeps alive only the memory of the pieces it takes: a buffer of many views
// repacked view by view must not gather every owner into every piece.
TEST(HeldBuffer, RangesKeepOnlyTheirOwnPiecesAlive) {
    auto one = std::make_shared<const std::string>("abcd");
    auto two = std::make_shared<const std::string>("efgh");
    HeldBuffer from;
    from.append(*one, one);
    from.append(*two, two);
    HeldBuffer out;
    out.append(from, 5, 2);
    EXPECT_EQ(one.use_count(), 2);  // `one` and `from`
    EXPECT_EQ(two.use_count(), 3);  // and `out`
    EXPECT_EQ(out.bytes(), "fg");
}

// A piece that goes on where the last one ends, in the same memory, lengthens it: views
// copied one after another, or repacked in order, stay one piece. A gap, other memory or
// static memory (the padding) starts a piece of its own.
TEST(HeldBuffer, PiecesThatGoOnInTheSameMemoryAreOne) {
    auto block = std::make_shared<const std::string>("abcdefgh");
    const std::string_view all(*block);
    HeldBuffer b;
    b.append(all.substr(0, 3), block);
    b.append(all.substr(3, 2), block);
    b.append(all.substr(6, 2), block);
    ASSERT_EQ(b.pieces().size(), 2u);
    EXPECT_EQ(b.pieces()[0], "abcde");
    EXPECT_EQ(b.bytes(), "abcdegh");
    HeldBuffer out;
    out.append(b, 0, 2);
    out.append(b, 2, 3);
    out.pad_to(8);
    out.append(b, 5, 2);
    ASSERT_EQ(out.pieces().size(), 3u);
    EXPECT_EQ(out.pieces()[0], "abcde");
    EXPECT_EQ(out.bytes(), std::string_view("abcde\0\0\0gh", 10));
}

// Small new views are copied into shared blocks, padding and all: many of them are a
// few pieces, and the bytes and offsets are those that separate pieces would give.
TEST(NewBufferViews, SmallViewsShareBlocks) {
    Document doc;
    doc.json = nlohmann::ordered_json::object();
    NewBufferViews added(doc);
    std::string expected;
    for (int i = 0; i < 1000; ++i) {
        const std::string bytes(static_cast<size_t>(i % 7 + 1), static_cast<char>('a' + i % 26));
        expected.resize((expected.size() + 3) / 4 * 4, '\0');
        const size_t view = added.add(bytes, kElementArrayBuffer);
        EXPECT_EQ(doc.json["bufferViews"][view]["byteOffset"].get<uint64_t>(), expected.size());
        expected += bytes;
    }
    added.finish();
    const HeldBuffer& held = doc.held_buffers.at(0);
    EXPECT_EQ(held.pieces().size(), 1u);
    EXPECT_EQ(held.bytes(), expected);
}

// Counts the bytes read through it.
class CountingSource final : public ByteSource {
public:
    explicit CountingSource(std::shared_ptr<ByteSource> inner) : inner_(std::move(inner)) {}
    uint64_t size() const override { return inner_->size(); }
    bool read(uint64_t offset, uint64_t length, std::string& out, std::string& error) const override {
        read_ += length;
        return inner_->read(offset, length, out, error);
    }
    uint64_t bytes_read() const { return read_; }

private:
    std::shared_ptr<ByteSource> inner_;
    mutable uint64_t read_ = 0;
};

// Repacking reads each kept view's bytes once from the file, never the whole BIN chunk:
// here the last view is dropped first, and its bytes are never read.
TEST(RepackBuffers, ReadsOnlyTheViewsItKeepsOnce) {
    std::string error;
    std::optional<Document> doc = load_document(SHRT_TEST_DATA_DIR "/scene.glb", {}, error);
    ASSERT_TRUE(doc) << error;
    auto counting = std::make_shared<CountingSource>(doc->source);
    doc->source = counting;
    nlohmann::ordered_json& views = doc->json["bufferViews"];
    ASSERT_GE(views.size(), 2u);
    const uint64_t dropped = views.back()["byteLength"].get<uint64_t>();
    ASSERT_GT(dropped, 0u);
    views.erase(views.size() - 1);
    uint64_t kept = 0;
    for (const auto& v : views) kept += v["byteLength"].get<uint64_t>();
    BufferCache cache(*doc);
    NewBufferViews added(*doc);
    const size_t view = added.add(std::string("0123456789"), kArrayBuffer);
    added.finish();
    ASSERT_TRUE(repack_buffers(*doc, cache, error)) << error;
    EXPECT_EQ(counting->bytes_read(), kept);
    ASSERT_EQ(doc->held_buffers.size(), 1u);
    const HeldBuffer& packed = doc->held_buffers.at(0);
    EXPECT_EQ(doc->json["buffers"].size(), 1u);
    EXPECT_EQ(doc->json["buffers"][0]["byteLength"].get<uint64_t>(), packed.size());
    const uint64_t at = doc->json["bufferViews"][view]["byteOffset"].get<uint64_t>();
    EXPECT_EQ(packed.bytes().substr(at, 10), "0123456789");
}

// A view that cannot be repacked is named by its index, with what is wrong with it.
TEST(RepackBuffers, NamesTheViewItCannotRepack) {
    std::string error;
    std::optional<Document> loaded = load_document(SHRT_TEST_DATA_DIR "/scene.glb", {}, error);
    ASSERT_TRUE(loaded) << error;
    ASSERT_GE(loaded->json["bufferViews"].size(), 2u);
    const uint64_t size = loaded->json["buffers"][0]["byteLength"].get<uint64_t>();
    using json = nlohmann::ordered_json;
    const std::vector<std::pair<json, std::string>> cases = {
        {json::array(), "bufferViews[1]: needs a buffer index and a byteLength"},
        {json{{"byteLength", 4u}}, "bufferViews[1]: needs a buffer index and a byteLength"},
        {json{{"buffer", 7u}, {"byteLength", 4u}}, "bufferViews[1]: needs a buffer index and a byteLength"},
        {json{{"buffer", 0u}, {"byteLength", -4}}, "bufferViews[1]: needs a buffer index and a byteLength"},
        {json{{"buffer", 0u}, {"byteLength", 4u}, {"byteOffset", "4"}}, "bufferViews[1].byteOffset: not a non-negative integer"},
        {json{{"buffer", 0u}, {"byteLength", 8u}, {"byteOffset", size - 4}},
         "bufferViews[1]: bytes " + std::to_string(size - 4) + " + 8 exceed buffer 0 (" + std::to_string(size) + " bytes)"},
    };
    for (const auto& [view, message] : cases) {
        Document doc = *loaded;
        doc.json["bufferViews"][1] = view;
        BufferCache cache(doc);
        error.clear();
        EXPECT_FALSE(repack_buffers(doc, cache, error)) << view.dump();
        EXPECT_EQ(error, message) << view.dump();
    }
}

}  // namespace
}  // namespace shrt
