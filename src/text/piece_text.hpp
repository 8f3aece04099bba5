// A text made of pieces: views of text held elsewhere (an input being rewritten), and text
// appended here, so that a rewrite that changes a tenth of a document holds that tenth,
// not a copy of the whole. The appended text is held in blocks that never move once
// written to: every view stays valid as the text grows.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace shrt {

class PieceText {
public:
    // `held` must outlive this text; an empty view adds nothing.
    void view(std::string_view held);
    void append(std::string_view made);
    void clear();

    const std::vector<std::string_view>& pieces() const { return pieces_; }
    size_t size() const { return size_; }
    std::string joined() const;

private:
    static constexpr size_t kBlock = size_t{1} << 20;

    std::vector<std::string_view> pieces_;
    std::vector<std::unique_ptr<char[]>> blocks_;
    char* free_ = nullptr;  // in the last block
    size_t room_ = 0;       // bytes from free_ to that block's end
    size_t size_ = 0;
    bool last_made_ = false;  // the last piece is of the blocks
};

}  // namespace shrt
