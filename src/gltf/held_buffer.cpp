#include "gltf/held_buffer.hpp"

namespace shrt {

HeldBuffer::HeldBuffer(std::string bytes) { append(std::move(bytes)); }

void HeldBuffer::append(std::string_view piece, std::shared_ptr<const void> owner) {
    if (piece.empty()) return;
    pieces_.push_back(piece);
    if (owner && (owners_.empty() || owners_.back() != owner)) owners_.push_back(std::move(owner));
    size_ += piece.size();
    joined_.reset();
}

void HeldBuffer::append(std::string bytes) {
    auto owned = std::make_shared<const std::string>(std::move(bytes));
    append(std::string_view(*owned), owned);
}

void HeldBuffer::append(const HeldBuffer& from, uint64_t offset, uint64_t length) {
    for (std::string_view piece : from.pieces_) {
        if (length == 0) break;
        if (offset >= piece.size()) {
            offset -= piece.size();
            continue;
        }
        const std::string_view part = piece.substr(offset, length);
        offset = 0;
        length -= part.size();
        pieces_.push_back(part);
        size_ += part.size();
    }
    // Which owner holds which piece is not recorded: keeping all of `from`'s owners alive
    // is enough, and they are few.
    owners_.insert(owners_.end(), from.owners_.begin(), from.owners_.end());
    joined_.reset();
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
