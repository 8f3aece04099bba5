// A glTF asset as shrt holds it: the JSON document exactly as read (key order, unknown
// members, extensions, extras, 64-bit integers), and where its binary data can be found.
// Writers emit this document, changed only where an operation changes it.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "gltf/glb.hpp"
#include "gltf/held_buffer.hpp"
#include "io/asset_kind.hpp"
#include "io/byte_source.hpp"

namespace shrt {

enum class ContainerFormat { gltf, glb };

struct LoadOptions {
    bool allow_external_uris = false;
    std::optional<ContainerFormat> format;  // else by the bytes
};

struct Document {
    std::string name;                 // as given, for messages ("-" is standard input)
    std::filesystem::path base_dir;   // relative URIs resolve against it
    ContainerFormat format = ContainerFormat::gltf;
    nlohmann::ordered_json json;
    std::shared_ptr<ByteSource> source;  // the input, for a GLB's BIN chunk
    std::optional<ByteRange> bin;        // the BIN chunk in `source`, not read until needed
    bool allow_external_uris = false;
    // Buffers an operation rebuilt in memory, by index, as pieces of the memory they came
    // from: they replace what the source or the URI holds. One without a `uri` is written beside a .gltf output as OUTPUT_STEM.bin.
    std::map<size_t, HeldBuffer> held_buffers;
};

// Reads and parses the JSON (for a GLB, only its JSON chunk). Errors name what is wrong,
// e.g. "GLB: header declares 1024 bytes, file has 1000" or "JSON: parse error at line 3,
// column 7: ...".
std::optional<Document> load_document(const std::string& path, const LoadOptions& options, std::string& error);

// Same, from bytes already read (standard input, tests, fuzzing).
std::optional<Document> load_document_from(std::shared_ptr<ByteSource> source, std::string name,
                                           std::filesystem::path base_dir, const LoadOptions& options,
                                           std::string& error);

// The same, with the JSON read but not parsed: doc.json is empty and `text` holds it (for
// a GLB, its JSON chunk), for commands that can work on the text (rewrite). Parsing it
// afterwards (parse_gltf_json into doc.json) gives load_document's Document.
struct UnparsedDocument {
    Document doc;
    std::string text;
};
std::optional<UnparsedDocument> load_unparsed_document(const std::string& path, const LoadOptions& options,
                                                       std::string& error);
std::optional<UnparsedDocument> load_unparsed_from(std::shared_ptr<ByteSource> source, std::string name,
                                                   std::filesystem::path base_dir, const LoadOptions& options,
                                                   std::string& error);

std::string_view container_name(ContainerFormat format);

// The steps of loading, for loaders that need less than a Document (load_node_table).
// The JSON text: the file, or a GLB's JSON chunk (`bin` then names its BIN chunk). `name`
// (as given) only shapes the message for a file that is neither.
bool read_json_text(const ByteSource& source, std::string_view name, const LoadOptions& options,
                    ContainerFormat& format, std::optional<ByteRange>& bin, std::string& text, std::string& error);
// The same as a view: of the source's bytes where it holds them (a mapped file) and the
// text is 1 MiB or more, at `viewed_at` in it, else of `held`, into which they are read;
// valid while both live.
bool view_json_text(const ByteSource& source, std::string_view name, const LoadOptions& options,
                    ContainerFormat& format, std::optional<ByteRange>& bin, std::string& held, std::string_view& text,
                    std::optional<uint64_t>& viewed_at, std::string& error);
// Parses it (a leading byte-order mark is tolerated) and checks asset.version.
bool parse_gltf_json(std::string_view text, nlohmann::ordered_json& out, std::string& error);
std::string_view without_bom(std::string_view text);

// What `asset` says: enough to tell a glTF 2.x document.
struct AssetVersion {
    bool is_object = false;
    std::optional<std::string> version;  // when a string
};
bool check_asset_version(const AssetVersion& asset, std::string& error);

// True when the text, after an optional byte-order mark and white space, opens a JSON
// object: how a .gltf is told from other files.
bool starts_like_json_object(std::string_view text);

// What the first bytes of a file say it is: the GLB magic "glTF", a JSON object (.gltf),
// else OBJ (CLI.md: an input's format, sniffed).
AssetKind kind_from_bytes(std::string_view head);

}  // namespace shrt
