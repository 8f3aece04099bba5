// Where compressed geometry keeps its data: bufferViews of EXT_meshopt_compression (the
// view's bytes are a stream in another buffer; its own buffer may be a fallback without
// data) and primitives of KHR_draco_mesh_compression (their accessors have no bufferView:
// a Draco mesh in a bufferView of the extension's holds their values). The members are
// read and checked here; the bytes are decoded by codec/ and cached by BufferCache.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "codec/meshopt_stream.hpp"

namespace shrt {

struct MeshoptView {
    size_t buffer = 0;  // where the stream is
    uint64_t offset = 0, length = 0;
    uint64_t stride = 0, count = 0;  // of the decoded elements
    MeshoptMode mode = MeshoptMode::attributes;
    MeshoptFilter filter = MeshoptFilter::none;
};

// The compression extension of a bufferView (EXT_meshopt_compression, or its ratified
// twin KHR_meshopt_compression), or null when it has none.
const nlohmann::ordered_json* meshopt_extension(const nlohmann::ordered_json& view);
nlohmann::ordered_json* meshopt_extension(nlohmann::ordered_json& view);

// The extension's members, checked (`where` names the extension in errors); the view's
// byteLength must be count × byteStride.
std::optional<MeshoptView> read_meshopt_view(const nlohmann::ordered_json& view, const nlohmann::ordered_json& extension,
                                             const std::string& where, std::string& error);

// For each accessor a Draco primitive holds: the bufferView of its Draco mesh and the id
// of its attribute there, or kDracoIndices for the primitive's indices. The first
// primitive naming an accessor decides (a bake's copies of a mesh name the same ones).
struct DracoSource {
    size_t view = 0;
    int64_t attribute = 0;
    size_t mesh = 0, primitive = 0;  // named in messages
};
constexpr int64_t kDracoIndices = -1;
std::unordered_map<size_t, DracoSource> draco_sources(const nlohmann::ordered_json& doc);

// Removes KHR_draco_mesh_compression and the meshopt extensions from extensionsUsed and
// extensionsRequired when no primitive or bufferView has them any more (an operation
// wrote their data plain).
void forget_unused_compression(nlohmann::ordered_json& doc);

}  // namespace shrt
