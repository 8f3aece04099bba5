#include "text/piece_text.hpp"

#include <algorithm>
#include <cstring>

namespace shrt {

void PieceText::view(std::string_view held) {
    if (held.empty()) return;
    pieces_.push_back(held);
    size_ += held.size();
    last_made_ = false;
}

void PieceText::append(std::string_view made) {
    if (made.empty()) return;
    if (made.size() > room_) {
        room_ = std::max(kBlock, made.size());
        blocks_.push_back(std::make_unique_for_overwrite<char[]>(room_));
        free_ = blocks_.back().get();
        last_made_ = false;  // a piece never spans two blocks, even should they touch
    }
    std::memcpy(free_, made.data(), made.size());
    // Text appended right after the last piece, itself appended to this block, continues it.
    if (last_made_)
        pieces_.back() = std::string_view(pieces_.back().data(), pieces_.back().size() + made.size());
    else
        pieces_.emplace_back(free_, made.size());
    free_ += made.size();
    room_ -= made.size();
    size_ += made.size();
    last_made_ = true;
}

void PieceText::clear() { *this = PieceText(); }

std::string PieceText::joined() const {
    std::string out;
    out.reserve(size_);
    for (std::string_view p : pieces_) out += p;
    return out;
}

}  // namespace shrt
