#include "gltf/glb.hpp"

#include <cstdio>
#include <cstring>

namespace shrt {
namespace {

uint32_t le32(const std::string& bytes, size_t at) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at);
    return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
           static_cast<uint32_t>(p[3]) << 24;
}

void put32(std::string& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

std::string hex(uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%08X", v);
    return buf;
}

}  // namespace

bool looks_like_glb(const ByteSource& source) {
    std::string head, error;
    return source.size() >= 4 && source.read(0, 4, head, error) && le32(head, 0) == kGlbMagic;
}

std::optional<GlbLayout> read_glb_layout(const ByteSource& source, std::string& error) {
    const uint64_t size = source.size();
    std::string head;
    if (size < 12) {
        error = "GLB: file of " + std::to_string(size) + " bytes is shorter than the 12-byte header";
        return std::nullopt;
    }
    if (!source.read(0, 12, head, error)) return std::nullopt;
    if (le32(head, 0) != kGlbMagic) {
        error = "GLB: bad magic " + hex(le32(head, 0));
        return std::nullopt;
    }
    if (le32(head, 4) != 2) {
        error = "GLB: version " + std::to_string(le32(head, 4)) + ", only 2 is supported";
        return std::nullopt;
    }
    const uint64_t declared = le32(head, 8);
    if (declared != size) {
        error = "GLB: header declares " + std::to_string(declared) + " bytes, file has " + std::to_string(size);
        return std::nullopt;
    }

    GlbLayout layout;
    uint64_t at = 12;
    for (int index = 0; at < size; ++index) {
        if (size - at < 8) {
            error = "GLB: chunk " + std::to_string(index) + " at byte " + std::to_string(at) + ": truncated chunk header";
            return std::nullopt;
        }
        std::string chunk;
        if (!source.read(at, 8, chunk, error)) return std::nullopt;
        const uint64_t length = le32(chunk, 0);
        const uint32_t type = le32(chunk, 4);
        const std::string where = "GLB: chunk " + std::to_string(index) + " at byte " + std::to_string(at);
        if (length > size - at - 8) {
            error = where + ": length " + std::to_string(length) + " runs past the end of the file";
            return std::nullopt;
        }
        if (length % 4 != 0) {
            error = where + ": length " + std::to_string(length) + " is not a multiple of 4";
            return std::nullopt;
        }
        ByteRange range{at + 8, length};
        if (index == 0) {
            if (type != kChunkJson) {
                error = where + ": first chunk is " + hex(type) + ", not JSON";
                return std::nullopt;
            }
            layout.json = range;
        } else if (type == kChunkJson) {
            error = where + ": a second JSON chunk";
            return std::nullopt;
        } else if (type == kChunkBin) {
            if (index != 1) {
                error = where + ": BIN chunk must be the second chunk";
                return std::nullopt;
            }
            layout.bin = range;
        }  // chunks of other types are ignored, as the specification asks
        at += 8 + length;
    }
    if (layout.json.offset == 0) {
        error = "GLB: no JSON chunk";
        return std::nullopt;
    }
    return layout;
}

std::string glb_before_json(uint64_t json_size, const uint64_t* bin_size) {
    const uint64_t json_padded = (json_size + 3) & ~uint64_t{3};
    const uint64_t bin_padded = bin_size ? (*bin_size + 3) & ~uint64_t{3} : 0;
    const uint64_t total = 12 + 8 + json_padded + (bin_size ? 8 + bin_padded : 0);
    std::string out;
    put32(out, kGlbMagic);
    put32(out, 2);
    put32(out, static_cast<uint32_t>(total));
    put32(out, static_cast<uint32_t>(json_padded));
    put32(out, kChunkJson);
    return out;
}

std::string glb_after_json(uint64_t json_size, const uint64_t* bin_size) {
    const uint64_t json_padded = (json_size + 3) & ~uint64_t{3};
    std::string out(json_padded - json_size, ' ');
    if (bin_size) {
        put32(out, static_cast<uint32_t>((*bin_size + 3) & ~uint64_t{3}));
        put32(out, kChunkBin);
    }
    return out;
}

std::string_view glb_tail(uint64_t bin_size) { return std::string_view("\0\0\0", 3).substr(0, (4 - bin_size % 4) % 4); }

std::string write_glb(std::string_view json, const std::string* bin) {
    const uint64_t size = bin ? bin->size() : 0;
    const uint64_t* bin_size = bin ? &size : nullptr;
    std::string out = glb_before_json(json.size(), bin_size);
    out += json;
    out += glb_after_json(json.size(), bin_size);
    if (!bin) return out;
    out += *bin;
    out += glb_tail(size);
    return out;
}

}  // namespace shrt
