// The GLB container (glTF 2.0 §4.4): a 12-byte header, a JSON chunk, an optional BIN
// chunk, then chunks of unknown types that readers ignore.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "io/byte_source.hpp"

namespace shrt {

inline constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
inline constexpr uint32_t kChunkJson = 0x4E4F534A;
inline constexpr uint32_t kChunkBin = 0x004E4942;

struct ByteRange {
    uint64_t offset = 0;
    uint64_t length = 0;
};

struct GlbLayout {
    ByteRange json;
    std::optional<ByteRange> bin;
};

// True when the first bytes are the GLB magic.
bool looks_like_glb(const ByteSource& source);

// Checks the container strictly against the real size — magic, version 2, declared length,
// chunk lengths and 4-byte alignment, JSON first, at most one BIN and only second — reading
// the chunk headers only, never the chunk contents.
std::optional<GlbLayout> read_glb_layout(const ByteSource& source, std::string& error);

// A GLB of the JSON text (padded with spaces) and, when given, the BIN bytes (padded with
// zeros).
std::string write_glb(std::string_view json, const std::string* bin);

// The same in pieces, for a document too large to join: glb_before_json() is the header
// and the JSON chunk's header, the JSON text follows, then glb_after_json() (its padding
// and, when `bin_size` is given, the BIN chunk's header), the BIN bytes and
// glb_tail(bin_size) zeros.
std::string glb_before_json(uint64_t json_size, const uint64_t* bin_size);
std::string glb_after_json(uint64_t json_size, const uint64_t* bin_size);
std::string_view glb_tail(uint64_t bin_size);

}  // namespace shrt
