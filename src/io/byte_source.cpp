#include "io/byte_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/byte_stream.hpp"
#include "io/mapped_file.hpp"

namespace shrt {
namespace {

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

class FileSource final : public ByteSource {
public:
    FileSource(int fd, uint64_t size, const std::string& path) : fd_(fd), size_(size) {
        // Small files are read as they are used: mapping one costs more than reading it.
        if (size_ >= kMapAtLeast) map_ = MappedFile::map(fd_, size_, path);
    }
    ~FileSource() override { ::close(fd_); }  // the mapping keeps the file open for itself
    FileSource(const FileSource&) = delete;
    FileSource& operator=(const FileSource&) = delete;

    std::optional<std::string_view> view(uint64_t offset, uint64_t length) const override {
        if (!map_ || offset > size_ || length > size_ - offset) return std::nullopt;
        return map_->bytes().substr(static_cast<size_t>(offset), static_cast<size_t>(length));
    }

    void release(uint64_t offset, uint64_t length) const override {
        if (map_) map_->release(offset, length);
    }

    FileRange file_range(uint64_t offset, uint64_t length) const override {
        if (offset > size_ || length > size_ - offset) return {};
        return {fd_, offset};
    }

    uint64_t size() const override { return size_; }

    bool read(uint64_t offset, uint64_t length, std::string& out, std::string& error) const override {
        if (offset > size_ || length > size_ - offset) {
            error = "read past the end of the file";
            return false;
        }
        out.resize(length);
        uint64_t done = 0;
        while (done < length) {
            ssize_t n = ::pread(fd_, out.data() + done, length - done, static_cast<off_t>(offset + done));
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                error = n < 0 ? errno_text("read failed") : "file shrank while being read";
                return false;
            }
            done += static_cast<uint64_t>(n);
        }
        return true;
    }

private:
    static constexpr uint64_t kMapAtLeast = 1 << 20;
    int fd_;
    uint64_t size_;
    std::unique_ptr<MappedFile> map_;
};

class MemorySource final : public ByteSource {
public:
    explicit MemorySource(std::string bytes) : bytes_(std::move(bytes)) {}
    uint64_t size() const override { return bytes_.size(); }
    std::optional<std::string_view> view(uint64_t offset, uint64_t length) const override {
        if (offset > bytes_.size() || length > bytes_.size() - offset) return std::nullopt;
        return std::string_view(bytes_).substr(static_cast<size_t>(offset), static_cast<size_t>(length));
    }
    bool read(uint64_t offset, uint64_t length, std::string& out, std::string& error) const override {
        if (offset > bytes_.size() || length > bytes_.size() - offset) {
            error = "read past the end of the input";
            return false;
        }
        out.assign(bytes_, offset, length);
        return true;
    }

private:
    std::string bytes_;
};

}  // namespace

std::shared_ptr<ByteSource> open_file_source(const std::string& path, std::string& error) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = errno_text("cannot open");
        return nullptr;
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        error = errno_text("cannot stat");
        ::close(fd);
        return nullptr;
    }
    if (!S_ISREG(st.st_mode)) {
        error = S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file";
        ::close(fd);
        return nullptr;
    }
    return std::make_shared<FileSource>(fd, static_cast<uint64_t>(st.st_size), path);
}

std::shared_ptr<ByteSource> read_stdin_source(std::string& error) {
    std::unique_ptr<InputStream> in = InputStream::open("-", error);
    std::string bytes;
    if (!in || !in->read_rest(bytes, error)) return nullptr;
    return std::make_shared<MemorySource>(std::move(bytes));
}

std::shared_ptr<ByteSource> memory_source(std::string bytes) { return std::make_shared<MemorySource>(std::move(bytes)); }

}  // namespace shrt
