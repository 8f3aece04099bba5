// The bytes behind a document's buffers and images: a GLB's BIN chunk, data URIs, or
// files inside the asset's folder (CLI.md: never outside it unless allowed).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gltf/document.hpp"

namespace shrt {

// Exactly buffers[index].byteLength bytes. Errors name the buffer and the source, e.g.
// "buffers[1]: byteLength 1000 exceeds the 800 bytes of 'a.bin'".
std::optional<std::string> load_buffer(const Document& doc, size_t index, std::string& error);

// Where buffers[index] (not a held one) lies: `length` (its byteLength) bytes at `offset`
// of `file` (a GLB's BIN chunk, or a file beside the asset), read on demand, or the bytes
// of its data URI. Checked as load_buffer checks, without reading the file.
struct BufferLocation {
    std::shared_ptr<ByteSource> file;  // null for a data URI
    uint64_t offset = 0;
    uint64_t length = 0;
    std::string bytes;  // a data URI's, cut to `length`
};
std::optional<BufferLocation> locate_buffer(const Document& doc, size_t index, std::string& error);

// True when buffers[index] has no bytes at all: no uri, not a GLB's BIN chunk (buffer 0 of
// a .glb input) and not held in memory by an operation. EXT_meshopt_compression's fallback
// buffer is one (every `gltfpack -cc` output has it), a placeholder another. Writers keep
// such a buffer, and the views of it, without reading it.
bool buffer_has_no_data(const Document& doc, size_t index);

// Where each buffer goes when those with data are packed into buffer 0 (a GLB's BIN chunk,
// a bake's repacked buffer): 0 for them, and 1, 2, ... in order for those without data,
// which stay buffers of their own.
std::vector<size_t> packed_buffer_indices(const Document& doc);

// The bytes of a buffer the document holds in memory (Document::held_buffers), without a
// copy; null with `error` set when it is not held or shorter than its byteLength. A held
// buffer longer than its byteLength is cut to it by load_buffer, not here: callers use
// the byteLength.
const HeldBuffer* held_buffer(const Document& doc, size_t index, std::string& error);

// Every file the document's buffers and images name by URI (not data URIs), in the order
// they appear, where the sandbox allows it: what an output depends on besides the asset.
std::vector<std::filesystem::path> external_files(const Document& doc);

// The file a relative, non-data URI of the document names (checked against the sandbox).
std::optional<std::filesystem::path> resource_path(const Document& doc, const std::string& uri, std::string& error);

}  // namespace shrt
