// Writes a document as .gltf or .glb. The JSON is the document as held (only what an
// operation changed differs); binary data is carried over byte for byte:
// - GLB output is self-contained, with one BIN buffer: every buffer with data merged, then
//   every image that had a uri (embed_images), each 4-byte aligned, bufferView offsets
//   moved. Buffers without data (buffer_has_no_data) stay buffers of their own after it.
//   Nothing is written beside it.
// - .gltf output from a GLB puts the BIN chunk in OUTPUT_STEM.bin beside it (a data URI when
//   writing to standard output); so does a buffer 0 held in memory without a uri.
// - A .gltf's external files are referenced where they are when the output goes to the
//   input's folder, and copied beside the output (same relative path) otherwise.
// Every file is written to a temporary file first, and all are renamed into place only once
// every one is written, the document last (io/atomic_file.hpp).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gltf/document.hpp"
#include "io/atomic_file.hpp"

namespace shrt {

struct SaveResult {
    bool ok = true;
    bool write_failed = false;  // true: an output could not be written (exit 4), else bad input (3)
    std::string error;
    std::vector<std::string> written;  // every file written, the document last
};

// JSON given as text rather than held in doc.json:
// - `whole`: the document's JSON (an edited input, whose members other than buffers,
//   bufferViews and images doc.json need not hold), written as it is: only for a container
//   that keeps the JSON as it is (container_keeps_json); any other fails;
// - `members`: top-level members written as this text in place of doc.json's value, a
//   placeholder (bake's edited "nodes").
struct JsonAsText {
    const std::vector<std::string_view>* whole = nullptr;  // the whole JSON, in pieces
    std::vector<std::pair<std::string, std::string_view>> members;
};

// `threads`: how many may write the JSON (text/json_text.hpp); `durability`: whether every
// file written is synced before its rename and its folder after (io/atomic_file.hpp).
SaveResult save_document(const Document& doc, const std::string& output, ContainerFormat format,
                         const JsonAsText& given = {}, unsigned threads = 1,
                         Durability durability = Durability::none);

// True when writing `doc` as `format` leaves its JSON as it is: no buffers merged into a
// GLB's BIN chunk, no image moved into it, and no BIN chunk moved to a .bin file beside a
// .gltf.
bool container_keeps_json(const Document& doc, ContainerFormat format);

// The format a file name asks for: .glb → glb, .gltf → gltf, anything else nothing.
std::optional<ContainerFormat> format_from_extension(const std::string& path);

// The file beside a .gltf output that holds its binary buffer: OUT's stem + ".bin".
std::filesystem::path buffer_file_beside(const std::filesystem::path& output);

}  // namespace shrt
