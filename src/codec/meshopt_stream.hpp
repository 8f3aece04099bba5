// Streams of EXT_meshopt_compression decoded with meshoptimizer (its 0.18 decoders:
// vertex codec version 0, index codec version 1, the three filters). Bytes in, bytes out:
// nothing here knows glTF's JSON.
// https://github.com/KhronosGroup/glTF/tree/main/extensions/2.0/Vendor/EXT_meshopt_compression
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace shrt {

enum class MeshoptMode { attributes, triangles, indices };
enum class MeshoptFilter { none, octahedral, quaternion, exponential };

// The names the extension spells ("ATTRIBUTES", "OCTAHEDRAL", ...); nullopt for others.
std::optional<MeshoptMode> meshopt_mode(std::string_view name);
std::optional<MeshoptFilter> meshopt_filter(std::string_view name);

// `count` elements of `stride` bytes decoded from `encoded`, the filter undone. Errors say
// what does not fit the extension's rules (a stride the mode forbids, a filter on indices)
// or that the stream is corrupt or truncated; nothing is read past `encoded`.
std::optional<std::string> decode_meshopt(std::string_view encoded, size_t count, size_t stride, MeshoptMode mode,
                                          MeshoptFilter filter, std::string& error);

}  // namespace shrt
