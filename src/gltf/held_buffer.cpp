#include "gltf/held_buffer.hpp"

#include <algorithm>
#include <cassert>

namespace shrt {

HeldBuffer::HeldBuffer(std::string bytes) { append(std::move(bytes)); }

namespace {

// Part of late bytes, for a range that does not cover them whole. Never released: the
// whole may have other parts still to be written.
class LatePart final : public LateBytes {
public:
    LatePart(std::shared_ptr<LateBytes> whole, uint64_t offset, uint64_t length)
        : whole_(std::move(whole)), offset_(offset), length_(length) {}
    std::optional<std::string_view> wait(std::string& error) override {
        std::optional<std::string_view> all = whole_->wait(error);
        if (all) all = all->substr(offset_, length_);
        return all;
    }
    void release() override {}
    uint64_t size() const override { return length_; }

private:
    std::shared_ptr<LateBytes> whole_;
    uint64_t offset_, length_;
};

}  // namespace

void HeldBuffer::append(std::shared_ptr<LateBytes> late) {
    if (late->size() == 0) return;
    pieces_.emplace_back();
    owners_.emplace_back();
    origins_.emplace_back();
    starts_.push_back(size_);
    size_ += late->size();
    lates_.push_back(std::move(late));
    joined_.reset();
}

void HeldBuffer::append(std::string_view piece, std::shared_ptr<const void> owner, FileRange origin) {
    if (piece.empty()) return;
    // A piece that goes on where the last one ends, in the same memory (and file), makes it
    // longer: views copied one after another into one block, or repacked in their order,
    // stay one piece rather than 300,000 of them, each with its owner.
    if (!pieces_.empty() && !lates_.back() && owner && owners_.back() == owner &&
        pieces_.back().data() + pieces_.back().size() == piece.data() && origins_.back().fd == origin.fd &&
        (origin.fd < 0 || origins_.back().offset + pieces_.back().size() == origin.offset)) {
        pieces_.back() = std::string_view(pieces_.back().data(), pieces_.back().size() + piece.size());
        size_ += piece.size();
        joined_.reset();
        return;
    }
    pieces_.push_back(piece);
    owners_.push_back(std::move(owner));
    origins_.push_back(origin);
    lates_.emplace_back();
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
        if (const std::shared_ptr<LateBytes>& late = from.lates_[i]) {
            const uint64_t part = std::min(late->size() - offset, length);
            append(offset == 0 && part == late->size() ? late : std::make_shared<LatePart>(late, offset, part));
            offset = 0;
            length -= part;
            continue;
        }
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
    if (pieces_.size() == 1 && !lates_[0]) return pieces_[0];
    if (!joined_) {
        std::string all;
        all.reserve(size_);
        for (size_t i = 0; i < pieces_.size(); ++i) {
            if (!lates_[i]) {
                all += pieces_[i];
                continue;
            }
            std::string error;
            const std::optional<std::string_view> made = lates_[i]->wait(error);
            assert(made && "late bytes failed where their failure cannot be reported");
            all += made ? *made : std::string(lates_[i]->size(), '\0');
        }
        joined_ = std::make_shared<const std::string>(std::move(all));
    }
    return *joined_;
}

}  // namespace shrt
