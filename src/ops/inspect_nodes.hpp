// Every node's transform in a glTF document: local, and world on request.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gltf/load_node_table.hpp"
#include "gltf/node_table.hpp"
#include "gltf/node_transform.hpp"
#include "ops/node_outline.hpp"
#include "math/transform_record.hpp"

namespace shrt {

struct NodeEntry {
    NodeEntry() = default;
    NodeEntry(const NodeEntry&) = delete;  // `name` may view `record`
    NodeEntry& operator=(const NodeEntry&) = delete;

    int index = 0;
    std::optional<std::string_view> name;  // into the result's table, or `record`
    int parent = -1;
    TransformSource source = TransformSource::none;
    bool matrix_and_trs = false;
    TransformReport local;
    bool has_world = false;  // with --world, for nodes not in a cycle
    TransformReport world;
    NodeRecord record;  // the node as read again from the text, when the result has no records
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
// of 100,000 nodes holds no decomposition per node, and, made from a scan's outline, no
// record either (each node is read again from the text as it is written).
class InspectResult {
public:
    InspectResult(NodeTable table, const InspectOptions& options);
    // From what `outline` saw of the text's nodes: `loaded` keeps the text, its table the
    // scenes and the children's entries.
    InspectResult(LoadedNodes loaded, NodeOutline outline, const InspectOptions& options);

    std::vector<std::string> errors;  // node-graph problems and bad members, with JSON paths
    std::vector<int> matrix_and_trs;  // reported nodes with matrix and TRS, for a warning each

    size_t size() const { return reported_.size(); }
    // The k-th node reported (in node order), decomposed now into `out`, whose lists are
    // reused; of its transforms, only the local or the world one when asked (the other is
    // left as it was).
    enum class Transforms { both, local, world };
    void entry(size_t k, NodeEntry& out, Transforms transforms = Transforms::both) const;
    // The entries before the k-th are made and will not be asked for for a while: the text
    // they were read from can be given back (a mapped file's pages, read again from the
    // file if they are). Called in order, from one thread at a time.
    void done_before(size_t k) const;
    // The entries from the k-th are to be made again, in order: done_before() gives their
    // text back again.
    void again_from(size_t k) const;
    // True when the text was a view of a file that has been written to since it was
    // opened: the rows, read from it again, may mix old and new bytes.
    bool source_changed() const { return text_.source && text_.source->changed(); }

private:
    void check(const NodeTable& table, NodeOutline& outline, const InspectOptions& options);
    const NodeRecord& record(int i, NodeRecord& scratch) const;

    Convention convention_;
    std::vector<NodeRecord> records_;  // when made from a table; else read from the text:
    HeldText text_;
    std::vector<TextSpan> spans_;
    mutable size_t released_ = 0;  // text before it given back
    std::vector<int> parent_;
    std::vector<int> reported_;
    std::vector<std::optional<mat4>> world_;  // with --world
};

// Fails (nullopt, `error`) only for a --scene that does not exist.
std::optional<InspectResult> inspect_nodes(NodeTable table, const InspectOptions& options, std::string& error);

// A glTF file's nodes for inspect, scanned as `scan` says (its visitor is the outline's)
// and kept as an outline; nullopt with `error` for a file that cannot be loaded or a
// --scene it lacks. `format` is set once the container is read.
std::optional<InspectResult> inspect_gltf(const std::shared_ptr<const ByteSource>& source, std::string_view name,
                                          const LoadOptions& load, ScanOptions scan, const InspectOptions& options,
                                          std::optional<ContainerFormat>& format, std::string& error);

}  // namespace shrt
