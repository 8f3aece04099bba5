// Meshes of KHR_draco_mesh_compression decoded with Draco (1.5): bytes in, the points'
// attributes and the faces' corners out as glTF stores them. Nothing here knows glTF's
// JSON; the caller says which attribute an accessor is and how it is stored.
// https://github.com/KhronosGroup/glTF/tree/main/extensions/2.0/Khronos/KHR_draco_mesh_compression
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace draco {
class Mesh;
}

namespace shrt {

class DracoMesh {
public:
    // Errors say why Draco refused the bytes (corrupt, truncated, a point cloud).
    static std::optional<DracoMesh> decode(std::string_view bytes, std::string& error);
    DracoMesh(DracoMesh&&) noexcept;
    DracoMesh& operator=(DracoMesh&&) noexcept;
    ~DracoMesh();

    size_t point_count() const;
    size_t corner_count() const;  // 3 a face

    // The attribute of Draco id `id`, point by point, as `components` components of glTF
    // componentType `component_type` (5120 … 5126), packed without gaps; nullopt with
    // `error` when there is no such attribute or it cannot be given so.
    std::optional<std::string> attribute(uint32_t id, int component_type, int components, std::string& error) const;
    // The faces' corners as point indices of `component_type` (5121, 5123 or 5125);
    // nullopt with `error` when a point index does not fit it.
    std::optional<std::string> indices(int component_type, std::string& error) const;

private:
    explicit DracoMesh(std::unique_ptr<draco::Mesh> mesh);
    std::unique_ptr<draco::Mesh> mesh_;
};

}  // namespace shrt
