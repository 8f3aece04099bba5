// Accessor data as doubles (glTF 2.0 §5.1, §3.11 for normalized integers), every count,
// offset and stride checked against the real buffer sizes before anything is read.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gltf/document.hpp"

namespace shrt {

// The buffers of a document, read as accessors need them. A buffer in a file (a GLB's BIN
// chunk, a .bin beside the asset) is read range by range, so that the bytes an operation
// replaces are read once and never held whole; a data URI is decoded once and kept.
// Safe to use from several threads at once (a bake reads accessors on several).
class BufferCache {
public:
    explicit BufferCache(const Document& doc) : doc_(doc) {}
    // How many bytes buffers[index] has (a held buffer: all it holds), checked against
    // what holds them.
    std::optional<uint64_t> size(size_t index, std::string& error);
    // Bytes [offset, offset + length) of buffers[index], which the caller checked against
    // size(): where they are held, or read into `scratch`.
    std::optional<std::string_view> range(size_t index, uint64_t offset, uint64_t length, std::string& scratch,
                                          std::string& error);
    // The same bytes appended to `out`: shared where they are held, else read.
    bool share(size_t index, uint64_t offset, uint64_t length, HeldBuffer& out, std::string& error);

private:
    struct Entry {
        bool located = false;
        std::shared_ptr<ByteSource> file;  // with `offset`; else `bytes`
        uint64_t offset = 0, length = 0;
        std::shared_ptr<const std::string> bytes;
    };
    const Entry* entry(size_t index, std::string& error);
    std::string_view held_bytes(const HeldBuffer& held, uint64_t offset, uint64_t length);

    const Document& doc_;
    std::mutex mutex_;  // guards entries_ while they are located, and joins of held buffers
    std::vector<std::unique_ptr<Entry>> entries_;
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
