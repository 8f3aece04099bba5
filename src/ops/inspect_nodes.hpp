// Every node's transform in a glTF document: local, and world on request.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gltf/node_graph.hpp"
#include "gltf/node_table.hpp"
#include "gltf/node_transform.hpp"
#include "report/transform_report.hpp"

namespace shrt {

struct NodeEntry {
    int index = 0;
    std::optional<std::string_view> name;  // into the result's table
    int parent = -1;
    TransformSource source = TransformSource::none;
    bool matrix_and_trs = false;
    TransformReport local;
    bool has_world = false;  // with --world, for nodes not in a cycle
    TransformReport world;
};

struct NodeSummary {
    size_t nodes = 0, with_matrix = 0, with_shear = 0, mirrored = 0;
    void count(const NodeEntry& e, const Convention& c);
    void add(const NodeSummary& other);  // the counts of another range of nodes
};

struct InspectOptions {
    Convention convention;
    bool world = false;
    std::optional<int> scene;  // only this scene's nodes; else every node, orphans too
};

// The nodes to report, checked. Entries are made as they are written, not kept: a report
// of 100,000 nodes holds no decomposition per node.
class InspectResult {
public:
    InspectResult(NodeTable table, const InspectOptions& options);

    std::vector<std::string> errors;  // node-graph problems and bad members, with JSON paths
    std::vector<int> matrix_and_trs;  // reported nodes with matrix and TRS, for a warning each

    size_t size() const { return reported_.size(); }
    // The k-th node reported (in node order), decomposed now into `out`, whose lists are
    // reused.
    void entry(size_t k, NodeEntry& out) const;

private:
    NodeTable table_;
    Convention convention_;
    NodeGraph graph_;
    std::vector<int> reported_;
    std::vector<std::optional<mat4>> world_;  // with --world
};

// Fails (nullopt, `error`) only for a --scene that does not exist.
std::optional<InspectResult> inspect_nodes(NodeTable table, const InspectOptions& options, std::string& error);

}  // namespace shrt
