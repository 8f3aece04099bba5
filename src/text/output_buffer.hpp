// Report text on its way to a stream, handed on in pieces of about 64 KiB, so that a long
// report never needs a buffer of its own size. Without a stream the text accumulates (tests).
#pragma once

#include <exception>
#include <ostream>
#include <string>
#include <string_view>

namespace shrt {

class OutputBuffer {
public:
    explicit OutputBuffer(std::ostream* stream = nullptr) : stream_(stream), exceptions_(std::uncaught_exceptions()) {}
    // Not when the report was given up (out of memory): a part cut anywhere would follow.
    ~OutputBuffer() {
        if (std::uncaught_exceptions() == exceptions_) flush();
    }
    OutputBuffer(const OutputBuffer&) = delete;
    OutputBuffer& operator=(const OutputBuffer&) = delete;

    std::string& text() { return text_; }
    // Appends `more`; a large piece goes to the stream as it is, without a copy.
    void append(std::string_view more) {
        if (stream_ && more.size() >= kPiece) {
            flush();
            stream_->write(more.data(), static_cast<std::streamsize>(more.size()));
            return;
        }
        text_ += more;
        flush_if_full();
    }
    // Call between records; cheap when there is little to hand on.
    void flush_if_full() {
        if (text_.size() >= kPiece) flush();
    }
    void flush() {
        if (!stream_ || text_.empty()) return;
        stream_->write(text_.data(), static_cast<std::streamsize>(text_.size()));
        text_.clear();
    }

private:
    static constexpr size_t kPiece = 64 << 10;
    std::ostream* stream_;
    int exceptions_;
    std::string text_;
};

}  // namespace shrt
