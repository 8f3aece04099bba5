// Words joined into one line of a message ("animated, skin joint").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shrt {

inline std::string join(const std::vector<std::string>& words, std::string_view separator = ", ") {
    std::string out;
    for (size_t i = 0; i < words.size(); ++i) {
        if (i) out += separator;
        out += words[i];
    }
    return out;
}

}  // namespace shrt
