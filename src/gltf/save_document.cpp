#include "gltf/save_document.hpp"

#include <limits>
#include <span>

#include "gltf/accessor.hpp"
#include "io/file_path.hpp"
#include "gltf/embed_images.hpp"
#include "gltf/resources.hpp"
#include "gltf/uri.hpp"
#include "io/asset_kind.hpp"
#include "io/atomic_file.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

bool same_folder(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
}

// buffers[index]'s byteLength bytes, appended to `out` (held ones without a copy).
bool append_buffer(const Document& doc, size_t index, HeldBuffer& out, std::string& error) {
    if (doc.held_buffers.count(index)) {
        const HeldBuffer* held = held_buffer(doc, index, error);
        if (!held) return false;
        out.append(*held, 0, doc.json["buffers"][index]["byteLength"].get<uint64_t>());
        return true;
    }
    // Where the input holds them: a mapped file's bytes are copied file to file when
    // written, a data URI's are decoded once.
    BufferCache cache(doc);
    const std::optional<uint64_t> size = cache.size(index, error);
    return size && cache.share(index, 0, *size, out, error);
}

// Where a buffer of the input went: into the BIN chunk (index 0) at `base`, or to buffer
// `index` of its own (one without data, base 0).
struct BufferPlace {
    size_t index = 0;
    uint64_t base = 0;
};

// Points `ref` (a bufferView, or the compressed data its EXT_meshopt_compression names) at
// where its buffer went.
bool move_reference(json& ref, const std::vector<BufferPlace>& places, const std::string& where, std::string& error) {
    if (!ref.is_object() || !ref.contains("buffer") || !ref["buffer"].is_number_unsigned() ||
        ref["buffer"].get<uint64_t>() >= places.size()) {
        error = where + ".buffer: not a buffer index";
        return false;
    }
    if (ref.contains("byteOffset") && !ref["byteOffset"].is_number_unsigned()) {
        error = where + ".byteOffset: not a non-negative integer";
        return false;
    }
    const BufferPlace& place = places[ref["buffer"].get<uint64_t>()];
    ref["buffer"] = place.index;
    const uint64_t offset = ref.value("byteOffset", uint64_t{0}) + place.base;
    if (offset != 0 || ref.contains("byteOffset")) ref["byteOffset"] = offset;
    return true;
}

// Every buffer with data in one, each starting 4-byte aligned, as buffer 0 (its byteLength
// set by finish_bin_buffer); buffers without data stay buffers of their own after it.
// bufferViews, and the compressed data EXT_meshopt_compression names, follow.
bool merge_buffers(const Document& doc, json& out, HeldBuffer& bin, std::string& error) {
    auto buffers = out.find("buffers");
    if (buffers == out.end() || !buffers->is_array() || buffers->empty()) {
        out.erase("buffers");
        return true;
    }
    const std::vector<size_t> packed = packed_buffer_indices(doc);
    std::vector<BufferPlace> places;
    json merged, kept = json::array();
    for (size_t i = 0; i < buffers->size(); ++i) {
        if (packed[i] != 0) {
            places.push_back({packed[i], 0});
            kept.push_back((*buffers)[i]);
            continue;
        }
        if (merged.is_null()) merged = (*buffers)[i];
        bin.pad_to(4);
        places.push_back({0, bin.size()});
        if (!append_buffer(doc, i, bin, error)) return false;
    }
    if (out.contains("bufferViews") && out["bufferViews"].is_array()) {
        size_t k = 0;
        for (json& view : out["bufferViews"]) {
            const std::string where = "bufferViews[" + std::to_string(k++) + "]";
            if (!move_reference(view, places, where, error)) return false;
            if (auto ext = view.find("extensions"); ext != view.end() && ext->is_object())
                if (auto meshopt = ext->find("EXT_meshopt_compression"); meshopt != ext->end())
                    if (!move_reference(*meshopt, places, where + ".extensions.EXT_meshopt_compression", error))
                        return false;
        }
    }
    if (merged.is_null()) merged = json::object();
    merged.erase("uri");
    *buffers = json::array({merged});
    for (json& buffer : kept) buffers->push_back(std::move(buffer));
    return true;
}

