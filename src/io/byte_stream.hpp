// Bytes read and written in order, once: what streaming rewriters (OBJ) take, so that
// memory stays bounded whatever the size of a file or of standard input.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace shrt {

class ByteStream {
public:
    virtual ~ByteStream() = default;
    // Up to `capacity` bytes into `buffer`; `got` 0 means the end. False, with `error`
    // set, when the read fails.
    virtual bool read(char* buffer, size_t capacity, size_t& got, std::string& error) = 0;
};

class ByteSink {
public:
    virtual ~ByteSink() = default;
    // All of `bytes`, or false with `error` set.
    virtual bool write(std::string_view bytes, std::string& error) = 0;
};

// A file, or standard input for "-", read front to back. peek() lets a caller look at
// the first bytes (to tell glTF from OBJ) and still read them afterwards.
class InputStream final : public ByteStream {
public:
    static std::unique_ptr<InputStream> open(const std::string& path, std::string& error);
    ~InputStream() override;
    InputStream(const InputStream&) = delete;
    InputStream& operator=(const InputStream&) = delete;

    bool read(char* buffer, size_t capacity, size_t& got, std::string& error) override;
    // At least `length` bytes from the front (fewer only at the end), not consumed.
    bool peek(size_t length, std::string_view& out, std::string& error);
    // Everything not read yet.
    bool read_rest(std::string& out, std::string& error);

private:
    InputStream(int fd, bool owned) : fd_(fd), owned_(owned) {}
    bool read_fd(char* buffer, size_t capacity, size_t& got, std::string& error);
    int fd_;
    bool owned_;
    std::string pending_;  // peeked, not read yet
};

// Bytes held in memory, for tests and for input already read.
class StringStream final : public ByteStream {
public:
    explicit StringStream(std::string_view bytes) : bytes_(bytes) {}
    bool read(char* buffer, size_t capacity, size_t& got, std::string& error) override;

private:
    std::string_view bytes_;
};

class StringSink final : public ByteSink {
public:
    bool write(std::string_view bytes, std::string&) override {
        bytes_.append(bytes);
        return true;
    }
    const std::string& bytes() const { return bytes_; }

private:
    std::string bytes_;
};

}  // namespace shrt
