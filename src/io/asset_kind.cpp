#include "io/asset_kind.hpp"

#include <cctype>
#include <filesystem>
#include <string>

namespace shrt {

AssetKind kind_from_extension(std::string_view path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".gltf") return AssetKind::gltf;
    if (ext == ".glb") return AssetKind::glb;
    if (ext == ".obj") return AssetKind::obj;
    return AssetKind::unknown;
}

}  // namespace shrt
