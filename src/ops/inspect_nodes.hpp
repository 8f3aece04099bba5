// Every node's transform in a glTF document: local, and world on request.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gltf/document.hpp"
#include "gltf/node_transform.hpp"
#include "report/transform_report.hpp"

namespace shrt {

struct NodeEntry {
    int index = 0;
    std::optional<std::string> name;
    int parent = -1;
    TransformSource source = TransformSource::none;
    bool matrix_and_trs = false;
    TransformReport local;
    std::optional<TransformReport> world;  // with --world, for nodes not in a cycle
};

struct NodeSummary {
    size_t nodes = 0, with_matrix = 0, with_shear = 0, mirrored = 0;
};

struct InspectResult {
    std::vector<NodeEntry> nodes;
    std::vector<std::string> errors;  // node-graph problems and bad members, with JSON paths
    NodeSummary summary;
};

struct InspectOptions {
    Convention convention;
    bool world = false;
    std::optional<int> scene;  // only this scene's nodes; else every node, orphans too
};

// Fails (nullopt, `error`) only for a --scene that does not exist.
std::optional<InspectResult> inspect_nodes(const Document& doc, const InspectOptions& options, std::string& error);

}  // namespace shrt
