// A regular file mapped read-only, so that a large input is used where the page cache
// holds it instead of being copied into memory of its own. A mapped page the file no
// longer has (another process truncated the file) raises SIGBUS on POSIX when it is
// touched; shrt then removes its temporary output files, writes "shrt: error: FILE: the
// file shrank while it was being read" on standard error and ends with
// kMappedFileShrankStatus, rather than dying of the signal. SIGBUS from anywhere else
// does what it did before (io/platform_posix.cpp). Windows refuses to truncate a mapped
// file.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace shrt {

constexpr int kMappedFileShrankStatus = 3;  // CLI.md: an input could not be read

class MappedFile {
public:
    // Null when the file cannot be mapped (empty, or no slot left for the handler): the
    // caller reads it instead.
    static std::unique_ptr<MappedFile> map(int fd, uint64_t size, const std::string& path);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    std::string_view bytes() const { return {data_, size_}; }
    // The whole pages within [offset, offset + length) are dropped from this process's
    // memory: the page cache keeps them, and a touch maps them again. For what will not
    // be read for a while, so that a file read through once is not held whole.
    void release(uint64_t offset, uint64_t length) const;

private:
    MappedFile(const char* data, uint64_t size) : data_(data), size_(size) {}
    const char* data_;
    uint64_t size_;
};

}  // namespace shrt