// Buffer 0 of a GLB is its BIN chunk: its byteLength is the chunk's, images included. One
// is made for images when the document had no buffers; and one that would be empty before
// buffers without data holds 4 zero bytes (a buffer has at least one, and a GLB's buffer 0
// without a uri is its BIN chunk).
void finish_bin_buffer(json& out, HeldBuffer& bin) {
    if (!out.contains("buffers")) {
        if (bin.size() == 0) return;
        out["buffers"] = json::array({json::object()});
    }
    json& buffers = out["buffers"];
    if (bin.size() == 0 && buffers.size() > 1) bin.append(std::string(4, '\0'));
    buffers[0]["byteLength"] = bin.size();
}

// The pieces of `held`, with where each lies in a file when it does.
void append_pieces(const HeldBuffer& held, std::vector<OutputPiece>& out) {
    for (size_t i = 0; i < held.pieces().size(); ++i)
        out.push_back({held.pieces()[i], held.origins()[i], held.lates()[i].get()});
}

struct PendingFile {
    fs::path path;
    HeldBuffer bytes;
};

// External files of the input's buffers and images, copied so that the output's relative
// URIs still hold.
bool copy_external_files(const Document& doc, const fs::path& out_dir, std::vector<PendingFile>& files,
                         std::string& error) {
    for (const char* array : {"buffers", "images"}) {
        auto list = doc.json.find(array);
        if (list == doc.json.end() || !list->is_array()) continue;
        for (size_t i = 0; i < list->size(); ++i) {
            const json& item = (*list)[i];
            if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
            const std::string& uri = item["uri"].get_ref<const std::string&>();
            if (is_data_uri(uri)) continue;
            const std::string where = std::string(array) + "[" + std::to_string(i) + "]";
            std::optional<fs::path> from = resource_path(doc, uri, error);
            if (!from) {
                error = where + ": " + error;
                return false;
            }
            std::optional<std::string> name = percent_decode(uri);
            fs::path relative = path_from_utf8(name.value_or(uri));
            if (relative.is_absolute()) continue;  // allowed by --allow-external-uris: stays where it is
            if (utf8_of(relative.lexically_normal()).rfind("..", 0) == 0) {
                error = where + ": '" + uri + "' lies outside the asset's folder and cannot be copied beside the output; "
                        "write the output into the input's folder";
                return false;
            }
            std::shared_ptr<ByteSource> source = open_file_source(utf8_of(*from), error);
            std::string bytes;
            if (!source || !source->read(0, source->size(), bytes, error)) {
                error = where + ": '" + uri + "': " + error;
                return false;
            }
            files.push_back({out_dir / relative, HeldBuffer(std::move(bytes))});
        }
    }
    return true;
}

}  // namespace

std::optional<ContainerFormat> format_from_extension(const std::string& path) {
    switch (kind_from_extension(path)) {
        case AssetKind::glb: return ContainerFormat::glb;
        case AssetKind::gltf: return ContainerFormat::gltf;
        default: return std::nullopt;
    }
}

fs::path buffer_file_beside(const fs::path& output) {
    fs::path file = output;
    return file.replace_filename(path_from_utf8(utf8_of(output.stem()) + ".bin"));
}

