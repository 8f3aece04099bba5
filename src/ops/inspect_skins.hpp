// Each skin's joints at the rest pose (glTF 2.0 §3.7.3): its inverse bind matrices (the
// identity for each when a skin has none), and how far each joint's jointWorld ·
// inverseBind is from that of the skin's first joint.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gltf/document.hpp"
#include "gltf/node_graph.hpp"
#include "gltf/node_table.hpp"
#include "math/types.hpp"

namespace shrt {

struct SkinJoint {
    int joint = 0;  // its index in the skin's joints
    int node = 0;
    std::optional<std::string> name;  // the node's, when a string
    mat4 world{1.0};                  // the node's world matrix from the file's transforms
    mat4 inverse_bind{1.0};
    // max |(world · inverse_bind)_ij − (world₀ · inverse_bind₀)_ij| over the upper three
    // rows (12 entries), joint 0 being the skin's reference: 0 for it.
    double bind_pose_error = 0.0;
};

struct Skin {
    int index = 0;
    std::optional<std::string> name;
    std::optional<int> skeleton;
    std::optional<int> inverse_binds;  // the accessor, when there is one
    std::vector<SkinJoint> joints;
};

// Why a skin is left out: "skins[0].inverseBindMatrices: ..." in `message`, and whether
// it is a joint or the skin itself, the accessor of its inverse bind matrices that cannot
// be used, or a matrix of it that holds NaN or infinity.
struct SkinError {
    enum class Kind { skin, accessor, non_finite };
    int skin = 0;
    Kind kind = Kind::skin;
    std::string message;
};

struct SkinRead {
    std::vector<Skin> skins;  // those that could be read, in order
    std::vector<SkinError> errors;
};

// The skins of `doc`, with the nodes of `nodes` and the world matrices the graph of
// `nodes` gives them (gltf/node_queries world_matrices).
SkinRead read_skins(const Document& doc, const NodeTable& nodes, const NodeGraph& graph,
                    const std::vector<std::optional<mat4>>& world);
// The same, with the graph and world matrices made here.
SkinRead read_skins(const Document& doc, const NodeTable& nodes);

// A glTF file's skins for inspect --skins, read as lint reads a file (ops/lint_input);
// nullopt with `error` for a file that cannot be loaded. `format` is set once it is.
std::optional<SkinRead> inspect_skins(std::shared_ptr<ByteSource> source, std::string name,
                                      std::filesystem::path base_dir, const LoadOptions& load, unsigned threads,
                                      std::optional<ContainerFormat>& format, std::string& error);

}  // namespace shrt
