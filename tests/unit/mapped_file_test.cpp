#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/byte_source.hpp"
#include "io/mapped_file.hpp"
#include "resident_memory.hpp"

namespace shrt {
namespace {

namespace fs = std::filesystem;
using test::resident_kb;

struct Folder {
    fs::path path = fs::temp_directory_path() / ("shrt-mapped-" + std::to_string(::getpid()));
    Folder() {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Folder() { fs::remove_all(path); }
    size_t entries() const { return static_cast<size_t>(std::distance(fs::directory_iterator(path), {})); }
};

// `size` bytes, byte i being i * 7 mod 251 (no period that divides a page).
std::string pattern(size_t size) {
    std::string bytes(size, '\0');
    for (size_t i = 0; i < size; ++i) bytes[i] = static_cast<char>(i * 7 % 251);
    return bytes;
}

fs::path write_file(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// Released, a range's whole pages leave the process, and its bytes read the same as before
// when touched again. (Where the kernel maps the file in huge pages, the huge pages the
// range touches leave whole.)
TEST(MappedFile, ReleasedPagesLeaveTheProcessAndReadTheSame) {
    SHRT_SKIP_WITHOUT_RESIDENT_MEMORY();
    Folder dir;
    const std::string bytes = pattern(8 << 20);
    std::string error;
    std::shared_ptr<ByteSource> source = open_file_source(write_file(dir.path / "big.bin", bytes).string(), error);
    ASSERT_TRUE(source) << error;
    const std::string_view view = *source->view(0, bytes.size());
    ASSERT_EQ(view, bytes);  // every page touched
    const long before = resident_kb(view.data());
    ASSERT_GE(before, 8 << 10);
    const long page_kb = ::sysconf(_SC_PAGESIZE) / 1024;
    source->release((1 << 20) + 10, 6 << 20);  // [1 MiB + 10, 7 MiB + 10): 6 MiB less a page
    const long after = resident_kb(view.data());
    EXPECT_LE(after, before - (6 << 10) + page_kb);
    source->release(bytes.size() - 10, 11);  // past the end: nothing
    source->release(0, 100);                 // no whole page: nothing
    EXPECT_EQ(resident_kb(view.data()), after);
    EXPECT_EQ(view, bytes);
    memory_source("abcdef")->release(0, 6);  // bytes in memory: nothing to give back
}

// resident_kb() fails the test that asks it of an address no mapping holds: the -1 it
// returns then would pass every "less than" of the tests that give pages back.
TEST(MappedFile, ResidentSizeOfAnAddressNotMappedFailsTheTest) {
    EXPECT_NONFATAL_FAILURE(resident_kb(nullptr), "no mapping in /proc/self/smaps holds");
    volatile int on_the_stack = 1;
    EXPECT_GT(resident_kb(const_cast<int*>(&on_the_stack)), 0);
}

// A file written to after it was opened says so, whatever its size; bytes in memory never.
TEST(MappedFile, AFileWrittenToSinceItWasOpenedHasChanged) {
    Folder dir;
    for (size_t size : {size_t{1000}, size_t{3} << 20}) {
        const fs::path path = write_file(dir.path / "f.bin", pattern(size));
        std::string error;
        std::shared_ptr<ByteSource> source = open_file_source(path.string(), error);
        ASSERT_TRUE(source) << error;
        EXPECT_FALSE(source->changed());
        {
            std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
            f.seekp(static_cast<std::streamoff>(size / 2));
            f.put('x');  // same size, one byte other
        }
        EXPECT_TRUE(source->changed()) << size;
    }
    EXPECT_FALSE(memory_source("abc")->changed());
}

TEST(MappedFile, LargeFilesAreViewedWhereTheyLieSmallOnesRead) {
    Folder dir;
    const std::string big = pattern(3 << 20), small = pattern(1000);
    std::string error;
    std::shared_ptr<ByteSource> source = open_file_source(write_file(dir.path / "big.bin", big).string(), error);
    ASSERT_TRUE(source) << error;
    std::optional<std::string_view> view = source->view(1 << 20, 4096);
    ASSERT_TRUE(view);
    EXPECT_EQ(*view, std::string_view(big).substr(1 << 20, 4096));
    EXPECT_EQ(source->view(0, big.size()), std::string_view(big));
    EXPECT_FALSE(source->view(big.size() - 10, 11));  // past the end
    EXPECT_FALSE(source->view(big.size() + 1, 0));
    std::shared_ptr<ByteSource> read = open_file_source(write_file(dir.path / "small.bin", small).string(), error);
    ASSERT_TRUE(read) << error;
    EXPECT_FALSE(read->view(0, 10));
    std::string out;
    ASSERT_TRUE(read->read(10, 20, out, error)) << error;
    EXPECT_EQ(out, small.substr(10, 20));
    EXPECT_EQ(memory_source("abcdef")->view(2, 3), "cde");
}

// Reads a byte the mapping may no longer have.
void touch(std::string_view bytes, size_t at) {
    volatile char c = bytes[at];
    (void)c;
}

// `statement(input, dir)`, forked, on a 3 MiB input `big.bin` in a folder of its own, must
// end with the one line and status 3 a shrunk input gets, and leave nothing in the folder
// but the input. Forked, not run again from the start: the child writes into the folder.
template <typename Statement>
void expect_shrink_reported(Statement statement) {
    GTEST_FLAG_SET(death_test_style, "fast");
    Folder dir;
    const fs::path input = write_file(dir.path / "big.bin", pattern(3 << 20));
    EXPECT_EXIT(statement(input, dir), testing::ExitedWithCode(3),
                "^shrt: error: .*big\\.bin: the file shrank while it was being read\n$");
    EXPECT_EQ(dir.entries(), 1u) << "the temporary output was left behind";
}

// Another process truncating a mapped input makes the next touch of a lost page a SIGBUS:
// the process ends with one line and status 3, and its temporary output is gone.
TEST(MappedFileDeathTest, ShrunkInputEndsTheProcessCleanly) {
    expect_shrink_reported([](const fs::path& input, const Folder& dir) {
        std::string error;
        std::shared_ptr<ByteSource> source = open_file_source(input.string(), error);
        AtomicFileWriter out;
        if (!source || !out.open((dir.path / "out.glb").string(), error) || !out.write("partial", error)) std::_Exit(9);
        const std::string_view bytes = *source->view(0, source->size());
        fs::resize_file(input, 4096);
        touch(bytes, 2 << 20);
        std::_Exit(8);  // not reached
    });
}

// The same when the lost pages are being written out: a piece that lies in the input is
// copied file to file, and where the file ended early, the rest goes through memory of
// shrt's own, so the fault is the handler's (write() would fail with EFAULT, as if the
// output were at fault).
TEST(MappedFileDeathTest, ShrunkInputWhileWrittenOutEndsTheProcessCleanly) {
    expect_shrink_reported([](const fs::path& input, const Folder& dir) {
        std::string error;
        std::shared_ptr<ByteSource> source = open_file_source(input.string(), error);
        if (!source) std::_Exit(9);
        const OutputPiece piece{*source->view(1 << 20, 2 << 20), source->file_range(1 << 20, 2 << 20)};
        fs::resize_file(input, (1 << 20) + 4096);
        AtomicFile out;
        out.prepare((dir.path / "out.glb").string(), std::vector<OutputPiece>{piece}, error);
        std::_Exit(8);  // not reached
    });
}

// A SIGBUS from elsewhere reaches the handler that was there before shrt's, and shrt's
// stays: a later truncation is still reported. Run in a process of its own (threadsafe
// style runs the test again from the start), so that the handler before is this one.
volatile sig_atomic_t foreign_signals = 0;

TEST(MappedFileDeathTest, OtherBusErrorsReachTheHandlerBeforeWhichStaysSecond) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    Folder dir;
    auto forward_then_truncate = [&] {
        struct sigaction before {};
        before.sa_sigaction = [](int, siginfo_t* info, void*) {
            if (info->si_code > 0) std::_Exit(6);  // a fault handed on: shrt's handler was gone
            foreign_signals = foreign_signals + 1;
        };
        before.sa_flags = SA_SIGINFO;
        sigemptyset(&before.sa_mask);
        ::sigaction(SIGBUS, &before, nullptr);
        const fs::path input = write_file(dir.path / "big.bin", pattern(2 << 20));
        std::string error;
        std::shared_ptr<ByteSource> source = open_file_source(input.string(), error);
        if (!source || !source->view(0, 1)) std::_Exit(9);
        ::raise(SIGBUS);
        if (foreign_signals != 1) std::_Exit(7);
        const std::string_view bytes = *source->view(0, source->size());
        fs::resize_file(input, 4096);
        touch(bytes, 1 << 20);
        std::_Exit(8);
    };
    EXPECT_EXIT(forward_then_truncate(), testing::ExitedWithCode(3), "the file shrank while it was being read");
}

// A SIGBUS that is not about a mapped input does what it did before shrt mapped one: it
// ends the process by the signal (or, under AddressSanitizer, by ASan's report), neither
// swallowed (status 8) nor taken for a shrunk input (status 3).
TEST(MappedFileDeathTest, OtherBusErrorsAreLeftAlone) {
    GTEST_FLAG_SET(death_test_style, "fast");
    Folder dir;
    const fs::path input = write_file(dir.path / "big.bin", pattern(2 << 20));
    auto raise_after_mapping = [&] {
        std::string error;
        std::shared_ptr<ByteSource> source = open_file_source(input.string(), error);
        if (!source || !source->view(0, 1)) std::_Exit(9);
        ::raise(SIGBUS);
        std::_Exit(8);
    };
    auto ended_as_before = [](int status) {
        return !(WIFEXITED(status) && (WEXITSTATUS(status) == 3 || WEXITSTATUS(status) == 8));
    };
    EXPECT_EXIT(raise_after_mapping(), ended_as_before, "");
}

}  // namespace
}  // namespace shrt
