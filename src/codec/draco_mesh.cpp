#include "codec/draco_mesh.hpp"

#include <cstring>
#include <limits>

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

namespace shrt {
namespace {

// Every point's value converted to T by Draco's own rules (a normalized integer
// attribute read as float is divided by its type's maximum), written packed into `out`.
template <typename T>
bool convert_points(const draco::PointAttribute& attribute, size_t points, int components, std::string& out) {
    out.assign(points * static_cast<size_t>(components) * sizeof(T), '\0');
    T value[16];
    for (size_t i = 0; i < points; ++i) {
        const draco::AttributeValueIndex at = attribute.mapped_index(draco::PointIndex(static_cast<uint32_t>(i)));
        if (!attribute.ConvertValue<T>(at, static_cast<int8_t>(components), value)) return false;
        std::memcpy(out.data() + i * components * sizeof(T), value, components * sizeof(T));
    }
    return true;
}

template <typename T>
bool write_corners(const draco::Mesh& mesh, std::string& out) {
    const size_t faces = mesh.num_faces();
    out.assign(faces * 3 * sizeof(T), '\0');
    for (size_t f = 0; f < faces; ++f) {
        const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(static_cast<uint32_t>(f)));
        for (int k = 0; k < 3; ++k) {
            const uint32_t point = face[k].value();
            // Not checked against the points: a mesh of no attributes has none (its
            // primitive's POSITION lies outside it), and the accessors say how many there are.
            if (point > std::numeric_limits<T>::max()) return false;
            const T v = static_cast<T>(point);
            std::memcpy(out.data() + (f * 3 + static_cast<size_t>(k)) * sizeof(T), &v, sizeof(T));
        }
    }
    return true;
}

}  // namespace

DracoMesh::DracoMesh(std::unique_ptr<draco::Mesh> mesh) : mesh_(std::move(mesh)) {}
DracoMesh::DracoMesh(DracoMesh&&) noexcept = default;
DracoMesh& DracoMesh::operator=(DracoMesh&&) noexcept = default;
DracoMesh::~DracoMesh() = default;

std::optional<DracoMesh> DracoMesh::decode(std::string_view bytes, std::string& error) {
    draco::DecoderBuffer buffer;
    buffer.Init(bytes.data(), bytes.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) {
        error = "Draco: " + decoded.status().error_msg_string();
        return std::nullopt;
    }
    std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (!mesh) {
        error = "Draco: not a mesh";
        return std::nullopt;
    }
    return DracoMesh(std::move(mesh));
}

size_t DracoMesh::point_count() const { return mesh_->num_points(); }
size_t DracoMesh::corner_count() const { return static_cast<size_t>(mesh_->num_faces()) * 3; }

std::optional<std::string> DracoMesh::attribute(uint32_t id, int component_type, int components,
                                                std::string& error) const {
    const draco::PointAttribute* attribute = mesh_->GetAttributeByUniqueId(id);
    if (!attribute) {
        error = "Draco: no attribute of id " + std::to_string(id);
        return std::nullopt;
    }
    if (components < 1 || components > 16 || attribute->num_components() != components) {
        error = "Draco: attribute " + std::to_string(id) + " has " + std::to_string(attribute->num_components()) +
                " components, its accessor " + std::to_string(components);
        return std::nullopt;
    }
    std::string out;
    const size_t points = point_count();
    bool ok = false;
    switch (component_type) {
        case 5120: ok = convert_points<int8_t>(*attribute, points, components, out); break;
        case 5121: ok = convert_points<uint8_t>(*attribute, points, components, out); break;
        case 5122: ok = convert_points<int16_t>(*attribute, points, components, out); break;
        case 5123: ok = convert_points<uint16_t>(*attribute, points, components, out); break;
        case 5125: ok = convert_points<uint32_t>(*attribute, points, components, out); break;
        case 5126: ok = convert_points<float>(*attribute, points, components, out); break;
        default: break;
    }
    if (!ok) {
        error = "Draco: attribute " + std::to_string(id) + " cannot be read as component type " +
                std::to_string(component_type);
        return std::nullopt;
    }
    return out;
}

std::optional<std::string> DracoMesh::indices(int component_type, std::string& error) const {
    std::string out;
    bool ok = false;
    switch (component_type) {
        case 5121: ok = write_corners<uint8_t>(*mesh_, out); break;
        case 5123: ok = write_corners<uint16_t>(*mesh_, out); break;
        case 5125: ok = write_corners<uint32_t>(*mesh_, out); break;
        default: break;
    }
    if (!ok) {
        error = "Draco: the faces' point indices do not fit component type " + std::to_string(component_type);
        return std::nullopt;
    }
    return out;
}

}  // namespace shrt
