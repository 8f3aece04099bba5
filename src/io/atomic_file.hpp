// Output that appears whole or not at all: written to a temporary file in the target's
// folder, flushed to disk, then renamed over the target (CLI.md, Output).
#pragma once

#include <string>
#include <string_view>

namespace shrt {

// One output in two steps, so that several files can be written before any of them
// appears: prepare() writes the bytes to a temporary file beside the target (synced and
// closed), commit() renames it into place. An uncommitted temporary file is removed when
// the object goes, and also when SIGINT, SIGTERM or SIGHUP arrives while it exists (the
// handler then lets the signal do what it did before: end the process, by default, or
// run the handler the program had installed).
//
// "-" is standard output, and a target that exists and is not a regular file (a device,
// a FIFO) is written to directly, in prepare(): neither can be replaced.
class AtomicFile {
public:
    AtomicFile() = default;
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    ~AtomicFile();

    // False, with `error` set, on any failure; nothing is left behind then.
    bool prepare(const std::string& target, std::string_view bytes, std::string& error);
    bool commit(std::string& error);

private:
    std::string target_;
    std::string temp_;  // empty: nothing to rename (written directly, or committed)
    int slot_ = -1;     // this temporary file's place among those the signal handler removes
};

// prepare() then commit().
bool write_file_atomically(const std::string& target, std::string_view bytes, std::string& error);

// True when both paths name the same existing file (after links).
bool same_file(const std::string& a, const std::string& b);

// For tests only: called before each write into a temporary file with its path and the
// bytes written so far; returning false fails that write as a full disk would. Null (the
// default) for none.
using AtomicWriteHook = bool (*)(const char* temp_path, size_t written);
void set_atomic_write_hook(AtomicWriteHook hook);

}  // namespace shrt
