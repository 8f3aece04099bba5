#include "gltf/embed_images.hpp"

#include <algorithm>
#include <cctype>
#include <memory>
#include <optional>

#include "gltf/resources.hpp"
#include "io/file_path.hpp"
#include "gltf/uri.hpp"
#include "io/byte_source.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// An image's bytes, appended to `bin`, and the media type its source states, if any.
struct ImageBytes {
    std::string stated_type;  // a data URI's image/ media type
    std::string head;         // the first bytes, for their magic
};

// A data URI's bytes are decoded (and owned by `bin`); a file's are shared where it is
// mapped, so that they are copied file to file when written, else read.
bool append_image(const Document& doc, const std::string& uri, HeldBuffer& bin, ImageBytes& image, std::string& error) {
    constexpr uint64_t kHead = 16;
    if (is_data_uri(uri)) {
        std::optional<DataUri> data = decode_data_uri(uri, error);
        if (!data) return false;
        if (data->media_type.rfind("image/", 0) == 0) image.stated_type = data->media_type;
        image.head = data->bytes.substr(0, kHead);
        bin.append(std::move(data->bytes));
        return true;
    }
    std::optional<std::filesystem::path> path = resource_path(doc, uri, error);
    if (!path) return false;
    std::shared_ptr<ByteSource> file = open_file_source(utf8_of(*path), error);
    if (!file) {
        error = "'" + uri + "': " + error;
        return false;
    }
    const uint64_t size = file->size();
    if (!file->read(0, std::min(size, kHead), image.head, error)) {
        error = "'" + uri + "': " + error;
        return false;
    }
    if (std::optional<std::string_view> mapped = file->view(0, size)) {
        bin.append(*mapped, file, file->file_range(0, size));
        return true;
    }
    std::string bytes;
    if (!file->read(0, size, bytes, error)) {
        error = "'" + uri + "': " + error;
        return false;
    }
    bin.append(std::move(bytes));
    return true;
}

// The image object with `view` and `type` where its uri was.
json without_uri(const json& image, uint64_t view, std::string_view type) {
    json out = json::object();
    for (auto it = image.begin(); it != image.end(); ++it) {
        if (it.key() != "uri") {
            out[it.key()] = it.value();
            continue;
        }
        out["bufferView"] = view;
        if (!image.contains("mimeType")) out["mimeType"] = type;
    }
    return out;
}

bool has_uri(const json& image) { return image.is_object() && image.contains("uri"); }

}  // namespace

std::string_view image_type_from_bytes(std::string_view head) {
    if (head.substr(0, 8) == "\x89PNG\r\n\x1a\n") return "image/png";
    if (head.substr(0, 3) == "\xFF\xD8\xFF") return "image/jpeg";
    if (head.substr(0, 4) == "RIFF" && head.substr(8, 4) == "WEBP") return "image/webp";
    if (head.substr(0, 12) == "\xABKTX 20\xBB\r\n\x1a\n") return "image/ktx2";
    return {};
}

std::string_view image_type_from_name(std::string_view name) {
    const size_t dot = name.rfind('.');
    if (dot == std::string_view::npos) return {};
    std::string extension(name.substr(dot + 1));
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension == "png") return "image/png";
    if (extension == "jpg" || extension == "jpeg") return "image/jpeg";
    if (extension == "webp") return "image/webp";
    if (extension == "ktx2") return "image/ktx2";
    return {};
}

bool embed_images(const Document& doc, json& out, HeldBuffer& bin, std::string& error) {
    auto images = doc.json.find("images");
    if (images == doc.json.end() || !images->is_array() || std::none_of(images->begin(), images->end(), has_uri))
        return true;
    json& views = out["bufferViews"];
    if (!views.is_array()) views = json::array();
    json embedded = json::array();
    for (size_t i = 0; i < images->size(); ++i) {
        const json& image = (*images)[i];
        if (!has_uri(image)) {
            embedded.push_back(image);
            continue;
        }
        const std::string where = "images[" + std::to_string(i) + "]";
        if (!image["uri"].is_string()) {
            error = where + ".uri: not a string";
            return false;
        }
        const std::string& uri = image["uri"].get_ref<const std::string&>();
        bin.pad_to(4);
        const uint64_t offset = bin.size();
        ImageBytes bytes;
        if (!append_image(doc, uri, bin, bytes, error)) {
            error = where + ": " + error;
            return false;
        }
        std::string_view type = bytes.stated_type;
        if (type.empty()) type = image_type_from_bytes(bytes.head);
        if (type.empty() && !is_data_uri(uri)) type = image_type_from_name(percent_decode(uri).value_or(uri));
        if (type.empty() && !image.contains("mimeType")) {
            error = where + ": " + (is_data_uri(uri) ? std::string("its data URI") : "'" + uri + "'") +
                    ": neither its bytes nor its name say PNG, JPEG, WebP or KTX2; give the image a mimeType";
            return false;
        }
        json view = json::object();
        view["buffer"] = 0;
        view["byteOffset"] = offset;
        view["byteLength"] = bin.size() - offset;
        views.push_back(std::move(view));
        embedded.push_back(without_uri(image, views.size() - 1, type));
    }
    out["images"] = std::move(embedded);
    return true;
}

}  // namespace shrt