bool container_keeps_json(const Document& doc, ContainerFormat format) {
    // A GLB's images are in bufferViews: embed_images moves those with a uri there.
    if (auto images = doc.json.find("images"); format == ContainerFormat::glb && images != doc.json.end() && images->is_array())
        for (const json& image : *images)
            if (image.is_object() && image.contains("uri")) return false;
    auto buffers = doc.json.find("buffers");
    if (buffers == doc.json.end()) return true;
    if (!buffers->is_array() || buffers->empty() || !(*buffers)[0].is_object()) return false;
    const json& first = (*buffers)[0];
    if (format == ContainerFormat::gltf)
        return first.contains("uri") || (doc.format != ContainerFormat::glb && !doc.held_buffers.count(0));
    // GLB: merge_buffers leaves buffer 0 with data and no uri, the buffers without data
    // after it, and views of them, as they are.
    if (first.contains("uri") || buffer_has_no_data(doc, 0) || !first.contains("byteLength") ||
        !first["byteLength"].is_number_unsigned())
        return false;
    for (size_t i = 1; i < buffers->size(); ++i)
        if (!buffer_has_no_data(doc, i)) return false;
    auto views = doc.json.find("bufferViews");
    if (views == doc.json.end() || !views->is_array()) return true;
    for (const json& view : *views) {
        if (!view.is_object() || !view.contains("buffer") || !view["buffer"].is_number_unsigned() ||
            view["buffer"].get<uint64_t>() >= buffers->size() ||
            (view.contains("byteOffset") && !view["byteOffset"].is_number_unsigned()))
            return false;
    }
    return true;
}

