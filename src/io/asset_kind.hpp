// What a file name says a file is, by its extension in any case: the one place that
// knows .gltf, .glb and .obj.
#pragma once

#include <string_view>

namespace shrt {

enum class AssetKind { gltf, glb, obj, unknown };

AssetKind kind_from_extension(std::string_view path);

}  // namespace shrt
