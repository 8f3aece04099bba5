// The bytes behind a document's buffers and images: a GLB's BIN chunk, data URIs, or
// files inside the asset's folder (CLI.md: never outside it unless allowed).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gltf/document.hpp"

namespace shrt {

// Exactly buffers[index].byteLength bytes. Errors name the buffer and the source, e.g.
// "buffers[1]: byteLength 1000 exceeds the 800 bytes of 'a.bin'".
std::optional<std::string> load_buffer(const Document& doc, size_t index, std::string& error);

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
