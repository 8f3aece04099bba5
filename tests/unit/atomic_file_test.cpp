#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"

namespace shrt {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(AtomicFile, ReplacesWholeAndLeavesNoTemporary) {
    fs::path dir = fs::temp_directory_path() / ("shrt-atomic-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string error;
    ASSERT_TRUE(write_file_atomically((dir / "a.txt").string(), "first", error)) << error;
    ASSERT_TRUE(write_file_atomically((dir / "a.txt").string(), "second", error)) << error;
    EXPECT_EQ(read_all(dir / "a.txt"), "second");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    EXPECT_FALSE(write_file_atomically((dir / "missing" / "a.txt").string(), "x", error));
    EXPECT_FALSE(write_file_atomically(dir.string(), "x", error));
    EXPECT_EQ(error, "is a directory");
    fs::remove_all(dir);
}

// Renaming a temporary file over /dev/null would turn the device into a regular file.
TEST(AtomicFile, WritesIntoDevicesInsteadOfReplacingThem) {
    std::string error;
    ASSERT_TRUE(write_file_atomically("/dev/null", "bytes", error)) << error;
    struct stat st {};
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    if (::access("/dev/full", W_OK) == 0) {
        EXPECT_FALSE(write_file_atomically("/dev/full", "bytes", error));
        EXPECT_EQ(error, "write failed: No space left on device");
        ASSERT_EQ(::stat("/dev/full", &st), 0);
        EXPECT_TRUE(S_ISCHR(st.st_mode));
    }
}

}  // namespace
}  // namespace shrt
