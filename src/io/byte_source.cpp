#include "io/byte_source.hpp"

#include "io/byte_stream.hpp"
#include "io/mapped_file.hpp"
#include "io/platform.hpp"

namespace shrt {
namespace {

class FileSource final : public ByteSource {
public:
    // What says the file was written to since: its size and times (platform::FileStamp).
    FileSource(int fd, const platform::FileStatus& status, const std::string& path)
        : fd_(fd), size_(status.size), stamp_(status.stamp) {
        // Small files are read as they are used: mapping one costs more than reading it.
        if (size_ >= kMapAtLeast) map_ = MappedFile::map(fd_, size_, path);
    }
    ~FileSource() override { platform::close_file(fd_); }  // the mapping keeps the file open for itself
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
        platform::FileStatus now;
        std::string error;
        return !platform::status_of(fd_, now, error) || now.stamp != stamp_;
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
            size_t n = 0;
            if (!platform::read_at(fd_, offset + done, out.data() + done, length - done, n, error)) return false;
            if (n == 0) {
                error = "file shrank while being read";
                return false;
            }
            done += n;
        }
        return true;
    }

private:
    static constexpr uint64_t kMapAtLeast = 1 << 20;
    int fd_;
    uint64_t size_;
    platform::FileStamp stamp_;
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
    int fd = platform::open_for_reading(path, error);
    if (fd < 0) return nullptr;
    platform::FileStatus status;
    if (!platform::status_of(fd, status, error) || !status.regular) {
        if (!status.regular && status.exists) error = status.directory ? "is a directory" : "not a regular file";
        platform::close_file(fd);
        return nullptr;
    }
    return std::make_shared<FileSource>(fd, status, path);
}

std::shared_ptr<ByteSource> read_stdin_source(std::string& error) {
    std::unique_ptr<InputStream> in = InputStream::open("-", error);
    std::string bytes;
    if (!in || !in->read_rest(bytes, error)) return nullptr;
    return std::make_shared<MemorySource>(std::move(bytes));
}

std::shared_ptr<ByteSource> memory_source(std::string bytes) { return std::make_shared<MemorySource>(std::move(bytes)); }

}  // namespace shrt
