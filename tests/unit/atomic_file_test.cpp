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

size_t entries(const fs::path& dir) {
    return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// A streamed output: the target keeps its old bytes until commit, and a writer that
// stops without committing (abort, or destruction after a failure) leaves no file behind.
TEST(AtomicFile, StreamedWriterAppearsOnlyOnCommit) {
    fs::path dir = fs::temp_directory_path() / ("shrt-atomic-stream-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string target = (dir / "out.obj").string();
    std::string error;
    ASSERT_TRUE(write_file_atomically(target, "old", error)) << error;
    {
        AtomicFileWriter w;
        ASSERT_TRUE(w.open(target, error)) << error;
        ASSERT_TRUE(w.write("new ", error)) << error;
        ASSERT_TRUE(w.write("bytes", error)) << error;
        EXPECT_EQ(read_all(target), "old");
        EXPECT_EQ(entries(dir), 2u);  // the target and the temporary file
        ASSERT_TRUE(w.commit(error)) << error;
    }
    EXPECT_EQ(read_all(target), "new bytes");
    EXPECT_EQ(entries(dir), 1u);
    {
        AtomicFileWriter w;
        ASSERT_TRUE(w.open(target, error)) << error;
        ASSERT_TRUE(w.write("half", error)) << error;
        w.abort();
        EXPECT_EQ(entries(dir), 1u);
        EXPECT_FALSE(w.write("more", error));
    }
    {
        AtomicFileWriter w;
        ASSERT_TRUE(w.open((dir / "new.obj").string(), error)) << error;
        ASSERT_TRUE(w.write("never committed", error)) << error;
    }
    EXPECT_EQ(entries(dir), 1u);
    EXPECT_EQ(read_all(target), "new bytes");
    // Larger than the early-flush step, in pieces.
    {
        AtomicFileWriter w;
        ASSERT_TRUE(w.open(target, error)) << error;
        std::string piece(3 << 20, 'x');
        for (int i = 0; i < 4; ++i) ASSERT_TRUE(w.write(piece, error)) << error;
        ASSERT_TRUE(w.commit(error)) << error;
    }
    EXPECT_EQ(fs::file_size(target), 12u << 20);
    AtomicFileWriter missing;
    EXPECT_FALSE(missing.open((dir / "no-such-folder" / "x").string(), error));
    EXPECT_EQ(error.rfind("cannot create a file in ", 0), 0u) << error;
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
