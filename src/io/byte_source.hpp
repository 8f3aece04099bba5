// Bytes read on demand from a file or held in memory (standard input), so that a GLB's
// JSON chunk can be read without its BIN chunk.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace shrt {

// Where bytes lie in an open file, so that they can be copied file to file by the kernel
// without being read (copy_file_range); fd -1 for bytes that are only in memory.
struct FileRange {
    int fd = -1;
    uint64_t offset = 0;
};

class ByteSource {
public:
    virtual ~ByteSource() = default;
    virtual uint64_t size() const = 0;
    // Reads exactly `length` bytes at `offset` into `out` (replacing its contents).
    // False, with `error` set, when the range is past the end or the read fails.
    virtual bool read(uint64_t offset, uint64_t length, std::string& out, std::string& error) const = 0;
    // The same bytes where the source already holds them in memory (a mapped file, bytes
    // read from standard input), valid while the source lives; empty when it does not hold
    // them, and the caller reads them. The range must lie within size().
    virtual std::optional<std::string_view> view(uint64_t offset, uint64_t length) const {
        (void)offset;
        (void)length;
        return std::nullopt;
    }
    // True when the file was written to since it was opened (its size, modification or
    // change time differ): what was read of a mapped file may then have come from both
    // the old and the new bytes. False for bytes held in memory.
    virtual bool changed() const { return false; }
    // Bytes of a view() that will not be read for a while: a mapped file gives back their
    // pages (io/mapped_file.hpp). The view stays valid.
    virtual void release(uint64_t offset, uint64_t length) const {
        (void)offset;
        (void)length;
    }
    // Where those bytes lie in an open file that lives as long as the source; fd -1 when
    // they are not in one.
    virtual FileRange file_range(uint64_t offset, uint64_t length) const {
        (void)offset;
        (void)length;
        return {};
    }
};

// Opens a regular file; null with `error` set (e.g. "cannot open: No such file or directory").
std::shared_ptr<ByteSource> open_file_source(const std::string& path, std::string& error);

// Everything from standard input.
std::shared_ptr<ByteSource> read_stdin_source(std::string& error);

std::shared_ptr<ByteSource> memory_source(std::string bytes);

}  // namespace shrt
