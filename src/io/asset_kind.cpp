#include "io/asset_kind.hpp"

#include <cctype>
#include <filesystem>
#include <string>

#include "io/file_path.hpp"
namespace shrt {

AssetKind kind_from_extension(std::string_view path) {
    std::string ext = utf8_of(path_from_utf8(path).extension());
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".gltf") return AssetKind::gltf;
    if (ext == ".glb") return AssetKind::glb;
    if (ext == ".obj") return AssetKind::obj;
    return AssetKind::unknown;
}

std::string_view utf16_byte_order_mark(std::string_view bytes) {
    if (bytes.substr(0, 2) == "\xFF\xFE") return "FF FE";
    if (bytes.substr(0, 2) == "\xFE\xFF") return "FE FF";
    return {};
}

}  // namespace shrt
