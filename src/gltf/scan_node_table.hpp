// The node table and asset version straight from glTF JSON text, in one pass that keeps
// only `asset.version`, `scenes[].nodes` and each node's entry of the table (name,
// children, transform members, and what it draws or carries: mesh, skin, camera,
// extensions), and checks but skips everything else.
#pragma once

#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "gltf/document.hpp"
#include "gltf/node_table.hpp"

namespace shrt {

struct ScannedNodes {
    AssetVersion asset;
    NodeTable table;
    size_t nodes_aside = 0;  // of the nodes, how many a second thread read
};

// Where things are in the text scanned, as byte offsets, for rewriting nodes in place.
struct TextSpan {
    size_t begin = 0, end = 0;
    friend bool operator==(const TextSpan&, const TextSpan&) = default;
};

// Takes each element of "nodes" as the scan reads it, for a reader that keeps less than a
// table of records (inspect keeps where each node is, and reads it again as it writes it).
// With one, the table's `nodes` stay empty; its scenes and items are kept.
class NodeVisitor {
public:
    virtual ~NodeVisitor() = default;
    // The next element: its record (children a range of the table's items), and where it
    // is in the text.
    virtual void visit(const NodeRecord& record, TextSpan text) = 0;
    // The array begins again: "nodes" is repeated, and the last is the one read.
    virtual void restart() = 0;
    // A visitor for the part of the array a second thread reads, empty, and the appending
    // of that part's nodes after these once it is read, their children's ranges moved by
    // `items` entries.
    virtual std::unique_ptr<NodeVisitor> part() const = 0;
    virtual void append(NodeVisitor& part, uint32_t items) = 0;
};

struct ScanOptions {
    // Threads the scan may use (a command's -j): two or more read a nodes array on two,
    // when the text from its start on is at least `split_at_least` bytes (the thread costs
    // what some 50 KB of scanning does).
    unsigned threads = 1;
    size_t split_at_least = size_t{1} << 20;
    NodeVisitor* visitor = nullptr;
    // Told, now and then, of text [begin, end) that the scan has read and will not read
    // again (a mapped file's pages can be given back), from either thread.
    std::function<void(size_t begin, size_t end)> done_with = nullptr;
};
struct MemberSpan {
    std::string_view key;  // a view of the text
    TextSpan member;       // the key's opening quote to the value's end
    TextSpan value;
    friend bool operator==(const MemberSpan&, const MemberSpan&) = default;
};
struct NodeSpans {
    std::vector<MemberSpan> top_level;    // the document's members, in order
    // Each element of "nodes"; where a node's members are is read again with the node
    // (scan_node), by what edits it, rather than held for every node.
    std::vector<TextSpan> nodes;
    // False when a key of the top level or of a node repeats or has an escape: the text
    // then says something a tree of it would not keep (only the last of a repeated key),
    // and must not be edited in place.
    bool plain = true;
    friend bool operator==(const NodeSpans&, const NodeSpans&) = default;

    // The top-level member `key`, or null.
    const MemberSpan* top_level_member(std::string_view key) const {
        for (const MemberSpan& m : top_level)
            if (m.key == key) return &m;
        return nullptr;
    }
};

// The same table as node_table_from_json of the parsed text, or nullopt when the text
// must go to the full parser: it is not valid JSON or not an object (the parser says
// what is wrong), or it holds a form this scanner leaves to the parser (an index that is
// not a 64-bit integer, a number out of double range, nesting deeper than 512).
std::optional<ScannedNodes> scan_node_table(std::string_view text, const ScanOptions& options = {});

// The same, recording where the document's members and the nodes are.
std::optional<ScannedNodes> scan_node_table(std::string_view text, NodeSpans& spans, const ScanOptions& options = {});

// One element of "nodes" (`element`, the text of its span) read again as scan_node_table
// read it, into `out`, but for its children (absent here). False if it is not one the
// scan would have read.
bool scan_node(std::string_view element, NodeRecord& out);

// The same for the element at `at` of the whole `text`, with its members' spans (offsets
// in `text`, as NodeSpans has them) in `members`; false too when a key of it repeats or has
// an escape (it is not plain).
bool scan_node(std::string_view text, TextSpan at, NodeRecord& out, std::vector<MemberSpan>& members);

// The same spans without the record: the members' values are checked, not read (what an
// edit of the node's text needs).
bool scan_node_members(std::string_view text, TextSpan at, std::vector<MemberSpan>& members);

// The document's members named in `keys`, parsed from the text scanned into `out` (an
// object), for what needs a few of them as a tree (saving needs buffers, bufferViews and
// images). False if one cannot be parsed.
bool parse_top_level_members(std::string_view text, const NodeSpans& spans, std::initializer_list<std::string_view> keys,
                             nlohmann::ordered_json& out);

// Every member of the document but `left_out`, which holds null in its place (for what
// works on the tree but for that member, which it handles as text: bake's nodes).
bool parse_top_level_members_but(std::string_view text, const NodeSpans& spans, std::string_view left_out,
                                 nlohmann::ordered_json& out);

}  // namespace shrt
