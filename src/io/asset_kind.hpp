// What a file name says a file is, by its extension in any case: the one place that
// knows .gltf, .glb and .obj.
#pragma once

#include <string_view>

namespace shrt {

enum class AssetKind { gltf, glb, obj, unknown };

AssetKind kind_from_extension(std::string_view path);

// "FF FE" or "FE FF" when the bytes start with a UTF-16 (or UTF-32 LE) byte-order mark, else
// empty: text that glTF JSON and OBJ readers must refuse rather than misread.
std::string_view utf16_byte_order_mark(std::string_view bytes);

}  // namespace shrt
