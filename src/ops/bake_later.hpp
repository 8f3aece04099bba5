// A bake's data made later: large normals, tangents and triangle lists, whose sizes are
// known once planned, made on threads of their own while the output is written.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gltf/accessor.hpp"
#include "math/vertex_transform.hpp"
#include "ops/bake_roles.hpp"
#include "ops/bake_transforms.hpp"
#include "ops/made_later.hpp"

namespace shrt {

// Data made later, and what the result was when the bake began to write accessors into
// the document, with its counts where each piece of it was written: what a failure of the
// piece makes of the result.
class BakeLater {
public:
    std::shared_ptr<MadeLater> made;
    BakeResult before;
    struct Mark {
        size_t warnings, promoted;
    };
    std::vector<Mark> marks;  // of each piece
};

namespace bake {

// A planned accessor held by value, for data made later: the Baker is gone by then.
struct LaterJob {
    AccessorLayout layout;
    std::optional<AccessorLayout> base;
    VertexTransform transform;
    Role role;
    size_t accessor;
    std::string where;
    // Or a triangle list reversed: `count` indices of `type`, read with `layout` when
    // `indexed`.
    bool indices = false, indexed = false;
    size_t count = 0;
    int type = 5126;
    uint64_t size = 0;  // of the bytes made
};

// Data of this many bytes or more may be made later: below it, handing a piece
// between threads and writing it with a system call of its own cost more than its making.
constexpr uint64_t kLaterAtLeast = 64 << 10;

}  // namespace bake
}  // namespace shrt
