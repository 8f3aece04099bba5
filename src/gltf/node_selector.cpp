#include "gltf/node_selector.hpp"

#include <algorithm>
#include <charconv>

namespace shrt {
namespace {

bool is_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// Bytes of the character that begins at `at` (a UTF-8 sequence; a stray byte is one).
size_t character_length(std::string_view s, size_t at) {
    size_t n = 1;
    while (at + n < s.size() && is_continuation(s[at + n])) ++n;
    return n;
}

}  // namespace

bool NodeSelector::matches(size_t index, const std::optional<std::string>& name) const {
    if (std::find(indices.begin(), indices.end(), index) != indices.end()) return true;
    if (!name) return false;
    return std::any_of(globs.begin(), globs.end(), [&](const std::string& g) { return glob_match(g, *name); });
}

std::optional<NodeSelector> parse_node_selector(std::string_view text, std::string& error) {
    NodeSelector out;
    out.text = std::string(text);
    size_t begin = 0;
    while (true) {
        const size_t end = std::min(text.find(',', begin), text.size());
        const std::string_view item = text.substr(begin, end - begin);
        if (item.empty()) {
            error = "empty item in '" + out.text + "'";
            return std::nullopt;
        }
        size_t index = 0;
        auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), index);
        if (ec == std::errc() && ptr == item.data() + item.size())
            out.indices.push_back(index);
        else if (std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; }))
            out.indices.push_back(SIZE_MAX);  // digits beyond any index: matches no node
        else
            out.globs.emplace_back(item);
        if (end == text.size()) return out;
        begin = end + 1;
    }
}

// Greedy matching with one backtrack point, the last `*`: linear in practice, and never
// worse than pattern × name, whatever the input.
bool glob_match(std::string_view p, std::string_view s) {
    size_t pi = 0, si = 0, star = std::string_view::npos, resume = 0;
    while (si < s.size()) {
        if (pi < p.size() && p[pi] == '*') {
            star = pi++;
            resume = si;
        } else if (pi < p.size() && p[pi] == '?') {
            ++pi;
            si += character_length(s, si);
        } else if (pi < p.size() && p[pi] == s[si]) {
            ++pi, ++si;
        } else if (star != std::string_view::npos) {
            pi = star + 1;
            resume += character_length(s, resume);
            si = resume;
        } else {
            return false;
        }
    }
    while (pi < p.size() && p[pi] == '*') ++pi;
    return pi == p.size();
}

std::string no_match_message(const NodeSelector& selector) {
    return "--nodes: '" + selector.text + "' matches no node";
}

std::vector<bool> selected_subtrees(const NodeGraph& graph, const std::vector<bool>& matched) {
    std::vector<bool> out(graph.parent.size(), false);
    for (int i : graph.order) {
        const int p = graph.parent[i];
        out[i] = matched[i] || (p >= 0 && out[p]);
    }
    return out;
}

}  // namespace shrt
