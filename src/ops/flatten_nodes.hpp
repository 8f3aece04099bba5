// shrt flatten: every node that draws or carries something (a mesh, a camera, a light or
// any other node extension) becomes a root of its scenes, with its world transform written
// exactly: TRS where it has no shear, and a sheared one as --shear says (split into two TRS
// nodes as rewrite splits it, the default; kept as a matrix, which glTF does not allow for a
// node (glTF-Validator's NODE_MATRIX_NON_TRS); its shear and scale baked into the mesh; or
// refused). Every world matrix stays as it was, so the file draws what it drew.
// Nodes that must stay where they are keep their parent, with a note: animated nodes and
// those below them (the animation moves them with their parent), skin joints, skinned
// mesh nodes (glTF places skinned vertices by the joints), and non-affine world
// transforms. Nodes left with nothing stay where they are (no index moves) unless
// --prune (ops/prune_nodes.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gltf/document.hpp"
#include "gltf/node_selector.hpp"
#include "math/transform_record.hpp"

namespace shrt {

enum class FlattenShear { keep, split, bake, error };

struct FlattenOptions {
    FlattenShear shear = FlattenShear::split;
    bool prune = false;
    std::optional<NodeSelector> nodes;  // only these nodes' subtrees; else every node
    Convention convention;              // the reflection policy and shear tolerance of the TRS
    unsigned jobs = 0;                  // threads for --shear bake's vertex data
};

struct StayingNode {
    int node = 0;
    std::string label;                 // nodes[3] "Hand"
    std::vector<std::string> reasons;  // "animated", "skin joint", ...
};

struct FlattenResult {
    bool ok = true;                     // false: nothing is to be written
    bool nothing_selected = false;      // --nodes matched no node (a usage error)
    std::vector<std::string> errors;    // with JSON paths
    std::vector<std::string> warnings;  // shear kept, data kept, prune not done, ...
    std::vector<std::string> notes;     // --shear bake's kept transforms and decoded data
    std::vector<StayingNode> staying;   // nodes that carry something and keep their parent
    size_t nodes_moved = 0;             // made scene roots
    size_t nodes_split = 0;             // --shear split: each gained a child
    size_t nodes_pruned = 0;            // --prune: removed
    size_t meshes_baked = 0;            // --shear bake: meshes (and copies) whose data changed
};

// `doc` is changed in place (also when the result is not ok: then it is not to be written).
FlattenResult flatten_nodes(Document& doc, const FlattenOptions& options);

}  // namespace shrt
