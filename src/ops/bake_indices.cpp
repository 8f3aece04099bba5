// Index lists: a planned list's faces reversed (or copied as they are, for a Draco
// primitive made plain), read a few thousand indices at a time.
#include "ops/bake_indices.hpp"

#include <algorithm>
#include <numeric>

#include "gltf/accessor_encode.hpp"
#include "math/triangle_winding.hpp"
#include "ops/bake_accessors.hpp"

namespace shrt::bake {

bool read_indices(BufferCache& buffers, const AccessorLayout* layout, size_t count, std::vector<uint32_t>& order,
                  std::string& error) {
    if (!layout) {
        order.resize(count);
        std::iota(order.begin(), order.end(), 0u);
        return true;
    }
    order.reserve(count);  // checked to fit its view
    std::vector<double> chunk;
    for (size_t first = 0; first < count; first += 4096) {
        const size_t n = std::min<size_t>(4096, count - first);
        if (!read_accessor_range(buffers, *layout, first, n, chunk, error)) return false;
        order.insert(order.end(), chunk.begin(), chunk.end());
    }
    return true;
}

void Baker::make_indices(Made& m) {
    std::vector<uint32_t> order;
    if (m.indexed) {
        const std::optional<AccessorLayout> layout = accessor_layout(doc_, buffers_, m.source, m.error);
        if (!layout) return;
        // A sparse index list (rare) is read whole, which checks its sparse members first.
        std::optional<AccessorData> sparse;
        if (layout->sparse && !(sparse = read(m.source, m))) return;
        if (layout->components != 1) {
            m.error = m.where.text() + ".indices: " + accessor_label(m.source) + " is not SCALAR";
            return;
        }
        if (!is_index_layout(*layout)) {
            m.error = m.where.text() + ".indices: " + accessor_label(m.source) +
                      " is not of unsigned integers (componentType 5121, 5123 or 5125, not normalized)";
            return;
        }
        m.type = layout->component_type;
        if (sparse)
            order.assign(sparse->values.begin(), sparse->values.end());
        else if (!read_indices(buffers_, &*layout, layout->count, order, m.error))
            return;
    } else {
        read_indices(buffers_, nullptr, m.count, order, m.error);
        m.type = generated_index_type(m.count);
    }
    const std::vector<uint32_t> faces = m.reverse ? reversed_triangle_list(m.mode, std::move(order)) : std::move(order);
    m.bytes = encode_indices(faces, m.type);
    m.elements = faces.size();
}

}  // namespace shrt::bake
