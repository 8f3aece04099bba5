// The parts of a glTF document that place its nodes, as plain values: each node's name,
// children and transform members, what it draws or carries (mesh, skin, camera,
// extensions: what decides whether bake may clear it), and each scene's root list. Built from a parsed
// document (node_table_from_json), or straight from the JSON text (scan_node_table), which
// is how inspect reads 100,000 nodes without a document tree. Members are kept as found,
// right or wrong, so that the checks that read them (node_graph, node_transform) say the
// same whichever way the table was built.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shrt {

// A member that must be an array of N finite numbers (matrix, translation, ...).
template <size_t N>
struct NumberMember {
    enum class Shape : uint8_t { absent, wrong, numbers };  // wrong: not an array of N
    Shape shape = Shape::absent;
    int8_t bad = -1;              // the first element that is not a finite number, if any
    bool bad_is_number = false;   // ... that one is a number (not finite)
    std::array<double, N> values{};

    // Builders: open(is_array), then element(i, value or nullopt for a non-number) for
    // each element in order, then close(count).
    void open(bool is_array) {
        *this = NumberMember{};
        shape = is_array ? Shape::numbers : Shape::wrong;
    }
    void element(size_t i, std::optional<double> number);
    void close(size_t count) {
        if (count != N) shape = Shape::wrong;
    }
    friend bool operator==(const NumberMember&, const NumberMember&) = default;
};

// An array of node indices (children, a scene's nodes): a range of NodeTable::items.
struct IndexList {
    enum class Shape : uint8_t { absent, not_array, items };
    Shape shape = Shape::absent;
    uint32_t begin = 0, end = 0;
    friend bool operator==(const IndexList&, const IndexList&) = default;
};

// A member that must be one index (mesh): an unsigned integer as the parser reads one.
struct IndexMember {
    enum class Shape : uint8_t { absent, index, other };  // other: any other value
    Shape shape = Shape::absent;
    uint64_t index = 0;
    friend bool operator==(const IndexMember&, const IndexMember&) = default;
};

struct NodeRecord {
    bool is_object = false;
    std::optional<std::string> name;  // when a string
    IndexList children;
    NumberMember<16> matrix;
    NumberMember<3> translation;
    NumberMember<4> rotation;
    NumberMember<3> scale;
    IndexMember mesh;
    bool has_skin = false, has_camera = false;  // the member is there, whatever its value
    std::vector<std::string> extensions;        // the keys of "extensions" when an object
    friend bool operator==(const NodeRecord&, const NodeRecord&) = default;
};

struct NodeTable {
    std::vector<NodeRecord> nodes;    // empty when "nodes" is absent or not an array
    std::vector<IndexList> scenes;    // each scene's "nodes" (absent for a scene that is no object)
    std::vector<int64_t> items;       // the entries of every IndexList
    // JSON text of the entries that are not 64-bit integers; their item is -1.
    std::map<size_t, std::string> item_texts;

    // An entry as a message shows it: its JSON text.
    std::string item_text(size_t at) const;
    friend bool operator==(const NodeTable&, const NodeTable&) = default;
};

NodeTable node_table_from_json(const nlohmann::ordered_json& doc);

// One node's transform members (name and children left out).
NodeRecord transform_members_from_json(const nlohmann::ordered_json& node);

}  // namespace shrt
