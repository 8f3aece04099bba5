// Binary data an operation rewrites: new bufferViews collected while it works, then every
// view still in the document packed into one buffer, so that no dead bytes remain between
// them.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "gltf/accessor.hpp"
#include "gltf/document.hpp"

namespace shrt {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;  // bufferView targets

// New bufferViews, appended to the document as they are added; their bytes wait in a
// buffer of their own, appended by finish().
class NewBufferViews {
public:
    explicit NewBufferViews(Document& doc);
    // A bufferView holding `bytes`, 4-byte aligned; `stride` 0 leaves byteStride out.
    size_t add(std::string bytes, int target, uint64_t stride = 0);
    // The same for the `size` bytes `bytes` holds.
    size_t add(std::shared_ptr<const char[]> bytes, size_t size, int target, uint64_t stride = 0);
    // The same for bytes still being made.
    size_t add(std::shared_ptr<LateBytes> bytes, int target, uint64_t stride = 0);
    bool empty() const { return bytes_.size() == 0; }
    // Appends the buffer behind the new views (held in memory).
    void finish();

private:
    size_t add(std::string_view bytes, std::shared_ptr<const void> owner, int target, uint64_t stride);
    // Bytes under kCopiedBelow are copied into blocks of their own: 300,000 views of a few
    // hundred bytes (a bake of 100,000 nodes drawing 16 small meshes) are then a few
    // hundred pieces, not an allocation and a piece each.
    size_t add_copied(std::string_view bytes, int target, uint64_t stride);
    size_t add_view(uint64_t size, int target, uint64_t stride);  // the view for bytes appended next

    static constexpr size_t kCopiedBelow = 4096, kBlock = size_t{256} << 10;

    Document& doc_;
    size_t buffer_;
    HeldBuffer bytes_;
    std::shared_ptr<char[]> block_;  // where copied bytes go, from block_used_ on
    size_t block_used_ = 0;
};

// Every bufferView copied into buffer 0, 4-byte aligned, in view order; other buffers
// are gone. The new buffer is held as pieces of the buffers it came from (nothing is
// copied until it is written), or is a data URI when every buffer was one.
// Errors name the view or buffer that could not be read. `buffers` (of this document)
// must not be used afterwards: the buffers it holds are replaced.
bool repack_buffers(Document& doc, BufferCache& buffers, std::string& error);

// Whether repack_buffers would write the document's data as a data URI: every buffer is
// one, or one the operation added.
bool repacks_as_data_uri(const Document& doc);

}  // namespace shrt
