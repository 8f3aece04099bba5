// What inspect and rewrite keep of each node while the file is scanned, in place of its
// record: its links for the graph, where it is in the text (to read it again as it is
// written), whether its transform members can be read and which it has, and for inspect
// --world its local matrix. Some 33 bytes a node (169 with --world), where a record is
// 352: inspect of 100,000 nodes then holds little more than the text.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gltf/node_graph.hpp"
#include "gltf/node_selector.hpp"
#include "gltf/scan_node_table.hpp"
#include "math/types.hpp"

namespace shrt {

class NodeOutline final : public NodeVisitor {
public:
    // none: not an object; neither: an object without matrix or TRS members.
    enum class Transform : uint8_t { none, unreadable, neither, matrix, trs, matrix_and_trs };

    // `selector`: --nodes, whose matches `matched` records (its names are not kept).
    explicit NodeOutline(bool world, const NodeSelector* selector = nullptr) : world_(world), selector_(selector) {}

    void visit(const NodeRecord& record, TextSpan text) override;
    void restart() override;
    std::unique_ptr<NodeVisitor> part() const override;
    void append(NodeVisitor& part, uint32_t items) override;

    size_t size() const { return links.size(); }

    std::vector<NodeLinks> links;
    std::vector<TextSpan> spans;
    std::vector<Transform> transform;
    std::vector<std::pair<size_t, std::string>> errors;  // node, what read_node_transform said
    std::vector<std::optional<mat4>> local;              // with --world, for readable nodes
    std::vector<bool> matched;                           // with a selector: the nodes it names

private:
    bool world_;
    const NodeSelector* selector_;
};

}  // namespace shrt
