#include "gltf/held_buffer.hpp"

#include <algorithm>

namespace shrt {

HeldBuffer::HeldBuffer(std::string bytes) { append(std::move(bytes)); }

void HeldBuffer::append(std::string_view piece, std::shared_ptr<const void> owner, FileRange origin) {
    if (piece.empty()) return;
    pieces_.push_back(piece);
    owners_.push_back(std::move(owner));
    origins_.push_back(origin);
    starts_.push_back(size_);
    size_ += piece.size();
    joined_.reset();
}

void HeldBuffer::append(std::string bytes) {
    auto owned = std::make_shared<const std::string>(std::move(bytes));
    append(std::string_view(*owned), owned);
}

void HeldBuffer::append(const HeldBuffer& from, uint64_t offset, uint64_t length) {
    if (length == 0) return;
    // The last piece starting at or before `offset`.
    size_t i = static_cast<size_t>(std::upper_bound(from.starts_.begin(), from.starts_.end(), offset) -
                                   from.starts_.begin()) - 1;
    offset -= from.starts_[i];
    for (; i < from.pieces_.size() && length > 0; ++i) {
        const std::string_view part = from.pieces_[i].substr(offset, length);
        FileRange origin = from.origins_[i];
        if (origin.fd >= 0) origin.offset += offset;
        offset = 0;
        length -= part.size();
        append(part, from.owners_[i], origin);
    }
}

void HeldBuffer::pad_to(uint64_t alignment) {
    static constexpr char zeros[8] = {};
    if (const uint64_t rest = size_ % alignment) append(std::string_view(zeros, alignment - rest), nullptr);
}

std::string_view HeldBuffer::bytes() const {
    if (pieces_.size() == 1) return pieces_[0];
    if (!joined_) {
        std::string all;
        all.reserve(size_);
        for (std::string_view piece : pieces_) all += piece;
        joined_ = std::make_shared<const std::string>(std::move(all));
    }
    return *joined_;
}

}  // namespace shrt
