// shrt bake: node transforms written into the vertex data of what the nodes draw, nodes
// left with identity (ops/bake_plan.hpp says which can be, and why others keep theirs).
// POSITION by M, NORMAL by the normal matrix, TANGENT by A with w·sign(det A), morph
// targets by the linear part (CONVENTIONS §5); faces reversed under a negative
// determinant. A mesh drawn under different transforms is duplicated; users under equal
// ones keep sharing it. The binary data is rewritten into one buffer without the
// accessors and bufferViews the bake left unreferenced.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gltf/document.hpp"
#include "gltf/node_selector.hpp"
#include "gltf/node_table.hpp"
#include "math/types.hpp"
#include "ops/bake_keep.hpp"

namespace shrt {

// What the bake changes in a node: its mesh (a copy of the one it drew) and its transform
// members (removed, replaced by a matrix, or by a translation and rotation under --keep).
struct NodeChange {
    size_t node = 0;
    std::optional<size_t> mesh;
    enum class Transform : uint8_t { same, cleared, matrix, trs } transform = Transform::same;
    size_t value = 0;  // the new transform's index in NodeChanges::matrices or ::trs
};
struct NodeChanges {
    std::vector<NodeChange> nodes;  // in node order
    std::vector<mat4> matrices;
    std::vector<KeptTrs> trs;
};

struct BakeOptions {
    std::optional<int> scene;  // one scene; else `all_scenes` or `nodes`, else the default scene (or all)
    bool all_scenes = false;
    std::optional<NodeSelector> nodes;  // only these subtrees of the baked scenes (--nodes)
    BakeKeep keep = BakeKeep::none;     // what the cleared nodes keep (--keep)
    unsigned jobs = 0;  // threads making the new accessors (0: one per core); the output
                        // is the same for every count
    bool whole_accessors = false;  // read every accessor whole rather than float ones a
                                   // range at a time: the same output, slower (the
                                   // reference the tests hold the ranged path to)
    // Large float data without min/max is made while the output is written: the new
    // buffer holds it as late pieces (io/late_bytes.hpp), which only a writer of files
    // through a temporary may take, and finish_later() completes the result.
    bool make_later = false;
    // For a bake with a node table: called once what changes in the nodes is known,
    // before the vertex data is made, so that the caller may write the nodes meanwhile
    // (the changes stay as they are until the bake returns). The bake may still fail.
    std::function<void(const NodeChanges&)> node_changes_known;
};

class BakeLater;

struct KeptTransform {
    int node = 0;
    std::string label;                 // node 3 "Camera"
    std::vector<std::string> reasons;  // "camera", "animated", ...
};

struct BakeResult {
    bool ok = true;
    bool nothing_selected = false;      // --nodes matched no node (a usage error)
    std::vector<std::string> errors;    // with JSON paths; nothing is to be written then
    std::vector<std::string> warnings;  // promoted accessors, zero-length normals, kept data
    std::vector<std::string> notes;     // compressed primitives decoded (after the kept transforms')
    std::vector<KeptTransform> kept;
    std::vector<int> scenes;            // baked
    size_t nodes_cleared = 0;           // nodes that had a transform and now have none
    size_t nodes_reduced = 0;           // --keep: nodes now left with their translation (and rotation)
    size_t meshes_baked = 0;            // meshes (originals and copies) whose data changed
    size_t meshes_added = 0;            // copies for meshes drawn under different transforms
    size_t primitives_reversed = 0;     // winding reversed (negative determinant)
    size_t accessors_promoted = 0;      // integer data that no longer fit, written as float
    size_t primitives_decompressed = 0; // of the input's, their data decoded (Draco, meshopt)
    std::shared_ptr<BakeLater> later;   // data still being made (BakeOptions::make_later)
};

BakeResult bake_transforms(Document& doc, const BakeOptions& options);

// Once the output is written, or given up: waits for the data made later. Its warnings
// join the result where they would have been; a failure of it (the first in plan order)
// leaves the result as a failure to make it with the rest would have: not ok, that error,
// the warnings before it. Nothing to do without data made later.
void finish_later(BakeResult& r);

// The same for a document whose nodes are read from `table` (node_table_from_json or
// scan_node_table) and written by the caller: doc.json's "nodes", if any, is neither read
// nor changed, and what must change in each node goes to `changes`.
BakeResult bake_transforms(Document& doc, const NodeTable& table, const BakeOptions& options, NodeChanges& changes);

}  // namespace shrt
