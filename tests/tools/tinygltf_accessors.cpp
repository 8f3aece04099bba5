#include "tools/tinygltf_accessors.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>

namespace shrt::tinygltf_check {
namespace {

// The shape of one element: rows × columns components (columns 1 for scalars and vectors).
struct ElementShape {
    int rows = 0, columns = 0;
    int components() const { return rows * columns; }
};

std::optional<ElementShape> shape_of(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return ElementShape{1, 1};
        case TINYGLTF_TYPE_VEC2: return ElementShape{2, 1};
        case TINYGLTF_TYPE_VEC3: return ElementShape{3, 1};
        case TINYGLTF_TYPE_VEC4: return ElementShape{4, 1};
        case TINYGLTF_TYPE_MAT2: return ElementShape{2, 2};
        case TINYGLTF_TYPE_MAT3: return ElementShape{3, 3};
        case TINYGLTF_TYPE_MAT4: return ElementShape{4, 4};
        default: return std::nullopt;
    }
}

int bytes_of(int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT (5124) is not a glTF 2.0 accessor type
    }
}

// Where component (row, column) of an element lies from its start: each column of a matrix
// starts on a 4-byte boundary (§3.6.2.4; only MAT2 and MAT3 of 1- or 2-byte components
// have padding).
struct ElementLayout {
    ElementShape shape;
    int component_bytes = 0;
    uint64_t column_bytes = 0;  // padded
    uint64_t size() const { return column_bytes * static_cast<uint64_t>(shape.columns); }
    uint64_t offset(int component) const {
        const int column = component / shape.rows, row = component % shape.rows;
        return static_cast<uint64_t>(column) * column_bytes + static_cast<uint64_t>(row * component_bytes);
    }
};

std::optional<ElementLayout> layout_of(const tinygltf::Accessor& a, std::string& error) {
    std::optional<ElementShape> shape = shape_of(a.type);
    const int bytes = bytes_of(a.componentType);
    if (!shape || bytes == 0) {
        error = "type " + std::to_string(a.type) + " / componentType " + std::to_string(a.componentType) +
                " is not a glTF accessor layout";
        return std::nullopt;
    }
    ElementLayout l{*shape, bytes, static_cast<uint64_t>(shape->rows * bytes)};
    if (shape->columns > 1) l.column_bytes = (l.column_bytes + 3) / 4 * 4;
    return l;
}

// Little-endian, assembled byte by byte.
uint32_t little_endian(const unsigned char* p, int bytes) {
    uint32_t v = 0;
    for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
    return v;
}

// §3.11: a normalized signed integer c of n bits is max(c / (2^(n−1) − 1), −1), an unsigned
// one c / (2^n − 1). 32-bit integers and floats are never normalized.
double component_value(const unsigned char* p, int component_type, bool normalized) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double c = static_cast<int8_t>(p[0]);
            return normalized ? std::max(c / 127.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const double c = p[0];
            return normalized ? c / 255.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const double c = static_cast<int16_t>(little_endian(p, 2));
            return normalized ? std::max(c / 32767.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const double c = little_endian(p, 2);
            return normalized ? c / 65535.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return little_endian(p, 4);
        default: return std::bit_cast<float>(little_endian(p, 4));
    }
}

// Bytes [first, first + length) of bufferViews[view], checked against it and its buffer.
const unsigned char* view_bytes(const tinygltf::Model& model, int view, uint64_t first, uint64_t length,
                                std::string& error) {
    if (view < 0 || static_cast<size_t>(view) >= model.bufferViews.size()) {
        error = "bufferView " + std::to_string(view) + " does not exist";
        return nullptr;
    }
    const tinygltf::BufferView& v = model.bufferViews[static_cast<size_t>(view)];
    if (v.buffer < 0 || static_cast<size_t>(v.buffer) >= model.buffers.size()) {
        error = "bufferViews[" + std::to_string(view) + "].buffer does not exist";
        return nullptr;
    }
    const std::vector<unsigned char>& data = model.buffers[static_cast<size_t>(v.buffer)].data;
    if (first > v.byteLength || length > v.byteLength - first || v.byteOffset > data.size() ||
        v.byteLength > data.size() - v.byteOffset) {
        error = "bytes " + std::to_string(first) + " + " + std::to_string(length) + " do not fit bufferViews[" +
                std::to_string(view) + "] in its buffer";
        return nullptr;
    }
    return data.data() + v.byteOffset + first;
}

