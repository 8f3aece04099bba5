#include "gltf/input_kind.hpp"

#include <algorithm>
#include <string>

#include "gltf/document.hpp"
#include "io/asset_kind.hpp"

namespace shrt {

bool is_obj_input(std::string_view path, const ByteSource& source) {
    AssetKind kind = kind_from_extension(path);
    if (kind != AssetKind::unknown) return kind == AssetKind::obj;
    std::string head, error;
    source.read(0, std::min<uint64_t>(source.size(), 4096), head, error);
    return kind_from_bytes(head) == AssetKind::obj;
}

}  // namespace shrt
