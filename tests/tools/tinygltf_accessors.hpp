// Accessor values decoded from what tinygltf loaded (its buffers' bytes and its parse of the
// JSON), written apart from src/gltf/accessor.cpp so that the two readers check each other:
// components little-endian, normalized integers by glTF 2.0 §3.11, matrix columns aligned to
// 4 bytes (§3.6.2.4), sparse substitution applied here from tinygltf's sparse members.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace shrt::tinygltf_check {

// Why accessors[index] is left out of the comparison, or empty: its bytes are compressed
// (an EXT_meshopt_compression bufferView, a KHR_draco_mesh_compression primitive), so what
// tinygltf holds for it is not its values.
std::string compressed_reason(const tinygltf::Model& model, size_t index);

// accessors[index] as count × components doubles, element by element; nothing, with
// `error` set, when its views or buffers do not hold it.
std::optional<std::vector<double>> decode_accessor(const tinygltf::Model& model, size_t index, std::string& error);

}  // namespace shrt::tinygltf_check
