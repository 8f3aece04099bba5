#include "io/byte_stream.hpp"

#include <algorithm>
#include <cstring>

#include "io/platform.hpp"

namespace shrt {

std::unique_ptr<InputStream> InputStream::open(const std::string& path, std::string& error) {
    if (path == "-") return std::unique_ptr<InputStream>(new InputStream(platform::kStandardInput, false));
    int fd = platform::open_for_reading(path, error);
    if (fd < 0) return nullptr;
    platform::FileStatus status;
    std::string ignored;
    if (platform::status_of(fd, status, ignored) && status.directory) {
        error = "is a directory";
        platform::close_file(fd);
        return nullptr;
    }
    return std::unique_ptr<InputStream>(new InputStream(fd, true));
}

InputStream::~InputStream() {
    if (owned_) platform::close_file(fd_);
}

bool InputStream::read_fd(char* buffer, size_t capacity, size_t& got, std::string& error) {
    return platform::read_some(fd_, buffer, capacity, got, error);
}

bool InputStream::read(char* buffer, size_t capacity, size_t& got, std::string& error) {
    if (pending_.empty()) return read_fd(buffer, capacity, got, error);
    got = std::min(capacity, pending_.size());
    std::memcpy(buffer, pending_.data(), got);  // pending_ is not empty here
    pending_.erase(0, got);
    return true;
}

bool InputStream::peek(size_t length, std::string_view& out, std::string& error) {
    while (pending_.size() < length) {
        size_t at = pending_.size(), got = 0;
        pending_.resize(length);
        bool ok = read_fd(pending_.data() + at, length - at, got, error);
        pending_.resize(at + got);
        if (!ok) return false;
        if (got == 0) break;
    }
    out = pending_;
    return true;
}

bool InputStream::read_rest(std::string& out, std::string& error) {
    out = std::move(pending_);
    pending_.clear();
    char block[1 << 16];
    for (;;) {
        size_t got = 0;
        if (!read_fd(block, sizeof block, got, error)) return false;
        if (got == 0) return true;
        out.append(block, got);
    }
}

bool StringStream::read(char* buffer, size_t capacity, size_t& got, std::string&) {
    got = std::min(capacity, bytes_.size());
    if (got) std::memcpy(buffer, bytes_.data(), got);
    bytes_.remove_prefix(got);
    return true;
}

}  // namespace shrt
