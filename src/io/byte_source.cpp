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

// What says a file was written to: its size and its modification and change times (the
// change time is set by the kernel on every write, and cannot be set back).
struct FileStamp {
    off_t size = 0;
    timespec modified{}, changed{};
    explicit FileStamp(const struct stat& st) : size(st.st_size), modified(st.st_mtim), changed(st.st_ctim) {}
    bool operator==(const FileStamp& o) const {
        auto same = [](const timespec& a, const timespec& b) { return a.tv_sec == b.tv_sec && a.tv_nsec == b.tv_nsec; };
        return size == o.size && same(modified, o.modified) && same(changed, o.changed);
    }
};

class FileSource final : public ByteSource {
public:
    FileSource(int fd, const struct stat& st, const std::string& path)
        : fd_(fd), size_(static_cast<uint64_t>(st.st_size)), stamp_(st) {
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

    bool changed() const override {
        struct stat st {};
        return ::fstat(fd_, &st) != 0 || !(FileStamp(st) == stamp_);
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
    FileStamp stamp_;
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
    return std::make_shared<FileSource>(fd, st, path);
}

std::shared_ptr<ByteSource> read_stdin_source(std::string& error) {
    std::unique_ptr<InputStream> in = InputStream::open("-", error);
    std::string bytes;
    if (!in || !in->read_rest(bytes, error)) return nullptr;
    return std::make_shared<MemorySource>(std::move(bytes));
}

std::shared_ptr<ByteSource> memory_source(std::string bytes) { return std::make_shared<MemorySource>(std::move(bytes)); }

}  // namespace shrt
