#include "gltf/resources.hpp"

#include "gltf/uri.hpp"
#include "io/file_path.hpp"
#include "io/byte_source.hpp"

namespace shrt {

std::optional<std::filesystem::path> resource_path(const Document& doc, const std::string& uri, std::string& error) {
    return resolve_file_uri(uri, doc.base_dir, doc.allow_external_uris, error);
}

std::vector<std::filesystem::path> external_files(const Document& doc) {
    std::vector<std::filesystem::path> out;
    for (const char* array : {"buffers", "images"}) {
        auto list = doc.json.find(array);
        if (list == doc.json.end() || !list->is_array()) continue;
        for (const auto& item : *list) {
            if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
            const std::string& uri = item["uri"].get_ref<const std::string&>();
            if (is_data_uri(uri)) continue;
            std::string error;
            if (std::optional<std::filesystem::path> path = resource_path(doc, uri, error)) out.push_back(*path);
        }
    }
    return out;
}

bool buffer_has_no_data(const Document& doc, size_t index) {
    if (doc.held_buffers.count(index) || (index == 0 && doc.format == ContainerFormat::glb)) return false;
    auto buffers = doc.json.find("buffers");
    // What is not a buffer object is left to the readers, whose messages say what is wrong.
    if (buffers == doc.json.end() || !buffers->is_array() || index >= buffers->size()) return false;
    const auto& buffer = (*buffers)[index];
    return buffer.is_object() && !buffer.contains("uri");
}

std::vector<size_t> packed_buffer_indices(const Document& doc) {
    std::vector<size_t> out;
    auto buffers = doc.json.find("buffers");
    if (buffers == doc.json.end() || !buffers->is_array()) return out;
    size_t kept = 0;
    for (size_t i = 0; i < buffers->size(); ++i) out.push_back(buffer_has_no_data(doc, i) ? ++kept : 0);
    return out;
}

const HeldBuffer* held_buffer(const Document& doc, size_t index, std::string& error) {
    auto held = doc.held_buffers.find(index);
    if (held == doc.held_buffers.end()) {
        error = "buffers[" + std::to_string(index) + "]: not held in memory";
        return nullptr;
    }
    const auto& buffers = doc.json.find("buffers");
    if (buffers == doc.json.end() || !buffers->is_array() || index >= buffers->size() || !(*buffers)[index].is_object() ||
        !(*buffers)[index].contains("byteLength") || !(*buffers)[index]["byteLength"].is_number_unsigned() ||
        (*buffers)[index]["byteLength"].get<uint64_t>() > held->second.size()) {
        error = "buffers[" + std::to_string(index) + "]: byteLength does not match the bytes held";
        return nullptr;
    }
    return &held->second;
}

std::optional<BufferLocation> locate_buffer(const Document& doc, size_t index, std::string& error) {
    const std::string where = "buffers[" + std::to_string(index) + "]";
    const auto& buffers = doc.json.find("buffers");
    if (buffers == doc.json.end() || !buffers->is_array() || index >= buffers->size() || !(*buffers)[index].is_object()) {
        error = where + ": no such buffer";
        return std::nullopt;
    }
    const auto& buffer = (*buffers)[index];
    auto length_it = buffer.find("byteLength");
    if (length_it == buffer.end() || !length_it->is_number_unsigned()) {
        error = where + ".byteLength: missing or not a non-negative integer";
        return std::nullopt;
    }
    BufferLocation at;
    at.length = length_it->get<uint64_t>();
    auto uri = buffer.find("uri");
    if (uri == buffer.end()) {
        if (index != 0 || !doc.bin) {
            error = where + ": no uri, and not a GLB's BIN chunk";
            return std::nullopt;
        }
        if (at.length > doc.bin->length) {
            error = where + ": byteLength " + std::to_string(at.length) + " exceeds the BIN chunk (" +
                    std::to_string(doc.bin->length) + " bytes)";
            return std::nullopt;
        }
        at.file = doc.source;
        at.offset = doc.bin->offset;
        return at;
    }
    if (!uri->is_string()) {
        error = where + ".uri: not a string";
        return std::nullopt;
    }
    const std::string& text = uri->get_ref<const std::string&>();
    if (is_data_uri(text)) {
        std::optional<DataUri> data = decode_data_uri(text, error);
        if (!data) {
            error = where + ".uri: " + error;
            return std::nullopt;
        }
        if (at.length > data->bytes.size()) {
            error = where + ": byteLength " + std::to_string(at.length) + " exceeds the " +
                    std::to_string(data->bytes.size()) + " bytes of its data URI";
            return std::nullopt;
        }
        data->bytes.resize(at.length);
        at.bytes = std::move(data->bytes);
        return at;
    }
    std::optional<std::filesystem::path> path = resource_path(doc, text, error);
    if (!path) {
        error = where + ": " + error;
        return std::nullopt;
    }
    at.file = open_file_source(utf8_of(*path), error);
    if (!at.file) {
        error = where + ": '" + text + "': " + error;
        return std::nullopt;
    }
    if (at.length > at.file->size()) {
        error = where + ": byteLength " + std::to_string(at.length) + " exceeds the " + std::to_string(at.file->size()) +
                " bytes of '" + text + "'";
        return std::nullopt;
    }
    return at;
}

std::optional<std::string> load_buffer(const Document& doc, size_t index, std::string& error) {
    if (auto held = doc.held_buffers.find(index); held != doc.held_buffers.end()) {
        const HeldBuffer* bytes = held_buffer(doc, index, error);
        if (!bytes) return std::nullopt;
        return std::string(bytes->bytes().substr(0, doc.json["buffers"][index]["byteLength"].get<uint64_t>()));
    }
    std::optional<BufferLocation> at = locate_buffer(doc, index, error);
    if (!at) return std::nullopt;
    if (!at->file) return std::move(at->bytes);
    std::string bytes;
    if (!at->file->read(at->offset, at->length, bytes, error)) return std::nullopt;
    return bytes;
}

}  // namespace shrt
