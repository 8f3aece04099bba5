#include <gtest/gtest.h>

// Signals, devices and FIFOs are POSIX's; the Windows build runs the other tests.
#ifndef _WIN32
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#else
#include <process.h>
#endif

#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "gltf/document.hpp"
#include "gltf/save_document.hpp"
#include "io/atomic_file.hpp"
#include "io/file_path.hpp"
#include "io/platform.hpp"
#include "unit/fixed_late_bytes.hpp"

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

// Late pieces are waited for where they lie, written and released; one that cannot be
// made fails the file, which then does not appear.
TEST(AtomicFile, LatePiecesAreWrittenWhenMadeOrFailTheFile) {
    fs::path dir = fs::temp_directory_path() / ("shrt-atomic-late-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto late = std::make_shared<test::FixedLateBytes>(std::string(100000, 'L'));
    std::string error;
    {
        AtomicFile file;
        ASSERT_TRUE(file.prepare((dir / "a.bin").string(), std::vector<OutputPiece>{{"head", {}}, {{}, {}, late.get()}, {"tail", {}}},
                                 error))
            << error;
        ASSERT_TRUE(file.commit(error)) << error;
    }
    EXPECT_EQ(read_all(dir / "a.bin"), "head" + std::string(100000, 'L') + "tail");
    EXPECT_EQ(late->waits, 1);
    EXPECT_EQ(late->releases, 1);
    auto failing = std::make_shared<test::FixedLateBytes>("", "accessors[3] element 7 holds NaN");
    {
        AtomicFile file;
        EXPECT_FALSE(file.prepare((dir / "b.bin").string(), std::vector<OutputPiece>{{"head", {}}, {{}, {}, failing.get()}},
                                  error));
        EXPECT_EQ(error, "accessors[3] element 7 holds NaN");
    }
    EXPECT_EQ(entries(dir), 1u);  // a.bin alone
    fs::remove_all(dir);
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
    // Synced, and larger than the early-writeback step, in pieces.
    {
        AtomicFileWriter w;
        ASSERT_TRUE(w.open(target, error, Durability::synced)) << error;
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

#ifndef _WIN32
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

#endif

fs::path fresh_dir(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("shrt-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string hook_fail_when;  // a write into a temporary file whose name contains this fails
bool fail_some(const char* temp, size_t) { return std::strstr(temp, hook_fail_when.c_str()) == nullptr; }

#ifndef _WIN32
// The hooks below run in the writing process; they talk to the test through this.
int hook_pipe = -1;

bool announce_and_wait(const char* temp, size_t written) {
    if (written == 0) {
        (void)::write(hook_pipe, temp, std::strlen(temp) + 1);
        for (;;) ::pause();  // until the signal ends the process
    }
    return true;
}

// A child process that writes `bytes` to `target` and stops in the hook before the first
// write, with `setup` run first; `temp` gets the temporary file's path. Then the signal
// `sig` is sent to it, and its wait status returned.
int signal_paused_writer(const std::string& target, size_t bytes, void (*setup)(), int sig, std::string& temp) {
    int fds[2];
    if (::pipe(fds) != 0) return -1;
    pid_t child = ::fork();
    if (child < 0) return -1;
    if (child == 0) {
        ::close(fds[0]);
        if (setup) setup();
        hook_pipe = fds[1];
        set_atomic_write_hook(announce_and_wait);
        std::string error;
        write_file_atomically(target, std::string(bytes, 'x'), error);
        ::_exit(0);  // not reached: the hook waits for the signal
    }
    ::close(fds[1]);
    char path[4096] = {};
    ssize_t n = ::read(fds[0], path, sizeof path - 1);
    ::close(fds[0]);
    temp = n > 0 ? path : "";
    EXPECT_TRUE(n > 0 && fs::exists(temp)) << temp;
    ::kill(child, sig);
    int status = 0;
    return ::waitpid(child, &status, 0) == child ? status : -1;
}

// A process stopped by SIGINT, SIGTERM or SIGHUP in the middle of a write leaves no
// temporary file and the target as it was, and still dies of the signal.
TEST(AtomicFile, SignalDuringWriteRemovesTheTemporaryFile) {
    for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
        fs::path dir = fresh_dir("atomic-signal");
        std::string target = (dir / "out.gltf").string();
        std::string error, temp;
        ASSERT_TRUE(write_file_atomically(target, "old", error)) << error;
        int status = signal_paused_writer(target, 3 << 20, nullptr, sig, temp);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
        EXPECT_FALSE(fs::exists(temp)) << temp;
        EXPECT_EQ(entries(dir), 1u);
        EXPECT_EQ(read_all(target), "old");
        fs::remove_all(dir);
    }
}
#endif

// Folders made for an output's files: every missing one down to the last, synced or not;
// a file standing where a folder should be is an error that names it.
TEST(AtomicFile, MakesMissingFolders) {
    fs::path dir = fresh_dir("atomic-folders");
    std::string error;
    ASSERT_TRUE(make_folders((dir / "a" / "b").string(), error)) << error;
    ASSERT_TRUE(make_folders((dir / "a" / "c" / "d").string(), error, Durability::synced)) << error;
    EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
    EXPECT_TRUE(fs::is_directory(dir / "a" / "c" / "d"));
    ASSERT_TRUE(make_folders(dir.string(), error, Durability::synced)) << error;  // there already
    ASSERT_TRUE(write_file_atomically((dir / "a" / "c" / "d" / "x.png").string(), "x", error, Durability::synced))
        << error;
    EXPECT_EQ(read_all(dir / "a" / "c" / "d" / "x.png"), "x");
    ASSERT_TRUE(write_file_atomically((dir / "file").string(), "x", error)) << error;
    EXPECT_FALSE(make_folders((dir / "file" / "e").string(), error));
    EXPECT_EQ(error.rfind("cannot create folder " + utf8_of(dir / "file") + ": ", 0), 0u) << error;
    fs::remove_all(dir);
}

// An output keeps every file prepared until all are written: hundreds of them (a document
// and the images copied beside it) at once.
TEST(AtomicFile, ManyFilesPreparedAtOnce) {
    fs::path dir = fresh_dir("atomic-many");
    std::vector<AtomicFile> files(500);
    std::string error;
    for (size_t i = 0; i < files.size(); ++i)
        ASSERT_TRUE(files[i].prepare((dir / (std::to_string(i) + ".png")).string(), "x", error)) << i << ": " << error;
    EXPECT_EQ(entries(dir), 500u);  // temporary files only
    for (AtomicFile& f : files) ASSERT_TRUE(f.commit(error)) << error;
    EXPECT_EQ(entries(dir), 500u);
    EXPECT_EQ(read_all(dir / "499.png"), "x");
    fs::remove_all(dir);
}

#ifndef _WIN32
// A handler the program had for the signal still runs, after the temporary file is gone.
extern "C" void exit_42(int) { ::_exit(42); }

TEST(AtomicFile, SignalReachesTheProgramsOwnHandler) {
    fs::path dir = fresh_dir("atomic-chain");
    std::string temp;
    int status = signal_paused_writer((dir / "out.txt").string(), 5, [] { ::signal(SIGTERM, exit_42); }, SIGTERM, temp);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 42) << "status " << status;
    EXPECT_FALSE(fs::exists(temp)) << temp;
    EXPECT_EQ(entries(dir), 0u);
    fs::remove_all(dir);
}

#endif

// Pieces are written in order, small ones gathered and large ones written as they are.
TEST(AtomicFile, PreparedPiecesAreWrittenInOrder) {
    fs::path dir = fresh_dir("atomic-pieces");
    const std::string big(300000, 'B'), small = "s";
    std::vector<std::string_view> pieces = {small, big, small, small, big};
    std::string expected;
    for (std::string_view p : pieces) expected += p;
    AtomicFile file;
    std::string error;
    const std::string target = (dir / "out.bin").string();
    ASSERT_TRUE(file.prepare(target, pieces, error)) << error;
    ASSERT_TRUE(file.commit(error)) << error;
    EXPECT_EQ(read_all(target), expected);
    fs::remove_all(dir);
}

// Pieces that lie in a file go file to file. The test gives each such piece memory that
// differs from the file, so the output shows which way every byte came: from the file
// for a regular target (adjacent ranges joined, small ones gathered from memory), from
// memory where the file ends early, and from memory for a target the kernel cannot copy
// into (a FIFO).
struct CopyCase {
    fs::path dir = fresh_dir("atomic-copy");
    std::string in_file = std::string(400000, 'F'), in_memory = std::string(400000, 'm');
    int fd = -1;
    std::vector<OutputPiece> pieces;
    std::string from_file, from_memory;  // what a target gets each way

    CopyCase() {
        for (size_t i = 0; i < in_file.size(); ++i) in_file[i] = static_cast<char>('A' + i % 23);
        std::ofstream(dir / "in.bin", std::ios::binary) << in_file;
        std::string open_error;
        fd = platform::open_for_reading(utf8_of(dir / "in.bin"), open_error);
        auto piece = [&](std::string_view bytes, FileRange origin) {
            pieces.push_back({bytes, origin});
            from_memory += bytes;
        };
        const std::string_view memory(in_memory);
        piece("head", {});
        piece(memory.substr(1000, 100000), {fd, 1000});     // file to file,
        piece(memory.substr(101000, 50000), {fd, 101000});  // joined with the one before
        piece(memory.substr(151000, 100), {fd, 151000});    // in a row still
        piece(memory.substr(200000, 100), {fd, 200000});    // small: gathered from memory
        piece("middle", {});
        piece(memory.substr(250000, 100000), {fd, 350000});  // the file ends 50,000 bytes in
        piece("tail", {});
        from_file = "head" + in_file.substr(1000, 150100) + in_memory.substr(200000, 100) + "middle" +
                    in_file.substr(350000, 50000) + in_memory.substr(300000, 50000) + "tail";
    }
    ~CopyCase() {
        platform::close_file(fd);
        fs::remove_all(dir);
    }
};

TEST(AtomicFile, PiecesInAFileAreCopiedFileToFile) {
    CopyCase c;
    AtomicFile file;
    std::string error;
    const std::string target = (c.dir / "out.bin").string();
    ASSERT_TRUE(file.prepare(target, c.pieces, error)) << error;
    ASSERT_TRUE(file.commit(error)) << error;
#if defined(__linux__) && !defined(SHRT_PORTABLE_IO)
    EXPECT_TRUE(read_all(target) == c.from_file);  // copy_file_range
#else
    EXPECT_TRUE(read_all(target) == c.from_memory);  // no copy inside the system: through memory
#endif
    EXPECT_EQ(entries(c.dir), 2u);
}

#ifndef _WIN32
TEST(AtomicFile, PiecesInAFileGoFromMemoryWhereTheKernelCannotCopy) {
    CopyCase c;
    const fs::path fifo = c.dir / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string got;
    std::thread reader([&] { got = read_all(fifo); });
    AtomicFile file;
    std::string error;
    const bool ok = file.prepare(fifo.string(), c.pieces, error) && file.commit(error);
    reader.join();
    ASSERT_TRUE(ok) << error;
    EXPECT_TRUE(got == c.from_memory);
}
#endif

TEST(AtomicFile, PiecesInAFileFailLikeAnyWriteWhenTheDiskIsFull) {
    CopyCase c;
    hook_fail_when = ".out.bin";
    set_atomic_write_hook(fail_some);
    std::string error;
    bool ok = true;
    {
        AtomicFile file;
        // The file piece alone, so that its copy is the first write.
        ok = file.prepare((c.dir / "out.bin").string(), std::vector<OutputPiece>{c.pieces[1]}, error);
    }
    set_atomic_write_hook(nullptr);
    EXPECT_FALSE(ok);
    EXPECT_EQ(error, "write failed: No space left on device");
    EXPECT_EQ(entries(c.dir), 1u);  // the input only: the uncommitted temporary file is gone
}

// A GLB written as .gltf into another folder is three files, OUT.bin, its image (copied)
// and OUT.gltf: when one cannot be written, none appears or changes, and no temporary file
// is left.
TEST(AtomicFile, SaveDocumentWritesAllFilesOrNone) {
    std::string error;
    std::optional<Document> doc = load_document(SHRT_TEST_DATA_DIR "/scene.glb", {}, error);
    ASSERT_TRUE(doc) << error;
    for (const char* failing : {".out.bin.shrt-", ".out.gltf.shrt-"}) {
        fs::path dir = fresh_dir("atomic-save");
        const std::string out = (dir / "out.gltf").string();
        ASSERT_TRUE(write_file_atomically(out, "old document", error)) << error;
        ASSERT_TRUE(write_file_atomically((dir / "out.bin").string(), "old buffer", error)) << error;
        hook_fail_when = failing;
        set_atomic_write_hook(fail_some);
        SaveResult saved = save_document(*doc, out, ContainerFormat::gltf);
        set_atomic_write_hook(nullptr);
        EXPECT_FALSE(saved.ok);
        EXPECT_TRUE(saved.write_failed);
        EXPECT_NE(saved.error.find("write failed: No space left on device"), std::string::npos) << saved.error;
        EXPECT_EQ(read_all(out), "old document") << failing;
        EXPECT_EQ(read_all(dir / "out.bin"), "old buffer") << failing;
        EXPECT_EQ(entries(dir), 2u) << failing;
        fs::remove_all(dir);
    }
    fs::path dir = fresh_dir("atomic-save");
    SaveResult saved = save_document(*doc, (dir / "out.gltf").string(), ContainerFormat::gltf);
    EXPECT_TRUE(saved.ok) << saved.error;
    // The output as named; the files beside it named from its folder, with "/".
    EXPECT_EQ(saved.written, (std::vector<std::string>{utf8_of(dir / "out.bin"), utf8_of(dir / "checker tex.png"),
                                                        (dir / "out.gltf").string()}));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shrt