// Elements [0, count) of `layout`, `stride` bytes apart from `p`, into rows of `out`
// (`targets[i]` names the row of element i when given).
void decode_elements(const unsigned char* p, uint64_t count, uint64_t stride, const ElementLayout& layout,
                     const tinygltf::Accessor& a, const std::vector<uint64_t>* targets, std::vector<double>& out) {
    const int n = layout.shape.components();
    for (uint64_t i = 0; i < count; ++i) {
        const uint64_t row = targets ? (*targets)[i] : i;
        for (int c = 0; c < n; ++c)
            out[row * static_cast<uint64_t>(n) + static_cast<uint64_t>(c)] =
                component_value(p + i * stride + layout.offset(c), a.componentType, a.normalized);
    }
}

// Replaces the sparse elements of `out` by their values (glTF 2.0 §3.6.2.3).
bool apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a, const ElementLayout& layout,
                  std::vector<double>& out, std::string& error) {
    const auto& s = a.sparse;
    if (s.count < 0 || static_cast<uint64_t>(s.count) > a.count) {
        error = "sparse.count " + std::to_string(s.count) + " exceeds count " + std::to_string(a.count);
        return false;
    }
    const uint64_t n = static_cast<uint64_t>(s.count);
    const int index_type = s.indices.componentType;
    const int index_bytes = bytes_of(index_type);
    if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        error = "sparse.indices.componentType " + std::to_string(s.indices.componentType) + " is not unsigned";
        return false;
    }
    const unsigned char* indices = view_bytes(model, s.indices.bufferView, static_cast<uint64_t>(s.indices.byteOffset),
                                              n * static_cast<uint64_t>(index_bytes), error);
    const unsigned char* values =
        indices ? view_bytes(model, s.values.bufferView, static_cast<uint64_t>(s.values.byteOffset), n * layout.size(), error)
                : nullptr;
    if (!values) {
        error = "sparse: " + error;
        return false;
    }
    std::vector<uint64_t> targets(n);
    for (uint64_t i = 0; i < n; ++i) {
        targets[i] = little_endian(indices + i * static_cast<uint64_t>(index_bytes), index_bytes);
        if (targets[i] >= a.count) {
            error = "sparse index " + std::to_string(targets[i]) + " is past count " + std::to_string(a.count);
            return false;
        }
    }
    decode_elements(values, n, layout.size(), layout, a, &targets, out);
    return true;
}

bool has_extension(const tinygltf::ExtensionMap& extensions, const char* name) { return extensions.count(name) > 0; }

bool view_is_meshopt(const tinygltf::Model& model, int view) {
    return view >= 0 && static_cast<size_t>(view) < model.bufferViews.size() &&
           has_extension(model.bufferViews[static_cast<size_t>(view)].extensions, "EXT_meshopt_compression");
}

}  // namespace

std::string compressed_reason(const tinygltf::Model& model, size_t index) {
    const tinygltf::Accessor& a = model.accessors[index];
    if (view_is_meshopt(model, a.bufferView) ||
        (a.sparse.isSparse && (view_is_meshopt(model, a.sparse.indices.bufferView) ||
                               view_is_meshopt(model, a.sparse.values.bufferView))))
        return "EXT_meshopt_compression";
    for (const tinygltf::Mesh& mesh : model.meshes)
        for (const tinygltf::Primitive& p : mesh.primitives) {
            if (!has_extension(p.extensions, "KHR_draco_mesh_compression")) continue;
            if (p.indices == static_cast<int>(index)) return "KHR_draco_mesh_compression";
            for (const auto& [name, accessor] : p.attributes)
                if (accessor == static_cast<int>(index)) return "KHR_draco_mesh_compression";
        }
    return "";
}

std::optional<std::vector<double>> decode_accessor(const tinygltf::Model& model, size_t index, std::string& error) {
    const tinygltf::Accessor& a = model.accessors[index];
    std::optional<ElementLayout> layout = layout_of(a, error);
    if (!layout) return std::nullopt;
    // Without a bufferView every element is zero before the sparse ones (§3.6.2.3).
    std::vector<double> out(a.count * static_cast<uint64_t>(layout->shape.components()), 0.0);
    if (a.bufferView >= 0 && a.count > 0) {
        if (static_cast<size_t>(a.bufferView) >= model.bufferViews.size()) {
            error = "bufferView " + std::to_string(a.bufferView) + " does not exist";
            return std::nullopt;
        }
        const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(a.bufferView)];
        const uint64_t stride = view.byteStride != 0 ? view.byteStride : layout->size();
        const unsigned char* p = view_bytes(model, a.bufferView, a.byteOffset, (a.count - 1) * stride + layout->size(), error);
        if (!p) return std::nullopt;
        decode_elements(p, a.count, stride, *layout, a, nullptr, out);
    }
    if (a.sparse.isSparse && !apply_sparse(model, a, *layout, out, error)) return std::nullopt;
    return out;
}

}  // namespace shrt::tinygltf_check
