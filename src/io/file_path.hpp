// File names as UTF-8 text and as std::filesystem::path, the same on every system.
// Windows' own conversions of a path to and from `std::string` use the ANSI code page,
// which cannot hold most names, and write `\` between folders: these use UTF-8 and `/`
// (which Windows takes as well), so that names print and compare as on POSIX.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>

namespace shrt {

inline std::filesystem::path path_from_utf8(std::string_view text) {
    return std::filesystem::path(std::u8string(text.begin(), text.end()));
}

inline std::string utf8_of(const std::filesystem::path& path) {
    const std::u8string text = path.generic_u8string();
    return std::string(text.begin(), text.end());
}

// The folder an input's relative URIs are resolved against: its own, "." for standard
// input ("-") or a name without a folder.
inline std::filesystem::path input_folder(std::string_view path) {
    std::filesystem::path dir = path == "-" ? "." : path_from_utf8(path).parent_path();
    return dir.empty() ? std::filesystem::path(".") : dir;
}

// A name as given, with Windows' `\` between folders written `/` (elsewhere `\` is a
// character of a name and stays): one spelling for a file whether it came from the command
// line or from a URI, which a depfile needs, since Make compares names as text.
inline std::string with_forward_slashes(std::string text) {
    if constexpr (std::filesystem::path::preferred_separator == '\\') std::replace(text.begin(), text.end(), '\\', '/');
    return text;
}

}  // namespace shrt
