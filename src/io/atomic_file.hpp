// Output that appears whole or not at all: written to a temporary file in the target's
// folder, then renamed over the target (CLI.md, Output). With Durability::synced the file
// is flushed to disk before the rename and its folder after it, so that the new file is
// there after a crash or power loss once the rename is done; without, a crash soon after a
// rename may leave the old file, the new one or (on some file systems) an empty one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/byte_source.hpp"
#include "io/byte_stream.hpp"
#include "io/late_bytes.hpp"

namespace shrt {

// Whether a file written is flushed to disk before it is renamed into place, and its folder
// after the rename. `none`, as compilers do: what a build makes again is not worth a wait
// for the disk. `synced`: for a file that replaces the only copy (--in-place), or when
// asked (--fsync).
enum class Durability { none, synced };

// A piece of output: its bytes, and where the same bytes lie in an open file (`origin`),
// from where they are copied file to file by the kernel when the target allows it, so
// that a large input's unchanged parts are neither read nor touched in memory.
// A piece may instead be `late`: bytes still being made, of late->size(), which the
// writer waits for when it reaches them (io/late_bytes.hpp).
struct OutputPiece {
    std::string_view bytes;
    FileRange origin;
    LateBytes* late = nullptr;
};

// A file written piece by piece that appears only on commit(). "-" writes to standard
// output instead, and a target that exists and is not a regular file (a device, a FIFO)
// is written to directly: neither can be held back, so what was written stays written.
// A writer destroyed without commit() removes its temporary file (abort()).
class AtomicFileWriter final : public ByteSink {
public:
    AtomicFileWriter() = default;
    ~AtomicFileWriter() override;
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    // Creates the temporary file (or opens the device). False, with `error` set, when it
    // cannot: "is a directory", "cannot create a file in DIR: ...". `durability` applies
    // to a temporary file only: what is written directly (standard output, a device) is
    // never synced.
    bool open(const std::string& target, std::string& error, Durability durability = Durability::none);
    // Whether open(target) would write a temporary file (else: standard output, or a
    // device written to directly, where what is written stays written).
    static bool goes_through_temporary(const std::string& target);
    bool write(std::string_view bytes, std::string& error) override;
    // The piece from its origin when it has one and the target takes it (copy_file_range:
    // a regular file), else from memory.
    bool write(const OutputPiece& piece, std::string& error);
    // Closes (synced first, when asked) and renames into place; on failure the temporary
    // file is removed and the target left as it was. finish() then rename() do the same in
    // two steps, so that several files can be written before any of them appears. When
    // asked, rename() syncs the folder after the rename; a failure of that is reported
    // ("renamed into place, but ...") with the file already in place.
    bool commit(std::string& error);
    bool finish(std::string& error);
    bool rename(std::string& error);
    void abort();

private:
    std::string target_;
    std::string temporary_;  // empty when writing directly
    std::string folder_;     // the temporary file's
    int slot_ = -1;          // the temporary file's place among those a signal removes
    int fd_ = -1;
    bool owns_fd_ = false;
    bool sync_ = false;      // Durability::synced, for a temporary file
    uint64_t written_ = 0, written_out_ = 0;  // bytes written, and handed to the disk early
    void wrote(uint64_t bytes);
};

// An output in two steps, for bytes already whole: prepare() writes them to a temporary
// file beside the target (synced when asked, and closed), commit() renames it into place.
//
// Every temporary file is removed when its writer goes uncommitted, and also when SIGINT,
// SIGTERM or SIGHUP arrives while it exists (the handler then lets the signal do what it
// did before: end the process, by default, or run the handler the program had installed).
class AtomicFile {
public:
    bool prepare(const std::string& target, std::string_view bytes, std::string& error,
                 Durability durability = Durability::none);
    // The same for bytes in pieces, written in order.
    bool prepare(const std::string& target, const std::vector<std::string_view>& pieces, std::string& error,
                 Durability durability = Durability::none);
    bool prepare(const std::string& target, const std::vector<OutputPiece>& pieces, std::string& error,
                 Durability durability = Durability::none);
    bool commit(std::string& error) { return writer_.rename(error); }

private:
    AtomicFileWriter writer_;
};

// The same, for bytes already whole.
bool write_file_atomically(const std::string& target, std::string_view bytes, std::string& error,
                           Durability durability = Durability::none);

// Makes `folder` and those of its parents that are missing, as files written there need;
// with Durability::synced, each new folder's parent is synced once it is made, so that the
// new folders are found after a crash as the files in them are. False, with `error` set
// ("cannot create folder F: ..."), when one cannot be made.
bool make_folders(const std::string& folder, std::string& error, Durability durability = Durability::none);

// Unlinks every temporary file in progress, for a signal handler that ends the process
// (async-signal-safe: it reads a fixed table and calls unlink only).
void remove_temporary_files_now();

// True when both paths name the same existing file (after links).
bool same_file(const std::string& a, const std::string& b);

// For tests only: called before each write into a temporary file with its path and the
// bytes written so far; returning false fails that write as a full disk would. Null (the
// default) for none.
using AtomicWriteHook = bool (*)(const char* temp_path, size_t written);
void set_atomic_write_hook(AtomicWriteHook hook);

}  // namespace shrt
