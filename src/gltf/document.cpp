#include "gltf/document.hpp"

#include "io/asset_kind.hpp"
#include "io/file_path.hpp"
#include "text/json_parse.hpp"

namespace shrt {
namespace {

// nlohmann's messages start with "[json.exception.parse_error.101] "; the rest is useful.
std::string json_error_text(const std::exception& e) {
    std::string what = e.what();
    size_t end = what.find("] ");
    return end != std::string::npos && what.front() == '[' ? what.substr(end + 2) : what;
}

// Arrays and objects nested deeper than this are refused before parsing: every later walk
// of the document (writing it, copying it) takes one level of the stack per level.
constexpr int kMaxJsonDepth = 512;

bool check_depth(std::string_view text, std::string& error) {
    int depth = 0;
    bool in_string = false;
    for (size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonDepth) {
                error = "JSON: byte " + std::to_string(i + 1) + ": arrays and objects nested deeper than " +
                        std::to_string(kMaxJsonDepth) + " levels";
                return false;
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return true;
}

// glTF JSON is UTF-8 (glTF 2.0 §3.1); UTF-16 would otherwise be reported as a syntax error.
bool refuse_utf16(std::string_view text, std::string& error) {
    std::string_view bom = utf16_byte_order_mark(text);
    if (bom.empty()) return false;
    error = "JSON: UTF-16 text (byte-order mark " + std::string(bom) + "); glTF JSON must be UTF-8";
    return true;
}

bool parse_json(std::string_view view, nlohmann::ordered_json& out, std::string& error) {
    if (refuse_utf16(view, error)) return false;
    // The quick parser declines what is nested too deep, and nlohmann decides, and words
    // the message, wherever it declines.
    static_assert(kQuickParseMaxDepth == kMaxJsonDepth);
    if (std::optional<nlohmann::ordered_json> quick = parse_json_quickly(view)) {
        out = std::move(*quick);
    } else {
        if (!check_depth(view, error)) return false;
        try {
            out = nlohmann::ordered_json::parse(view.begin(), view.end());
        } catch (const nlohmann::ordered_json::exception& e) {
            error = "JSON: " + json_error_text(e);
            return false;
        }
    }
    if (!out.is_object()) {
        error = "JSON: the document is not an object";
        return false;
    }
    return true;
}

AssetVersion asset_version_of(const nlohmann::ordered_json& doc) {
    AssetVersion a;
    auto asset = doc.find("asset");
    a.is_object = asset != doc.end() && asset->is_object();
    if (!a.is_object) return a;
    auto version = asset->find("version");
    if (version != asset->end() && version->is_string()) a.version = version->get<std::string>();
    return a;
}

}  // namespace

std::string_view without_bom(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // tolerated before the JSON
    return text;
}

bool check_asset_version(const AssetVersion& asset, std::string& error) {
    if (!asset.is_object) {
        error = "asset: missing (not a glTF 2.0 document)";
        return false;
    }
    if (!asset.version) {
        error = "asset.version: missing";
        return false;
    }
    if (asset.version->rfind("2.", 0) != 0) {
        error = "asset.version: '" + *asset.version + "', only glTF 2.x is supported";
        return false;
    }
    return true;
}

bool parse_gltf_json(std::string_view text, nlohmann::ordered_json& out, std::string& error) {
    return parse_json(without_bom(text), out, error) && check_asset_version(asset_version_of(out), error);
}

namespace {

// read_json_text with `fetch(offset, length)` giving the bytes as `text`.
template <class Fetch>
bool json_text(const ByteSource& source, std::string_view name, const LoadOptions& options, ContainerFormat& format,
               std::optional<ByteRange>& bin, std::string_view& text, std::string& error, Fetch&& fetch) {
    format = options.format.value_or(looks_like_glb(source) ? ContainerFormat::glb : ContainerFormat::gltf);
    if (format == ContainerFormat::glb) {
        std::optional<GlbLayout> layout = read_glb_layout(source, error);
        if (!layout) return false;
        bin = layout->bin;
        return fetch(layout->json.offset, layout->json.length);
    }
    if (!fetch(0, source.size())) return false;
    if (!options.format && !starts_like_json_object(text)) {
        if (refuse_utf16(text, error)) return false;
        // A file named .glb is held to the container, so its message says what is wrong with it.
        if (kind_from_extension(name) == AssetKind::glb && !read_glb_layout(source, error)) return false;
        error = "not glTF: neither JSON ('{') nor GLB ('glTF' magic)";
        return false;
    }
    return true;
}

}  // namespace

bool read_json_text(const ByteSource& source, std::string_view name, const LoadOptions& options,
                    ContainerFormat& format, std::optional<ByteRange>& bin, std::string& text, std::string& error) {
    std::string_view view;
    return json_text(source, name, options, format, bin, view, error, [&](uint64_t offset, uint64_t length) {
        if (!source.read(offset, length, text, error)) return false;
        view = text;
        return true;
    });
}

bool view_json_text(const ByteSource& source, std::string_view name, const LoadOptions& options,
                    ContainerFormat& format, std::optional<ByteRange>& bin, std::string& held, std::string_view& text,
                    std::optional<uint64_t>& viewed_at, std::string& error) {
    return json_text(source, name, options, format, bin, text, error, [&](uint64_t offset, uint64_t length) {
        // A small text is copied: viewed, it would map a page of the file (a huge page
        // where the kernel maps files so) for a few kilobytes.
        constexpr uint64_t kViewAtLeast = uint64_t{1} << 20;
        std::optional<std::string_view> bytes;
        if (length >= kViewAtLeast) bytes = source.view(offset, length);
        if (bytes) {
            text = *bytes;
            viewed_at = offset;
            return true;
        }
        if (!source.read(offset, length, held, error)) return false;
        text = held;
        return true;
    });
}

bool starts_like_json_object(std::string_view text) {
    text = without_bom(text);
    size_t first = text.find_first_not_of(" \t\r\n");
    return first != std::string_view::npos && text[first] == '{';
}

AssetKind kind_from_bytes(std::string_view head) {
    if (head.substr(0, 4) == "glTF") return AssetKind::glb;
    return starts_like_json_object(head) ? AssetKind::gltf : AssetKind::obj;
}

std::string_view container_name(ContainerFormat format) { return format == ContainerFormat::glb ? "glb" : "gltf"; }

namespace {

std::shared_ptr<ByteSource> open_input(const std::string& path, std::filesystem::path& dir, std::string& error) {
    dir = input_folder(path);
    return path == "-" ? read_stdin_source(error) : open_file_source(path, error);
}

}  // namespace

std::optional<UnparsedDocument> load_unparsed_from(std::shared_ptr<ByteSource> source, std::string name,
                                                   std::filesystem::path base_dir, const LoadOptions& options,
                                                   std::string& error) {
    UnparsedDocument out;
    Document& doc = out.doc;
    doc.name = std::move(name);
    doc.base_dir = std::move(base_dir);
    doc.allow_external_uris = options.allow_external_uris;
    if (!read_json_text(*source, doc.name, options, doc.format, doc.bin, out.text, error)) return std::nullopt;
    doc.source = std::move(source);
    return out;
}

std::optional<Document> load_document_from(std::shared_ptr<ByteSource> source, std::string name,
                                           std::filesystem::path base_dir, const LoadOptions& options,
                                           std::string& error) {
    std::optional<UnparsedDocument> loaded =
        load_unparsed_from(std::move(source), std::move(name), std::move(base_dir), options, error);
    if (!loaded || !parse_gltf_json(loaded->text, loaded->doc.json, error)) return std::nullopt;
    return std::move(loaded->doc);
}

std::optional<Document> load_document(const std::string& path, const LoadOptions& options, std::string& error) {
    std::filesystem::path dir;
    std::shared_ptr<ByteSource> source = open_input(path, dir, error);
    if (!source) return std::nullopt;
    return load_document_from(std::move(source), path, dir, options, error);
}

std::optional<UnparsedDocument> load_unparsed_document(const std::string& path, const LoadOptions& options,
                                                       std::string& error) {
    std::filesystem::path dir;
    std::shared_ptr<ByteSource> source = open_input(path, dir, error);
    if (!source) return std::nullopt;
    return load_unparsed_from(std::move(source), path, dir, options, error);
}

}  // namespace shrt
