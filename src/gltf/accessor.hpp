// Accessor data as doubles (glTF 2.0 §5.1, §3.11 for normalized integers), every count,
// offset and stride checked against the real buffer sizes before anything is read.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gltf/document.hpp"

namespace shrt {

// Buffers of a document, each loaded the first time an accessor needs it.
class BufferCache {
public:
    explicit BufferCache(const Document& doc) : doc_(doc) {}
    std::optional<std::string_view> get(size_t index, std::string& error);
    // Appends bytes [offset, offset + length) of buffers[index], which get() returned and
    // the caller checked the range against, to `out` without copying them.
    // Its size, without joining a held buffer's pieces.
    std::optional<uint64_t> size(size_t index, std::string& error);
    void share(size_t index, uint64_t offset, uint64_t length, HeldBuffer& out) const;

private:
    const Document& doc_;
    std::vector<std::shared_ptr<const std::string>> buffers_;
};

struct AccessorData {
    size_t count = 0;
    int components = 0;          // 1 (SCALAR) … 16 (MAT4)
    int component_type = 5126;   // 5120 … 5126
    bool normalized = false;
    std::vector<double> values;  // count × components, sparse values applied, normalized decoded
};

// Errors name the accessor and what does not fit, e.g. "accessors[3]: count 4000000000 ×
// stride 12 exceeds bufferView 2 (1024 bytes)".
std::optional<AccessorData> read_accessor(const Document& doc, BufferCache& buffers, size_t index, std::string& error);

int component_count(const std::string& type);  // 0 for an unknown type
int component_size(int component_type);        // 0 for an unknown type

}  // namespace shrt
