// Accessor data as doubles (glTF 2.0 §5.1, §3.11 for normalized integers), every count,
// offset and stride checked against the real buffer sizes before anything is read.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "gltf/compressed_data.hpp"
#include "gltf/document.hpp"

namespace shrt {

// The buffers of a document, read as accessors need them. A buffer in a file (a GLB's BIN
// chunk, a .bin beside the asset) is read range by range, so that the bytes an operation
// replaces are read once and never held whole; a data URI is decoded once and kept.
// Safe to use from several threads at once (a bake reads accessors on several).
class BufferCache {
public:
    // `held`: whether the buffers an operation holds in the document are looked at; not by
    // a reader of the input that goes on while the operation replaces them (its entries
    // located before that, since locating reads the document's buffers).
    enum class Held { used, ignored };
    explicit BufferCache(const Document& doc, Held held = Held::used) : doc_(doc), held_(held) {}
    // How many bytes buffers[index] has (a held buffer: all it holds), checked against
    // what holds them.
    std::optional<uint64_t> size(size_t index, std::string& error);
    // Bytes [offset, offset + length) of buffers[index], which the caller checked against
    // size(): where they are held, or read into `scratch`.
    std::optional<std::string_view> range(size_t index, uint64_t offset, uint64_t length, std::string& scratch,
                                          std::string& error);
    // The same bytes appended to `out`: shared where they are held, else read.
    bool share(size_t index, uint64_t offset, uint64_t length, HeldBuffer& out, std::string& error);

    // Compressed data, decoded once and kept (codec/): the bytes of bufferViews[view] when
    // EXT_meshopt_compression holds them (`stream` its members), and of accessors[index]
    // when a Draco primitive holds them (null, `error` empty, when none does). Errors name
    // the view or primitive and say what is corrupt.
    std::shared_ptr<const std::string> meshopt_view(size_t view, const MeshoptView& stream, std::string& error);
    std::shared_ptr<const std::string> draco_accessor(size_t index, int component_type, int components, uint64_t count,
                                                      std::string& error);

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
    const Held held_;
    std::mutex mutex_;  // guards entries_ while they are located, and joins of held buffers
    std::vector<std::unique_ptr<Entry>> entries_;
    // Guards what follows; held while decoding (rare, and once each). Recursive: a Draco
    // mesh in a compressed view is decoded within.
    std::recursive_mutex decoded_mutex_;
    std::unordered_map<size_t, std::shared_ptr<const std::string>> meshopt_views_, draco_accessors_;
    std::optional<std::unordered_map<size_t, DracoSource>> draco_sources_;  // found at the first need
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

// Where an accessor's elements lie, checked as read_accessor checks them, so that a long
// accessor can be read a range at a time (a bake then holds a few thousand elements as
// doubles, not millions).
struct AccessorLayout {
    size_t count = 0;
    int components = 0;
    int matrix_rows = 0;    // 2, 3 or 4 for MAT2, MAT3, MAT4, whose columns may be padded
    int component_type = 5126;
    bool normalized = false;
    bool sparse = false;    // values replaced by sparse ones: read it whole with read_accessor
    bool has_view = false;  // its elements lie somewhere (a view, or decoded bytes); else all are zero
    size_t buffer = 0;      // where element 0 lies, with a view
    uint64_t offset = 0;
    uint64_t stride = 0;
    // Compressed data decoded (a meshopt view's, a Draco primitive's): the elements lie
    // in it from `offset`, not in `buffer`.
    std::shared_ptr<const std::string> decoded;
};
std::optional<AccessorLayout> accessor_layout(const Document& doc, BufferCache& buffers, size_t index,
                                              std::string& error);

// Elements [first, first + n) of an accessor that is not sparse (first + n <= count), as
// n × components doubles in `out` (resized to that); zeros for one without data.
bool read_accessor_range(BufferCache& buffers, const AccessorLayout& layout, size_t first, size_t n,
                         std::vector<double>& out, std::string& error);

int component_count(const std::string& type);  // 0 for an unknown type
int matrix_rows(const std::string& type);      // 2, 3, 4 for MAT2, MAT3, MAT4; else 0
int component_size(int component_type);        // 0 for an unknown type

}  // namespace shrt
