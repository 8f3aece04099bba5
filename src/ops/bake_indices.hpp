// Index lists as a bake reads them: which accessors may hold indices, the type of a list
// made for a primitive that had none, and the indices read without holding them as doubles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gltf/accessor.hpp"

namespace shrt::bake {

// glTF §3.7.2.1: unsigned byte, short or int, not normalized (a float or signed index
// would not even convert to an index).
inline bool is_index_layout(const AccessorLayout& layout) {
    const int t = layout.component_type;
    return (t == 5121 || t == 5123 || t == 5125) && !layout.normalized;
}

// 65535 is the primitive restart value of 16-bit indices.
inline int generated_index_type(size_t count) { return count < 65535 ? 5123 : 5125; }

// The indices of a list that is not sparse, a few thousand at a time so that none is
// held as doubles; 0 … count - 1 for none (`layout` null).
bool read_indices(BufferCache& buffers, const AccessorLayout* layout, size_t count, std::vector<uint32_t>& order,
                  std::string& error);

}  // namespace shrt::bake
