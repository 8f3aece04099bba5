// glTF URIs (buffers[].uri, images[].uri): data URIs, and relative paths that must stay
// inside the asset's folder unless the user allows otherwise.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace shrt {

struct DataUri {
    std::string media_type;  // "application/octet-stream", "image/png", ...
    std::string bytes;       // decoded
};

// Parses "data:[<media type>][;base64],<data>"; base64 strictly (RFC 4648 alphabet,
// padding required, nothing else), otherwise percent-encoded.
std::optional<DataUri> decode_data_uri(std::string_view uri, std::string& error);

bool is_data_uri(std::string_view uri);

// The file a non-data URI names: percent-decoded once and resolved against `base_dir`.
// Absolute paths, other schemes, and paths that leave `base_dir` (after `..` and symlinks)
// are refused unless `allow_external`; other schemes (http:, ...) are always refused, as
// shrt never fetches.
std::optional<std::filesystem::path> resolve_file_uri(std::string_view uri, const std::filesystem::path& base_dir,
                                                      bool allow_external, std::string& error);

// Strict base64 (RFC 4648 §4): length a multiple of 4, '=' only as final padding.
std::optional<std::string> decode_base64(std::string_view text);
std::string encode_base64(std::string_view bytes);

// Percent-decoding of a URI path; nullopt for a malformed escape.
std::optional<std::string> percent_decode(std::string_view text);

}  // namespace shrt
