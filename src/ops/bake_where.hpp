// Where in the input a baked primitive, or a member of it, is, as a bake's messages name it.
#pragma once

#include <cstdint>
#include <string>

#include "gltf/node_queries.hpp"
#include "gltf/node_table.hpp"

namespace shrt::bake {

inline std::string accessor_label(size_t index) { return "accessors[" + std::to_string(index) + "]"; }

// `node 3 "Leg": meshes[0].primitives[1]`, then `.attributes.NORMAL`,
// `.targets[0].POSITION` or `.indices`. Kept as indices and written out for a message
// only: a 100,000-node bake plans some 50,000 of them, and made as text up front they cost
// as much as the plan itself.
struct Where {
    enum class Part : uint8_t { primitive, attribute, target, member };
    const NodeTable* table = nullptr;
    size_t node = 0, mesh = 0, primitive = 0;
    Part part = Part::primitive;
    size_t target = 0;  // for Part::target
    std::string key;    // the attribute or member; empty for a target itself

    static Where of_primitive(const NodeTable& table, size_t node, size_t mesh, size_t primitive) {
        return {&table, node, mesh, primitive, Part::primitive, 0, {}};
    }
    Where attribute(const std::string& k) const { return with(Part::attribute, 0, k); }
    Where in_target(size_t t, const std::string& k = {}) const { return with(Part::target, t, k); }
    Where member(const std::string& k) const { return with(Part::member, 0, k); }

    std::string text() const {
        std::string s = node_label(static_cast<int>(node), table->nodes[node].name) + ": meshes[" +
                        std::to_string(mesh) + "].primitives[" + std::to_string(primitive) + "]";
        switch (part) {
            case Part::primitive: break;
            case Part::attribute: s += ".attributes." + key; break;
            case Part::target: s += ".targets[" + std::to_string(target) + "]" + (key.empty() ? "" : "." + key); break;
            case Part::member: s += "." + key; break;
        }
        return s;
    }

private:
    Where with(Part p, size_t t, const std::string& k) const {
        Where w = *this;
        w.part = p;
        w.target = t;
        w.key = k;
        return w;
    }
};

}  // namespace shrt::bake
