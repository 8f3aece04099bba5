#include "gltf/uri.hpp"

#include <array>
#include <cctype>

#include "io/file_path.hpp"
namespace shrt {
namespace {

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

bool has_scheme(std::string_view uri) {
    size_t colon = uri.find(':');
    if (colon == std::string_view::npos || colon == 0) return false;
    if (!std::isalpha(static_cast<unsigned char>(uri[0]))) return false;
    for (size_t i = 1; i < colon; ++i) {
        char c = uri[i];
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return false;
    }
    return true;
}

// True when `inner` is `outer` or below it; both absolute and normalised.
bool is_within(const std::filesystem::path& inner, const std::filesystem::path& outer) {
    auto i = inner.begin();
    for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
        if (o->empty()) continue;  // a trailing separator
        if (i == inner.end() || *i != *o) return false;
    }
    return true;
}

}  // namespace

std::optional<std::string> percent_decode(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            out.push_back(text[i]);
            continue;
        }
        if (i + 2 >= text.size()) return std::nullopt;
        int hi = hex_digit(text[i + 1]), lo = hex_digit(text[i + 2]);
        if (hi < 0 || lo < 0) return std::nullopt;
        out.push_back(static_cast<char>(hi * 16 + lo));
        i += 2;
    }
    return out;
}

std::optional<std::string> decode_base64(std::string_view text) {
    static const std::array<int8_t, 256> table = [] {
        std::array<int8_t, 256> t{};
        t.fill(-1);
        const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(alphabet[i])] = static_cast<int8_t>(i);
        return t;
    }();
    if (text.size() % 4 != 0) return std::nullopt;
    std::string out;
    out.reserve(text.size() / 4 * 3);
    for (size_t i = 0; i < text.size(); i += 4) {
        bool last = i + 4 == text.size();
        int pad = 0;
        if (last && text[i + 3] == '=') pad = text[i + 2] == '=' ? 2 : 1;
        uint32_t v = 0;
        for (int k = 0; k < 4; ++k) {
            int d = k >= 4 - pad ? 0 : table[static_cast<unsigned char>(text[i + k])];
            if (d < 0) return std::nullopt;
            v = v << 6 | static_cast<uint32_t>(d);
        }
        // Padding must not hide set bits (canonical encoding).
        if ((pad == 1 && (v & 0xFF) != 0) || (pad == 2 && (v & 0xFFFF) != 0)) return std::nullopt;
        out.push_back(static_cast<char>(v >> 16));
        if (pad < 2) out.push_back(static_cast<char>(v >> 8 & 0xFF));
        if (pad < 1) out.push_back(static_cast<char>(v & 0xFF));
    }
    return out;
}

std::string encode_base64(std::string_view bytes) {
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (size_t i = 0; i < bytes.size(); i += 3) {
        uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
        out.push_back(alphabet[v >> 18 & 63]);
        out.push_back(alphabet[v >> 12 & 63]);
        out.push_back(i + 1 < bytes.size() ? alphabet[v >> 6 & 63] : '=');
        out.push_back(i + 2 < bytes.size() ? alphabet[v & 63] : '=');
    }
    return out;
}

bool is_data_uri(std::string_view uri) { return uri.substr(0, 5) == "data:"; }

std::optional<DataUri> decode_data_uri(std::string_view uri, std::string& error) {
    size_t comma = uri.find(',');
    if (!is_data_uri(uri) || comma == std::string_view::npos) {
        error = "malformed data URI (no ',')";
        return std::nullopt;
    }
    std::string_view meta = uri.substr(5, comma - 5);
    std::string_view payload = uri.substr(comma + 1);
    bool base64 = meta.size() >= 7 && meta.substr(meta.size() - 7) == ";base64";
    if (base64) meta.remove_suffix(7);
    DataUri out;
    out.media_type = meta.empty() ? "text/plain" : std::string(meta.substr(0, meta.find(';')));
    std::optional<std::string> bytes = base64 ? decode_base64(payload) : percent_decode(payload);
    if (!bytes) {
        error = base64 ? "data URI: invalid base64" : "data URI: invalid percent-encoding";
        return std::nullopt;
    }
    out.bytes = std::move(*bytes);
    return out;
}

std::optional<std::filesystem::path> resolve_file_uri(std::string_view uri, const std::filesystem::path& base_dir,
                                                      bool allow_external, std::string& error) {
    namespace fs = std::filesystem;
    if (has_scheme(uri)) {
        error = "URI '" + std::string(uri) + "' has a scheme; only relative file paths and data: URIs are read";
        return std::nullopt;
    }
    std::optional<std::string> decoded = percent_decode(uri);
    if (!decoded) {
        error = "URI '" + std::string(uri) + "': invalid percent-encoding";
        return std::nullopt;
    }
    if (decoded->find('\0') != std::string::npos || decoded->empty()) {
        error = "URI '" + std::string(uri) + "' is not a file name";
        return std::nullopt;
    }
    // A path from the root ("/a/b.bin") is absolute on every system: on Windows the
    // drive is the current one's.
    const fs::path relative = path_from_utf8(*decoded);
    const bool absolute = relative.is_absolute() || relative.has_root_directory();
    if (absolute && !allow_external) {
        error = "URI '" + std::string(uri) + "' is an absolute path (use --allow-external-uris to follow it)";
        return std::nullopt;
    }
    fs::path path = absolute ? relative : base_dir / relative;
    if (!allow_external) {
        std::error_code ec;
        fs::path real_base = fs::weakly_canonical(fs::absolute(base_dir, ec), ec);
        fs::path real = fs::weakly_canonical(fs::absolute(path, ec), ec);
        if (ec || !is_within(real, real_base)) {
            error = "URI '" + std::string(uri) + "' leaves the asset's folder (use --allow-external-uris to follow it)";
            return std::nullopt;
        }
    }
    return path;
}

}  // namespace shrt
