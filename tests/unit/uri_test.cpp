#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "gltf/uri.hpp"

namespace shrt {
namespace {

namespace fs = std::filesystem;

TEST(Base64, StrictDecoding) {
    EXPECT_EQ(decode_base64("aGVsbG8="), "hello");
    EXPECT_EQ(decode_base64("aGk="), "hi");
    EXPECT_EQ(decode_base64("aA=="), "h");
    EXPECT_EQ(decode_base64(""), "");
    for (const char* bad : {"aGVsbG8", "aGVsbG8==", "aG=sbG8=", "a===", "aGk*", "aGk =", "aB==", "aGl="})
        EXPECT_FALSE(decode_base64(bad)) << bad;  // length, padding, alphabet, non-canonical bits
    for (const std::string& s : std::vector<std::string>{"", "a", "ab", "abc", "abcd", std::string("\0\xff\x10", 3)})
        EXPECT_EQ(decode_base64(encode_base64(s)), s);
}

TEST(DataUri, MediaTypeAndPayload) {
    std::string error;
    auto d = decode_data_uri("data:application/octet-stream;base64,AAEC", error);
    ASSERT_TRUE(d) << error;
    EXPECT_EQ(d->media_type, "application/octet-stream");
    EXPECT_EQ(d->bytes, std::string("\0\1\2", 3));
    auto plain = decode_data_uri("data:,a%20b", error);
    ASSERT_TRUE(plain);
    EXPECT_EQ(plain->bytes, "a b");
    EXPECT_FALSE(decode_data_uri("data:;base64,@@@@", error));
    EXPECT_EQ(error, "data URI: invalid base64");
    EXPECT_FALSE(decode_data_uri("data:no-comma", error));
}

TEST(PercentDecode, DecodesOnce) {
    EXPECT_EQ(percent_decode("a%20b.bin"), "a b.bin");
    EXPECT_EQ(percent_decode("%2541"), "%41");  // once, not twice
    EXPECT_FALSE(percent_decode("a%2"));
    EXPECT_FALSE(percent_decode("a%zz"));
}

class Sandbox : public ::testing::Test {
protected:
    void SetUp() override {
        root = fs::temp_directory_path() / ("shrt-uri-test-" + std::to_string(::getpid()));
        fs::remove_all(root);
        fs::create_directories(root / "asset" / "sub");
        fs::create_directories(root / "outside");
        std::ofstream(root / "asset" / "sub" / "a b.bin") << "x";
        std::ofstream(root / "outside" / "secret.bin") << "x";
        std::error_code ec;
        fs::create_symlink(root / "outside" / "secret.bin", root / "asset" / "link.bin", ec);
#ifdef _WIN32
        if (ec) GTEST_SKIP() << "no symbolic links here (" << ec.message() << ")";
#endif
        ASSERT_FALSE(ec) << ec.message();
    }
    void TearDown() override { fs::remove_all(root); }
    std::optional<fs::path> resolve(const std::string& uri, bool allow, std::string& error) {
        return resolve_file_uri(uri, root / "asset", allow, error);
    }
    fs::path root;
};

TEST_F(Sandbox, RelativeInsideIsResolved) {
    std::string error;
    auto p = resolve("sub/a%20b.bin", false, error);
    ASSERT_TRUE(p) << error;
    EXPECT_EQ(*p, root / "asset" / "sub" / "a b.bin");
    EXPECT_TRUE(resolve("sub/../sub/a%20b.bin", false, error)) << error;
}

TEST_F(Sandbox, EscapesAreRefusedUnlessAllowed) {
    std::string error;
    EXPECT_FALSE(resolve("../outside/secret.bin", false, error));
    EXPECT_EQ(error, "URI '../outside/secret.bin' leaves the asset's folder (use --allow-external-uris to follow it)");
    EXPECT_FALSE(resolve("sub/../../outside/secret.bin", false, error));
    EXPECT_FALSE(resolve("%2E%2E/outside/secret.bin", false, error));  // percent-encoded ..
    EXPECT_FALSE(resolve("link.bin", false, error));                   // a symlink out
    EXPECT_FALSE(resolve((root / "outside" / "secret.bin").string(), false, error));
    EXPECT_NE(error.find("is an absolute path"), std::string::npos) << error;
    EXPECT_TRUE(resolve("../outside/secret.bin", true, error));
    EXPECT_TRUE(resolve("link.bin", true, error));
}

TEST_F(Sandbox, SchemesAreNeverFetched) {
    std::string error;
    for (const char* uri : {"http://example.com/a.bin", "file:///etc/passwd", "https://x/y"}) {
        EXPECT_FALSE(resolve(uri, true, error)) << uri;
        EXPECT_NE(error.find("has a scheme"), std::string::npos) << error;
    }
    EXPECT_TRUE(resolve("sub/a%20b.bin", false, error));  // "sub" has no colon: not a scheme
}

}  // namespace
}  // namespace shrt
