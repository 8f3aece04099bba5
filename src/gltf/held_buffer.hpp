// The bytes of a buffer an operation rebuilt, kept as a list of pieces of memory it holds
// alive (the input's buffers, newly encoded views, zero padding) and written out piece by
// piece: a file-sized buffer is never joined into one string just to be written.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/byte_source.hpp"
#include "io/late_bytes.hpp"

namespace shrt {

class HeldBuffer {
public:
    HeldBuffer() = default;
    explicit HeldBuffer(std::string bytes);

    // `piece` lies in memory that `owner` keeps alive (null for static memory); `origin`,
    // where the same bytes lie in a file that `owner` keeps open, lets a writer copy them
    // file to file instead of from memory.
    void append(std::string_view piece, std::shared_ptr<const void> owner, FileRange origin = {});
    void append(std::string bytes);
    // Bytes [offset, offset + length) of `from`, which must hold them (found by binary
    // search: a buffer of many small views is repacked in n log n).
    void append(const HeldBuffer& from, uint64_t offset, uint64_t length);
    // Bytes still being made (io/late_bytes.hpp), written when they are.
    void append(std::shared_ptr<LateBytes> late);
    // Zero bytes up to the next multiple of `alignment` (at most 8).
    void pad_to(uint64_t alignment);

    uint64_t size() const { return size_; }
    // Each piece: its bytes (empty for a late one), where they lie in a file, if they do,
    // and the late bytes it stands for, if it does.
    const std::vector<std::string_view>& pieces() const { return pieces_; }
    const std::vector<FileRange>& origins() const { return origins_; }
    const std::vector<std::shared_ptr<LateBytes>>& lates() const { return lates_; }
    // All of it in one piece; joined (once) when it has several. Late pieces are waited
    // for; one that fails is a programming error (asserted; zeros without assertions):
    // whoever may meet a failure (an output) takes the pieces instead.
    std::string_view bytes() const;

private:
    std::vector<std::string_view> pieces_;
    std::vector<std::shared_ptr<const void>> owners_;  // of each piece
    std::vector<FileRange> origins_;
    std::vector<std::shared_ptr<LateBytes>> lates_;
    std::vector<uint64_t> starts_;                     // each piece's offset
    uint64_t size_ = 0;
    mutable std::shared_ptr<const std::string> joined_;
};

}  // namespace shrt