SaveResult save_document(const Document& doc, const std::string& output, ContainerFormat format,
                         const JsonAsText& given, unsigned threads, Durability durability) {
    SaveResult r;
    const std::vector<std::string_view>* json_text = given.whole;
    const bool to_stdout = output == "-";
    const fs::path out_path = path_from_utf8(output);
    fs::path out_dir = to_stdout || out_path.parent_path().empty() ? fs::path(".") : out_path.parent_path();
    // Standard output has no folder: its document keeps the URIs as they are.
    const bool moved = !to_stdout && !same_folder(out_dir, doc.base_dir);
    std::error_code ec;
    if (!to_stdout && !std::filesystem::is_directory(out_dir, ec)) {
        r.ok = false;
        r.write_failed = true;
        r.error = output + ": folder " + utf8_of(out_dir) + " does not exist";
        return r;
    }

    std::vector<PendingFile> files;
    HeldBuffer bin;
    std::vector<OutputPiece> document;
    // A GLB of one buffer, as a bake or a GLB input leaves it, is written with its JSON as
    // it is (a document of 100,000 bufferViews is not copied to change none of them).
    // Its buffer is appended as it is: the bytes held or located are its byteLength.
    const bool as_it_is = format == ContainerFormat::glb && container_keeps_json(doc, format);
    if (as_it_is && doc.json.contains("buffers") && !append_buffer(doc, 0, bin, r.error)) {
        r.ok = false;
        return r;
    }
    // Otherwise only the members a container changes are copied; the rest of a large
    // document is written from where it is.
    json out = json::object();
    for (const char* key : {"buffers", "bufferViews"})
        if (auto it = doc.json.find(key); !as_it_is && it != doc.json.end()) out[key] = *it;
    auto replaced = [&out, &given, as_it_is] {
        JsonReplacements r;
        for (const auto& [key, text] : given.members) r.push_back({key, nullptr, text});
        if (as_it_is) return r;
        for (const char* key : {"buffers", "bufferViews"}) r.push_back({key, out.contains(key) ? &out[key] : nullptr, {}});
        if (out.contains("images")) r.push_back({"images", &out["images"], {}});  // embedded ones
        return r;
    };

    if (format == ContainerFormat::glb) {
        // Images follow the buffers in the BIN chunk.
        if (!as_it_is && !(merge_buffers(doc, out, bin, r.error) && embed_images(doc, out, bin, r.error))) {
            r.ok = false;
            return r;
        }
        if (!as_it_is) finish_bin_buffer(out, bin);
    } else if ((doc.format == ContainerFormat::glb || doc.held_buffers.count(0)) && out.contains("buffers") &&
               out["buffers"].is_array() && !out["buffers"].empty() && out["buffers"][0].is_object() &&
               !out["buffers"][0].contains("uri")) {
        HeldBuffer bytes;
        if (!append_buffer(doc, 0, bytes, r.error)) {
            r.ok = false;
            return r;
        }
        if (to_stdout) {
            out["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(bytes.bytes());
        } else {
            const fs::path file = buffer_file_beside(out_path);
            out["buffers"][0]["uri"] = utf8_of(file.filename());
            files.push_back({out_dir / file.filename(), std::move(bytes)});
        }
    }
    // A GLB has every buffer and image inside it; a .gltf its external files beside it.
    if (moved && format == ContainerFormat::gltf && !copy_external_files(doc, out_dir, files, r.error)) {
        r.ok = false;
        return r;
    }

    if (json_text && !as_it_is) {
        for (const char* key : {"buffers", "bufferViews", "images"}) {
            auto before = doc.json.find(key);
            auto after = out.find(key);
            // `out` holds images only when it changes them.
            const bool copied = std::string_view(key) != "images";
            if ((copied && (before == doc.json.end()) != (after == out.end())) ||
                (after != out.end() && (before == doc.json.end() || *after != *before))) {
                r.ok = false;
                r.error = std::string("internal: the container changes ") + key + " of a document given as text";
                return r;
            }
        }
    }
    // The JSON is written from where it is, between the pieces that frame it (never joined
    // with them: that was a copy of 20 MB for a 100,000-node document), the members given
    // as text as pieces of their own (a bake's 25 MB of nodes).
    std::string head, after;
    JsonPieces dumped;
    std::vector<std::string_view> dumped_pieces;
    std::span<const std::string_view> json_pieces;
    if (json_text) {
        json_pieces = *json_text;
    } else {
        dumped = dump_json_pieces(doc.json, replaced(), format == ContainerFormat::glb ? -1 : 2, JsonZero::keep_sign,
                                  threads);
        if (format == ContainerFormat::gltf) dumped.text += '\n';
        dumped_pieces = dumped.pieces();
        json_pieces = dumped_pieces;
    }
    if (format == ContainerFormat::glb) {
        uint64_t json_size = 0;
        for (std::string_view piece : json_pieces) json_size += piece.size();
        if (20 + json_size + 8 + bin.size() + 8 > std::numeric_limits<uint32_t>::max()) {
            r.ok = false;
            r.error = "GLB output would exceed 4 GiB";
            return r;
        }
        const uint64_t bin_size = bin.size();
        const bool has_bin = bin_size > 0 || (as_it_is ? doc.json.contains("buffers") : out.contains("buffers"));
        head = glb_before_json(json_size, has_bin ? &bin_size : nullptr);
        after = glb_after_json(json_size, has_bin ? &bin_size : nullptr);
        document.push_back({head, {}});
        for (std::string_view piece : json_pieces) document.push_back({piece, {}});
        document.push_back({after, {}});
        if (has_bin) {
            append_pieces(bin, document);
            document.push_back({glb_tail(bin_size), {}});
        }
    } else {
        for (std::string_view piece : json_pieces) document.push_back({piece, {}});
    }

    // Every file goes to its temporary file first; they are renamed into place only when
    // all are written, the document last, so that a failure leaves none of them behind.
    auto failed = [&r](const std::string& name) {
        r.ok = false;
        r.write_failed = true;
        r.error = name + ": " + r.error;
        return r;
    };
    AtomicFile document_file;
    if (!document_file.prepare(output, document, r.error, durability))
        return failed(to_stdout ? "standard output" : output);
    std::vector<AtomicFile> prepared(files.size());
    for (size_t i = 0; i < files.size(); ++i) {
        std::vector<OutputPiece> pieces;
        append_pieces(files[i].bytes, pieces);
        if (!make_folders(utf8_of(files[i].path.parent_path()), r.error, durability) ||
            !prepared[i].prepare(utf8_of(files[i].path), pieces, r.error, durability))
            return failed(utf8_of(files[i].path));
    }
    for (size_t i = 0; i < files.size(); ++i) {
        if (!prepared[i].commit(r.error)) return failed(utf8_of(files[i].path));
        r.written.push_back(utf8_of(files[i].path));
    }
    if (!document_file.commit(r.error)) return failed(output);
    r.written.push_back(output);
    return r;
}

}  // namespace shrt
