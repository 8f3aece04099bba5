#include "gltf/node_table.hpp"

#include <cmath>

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

template <size_t N>
void read_member(const json& node, const char* key, NumberMember<N>& member) {
    auto it = node.find(key);
    if (it == node.end()) return;
    member.open(it->is_array());
    if (!it->is_array()) return;
    for (size_t i = 0; i < it->size(); ++i) {
        const json& v = (*it)[i];
        member.element(i, v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt);
    }
    member.close(it->size());
}

IndexList read_indices(const json& object, const char* key, NodeTable& table) {
    IndexList list;
    auto it = object.find(key);
    if (it == object.end()) return list;
    if (!it->is_array()) {
        list.shape = IndexList::Shape::not_array;
        return list;
    }
    list.shape = IndexList::Shape::items;
    list.begin = static_cast<uint32_t>(table.items.size());
    for (const json& v : *it) {
        if (v.is_number_integer() && !v.is_number_unsigned()) {
            table.items.push_back(v.get<int64_t>());
        } else if (v.is_number_unsigned() && v.get<uint64_t>() <= static_cast<uint64_t>(INT64_MAX)) {
            table.items.push_back(static_cast<int64_t>(v.get<uint64_t>()));
        } else {
            table.item_texts[table.items.size()] = v.dump();
            table.items.push_back(-1);
        }
    }
    list.end = static_cast<uint32_t>(table.items.size());
    return list;
}

}  // namespace

template <size_t N>
void NumberMember<N>::element(size_t i, std::optional<double> number) {
    if (i < N && number) values[i] = *number;
    if (bad >= 0 || i >= N) return;  // past N the shape is wrong anyway
    if (!number || !std::isfinite(*number)) {
        bad = static_cast<int8_t>(i);
        bad_is_number = number.has_value();
    }
}
template struct NumberMember<3>;
template struct NumberMember<4>;
template struct NumberMember<16>;

std::string NodeTable::item_text(size_t at) const {
    auto it = item_texts.find(at);
    return it != item_texts.end() ? it->second : std::to_string(items[at]);
}

NodeRecord transform_members_from_json(const json& node) {
    NodeRecord r;
    r.is_object = node.is_object();
    if (!r.is_object) return r;
    read_member(node, "matrix", r.matrix);
    read_member(node, "translation", r.translation);
    read_member(node, "rotation", r.rotation);
    read_member(node, "scale", r.scale);
    return r;
}

NodeTable node_table_from_json(const json& doc) {
    NodeTable table;
    auto nodes = doc.find("nodes");
    if (nodes != doc.end() && nodes->is_array()) {
        table.nodes.reserve(nodes->size());
        for (const json& node : *nodes) {
            NodeRecord r = transform_members_from_json(node);
            if (r.is_object) {
                auto name = node.find("name");
                if (name != node.end() && name->is_string()) r.name = name->get<std::string>();
                r.children = read_indices(node, "children", table);
                if (auto mesh = node.find("mesh"); mesh != node.end()) {
                    r.mesh.shape = mesh->is_number_unsigned() ? IndexMember::Shape::index : IndexMember::Shape::other;
                    if (mesh->is_number_unsigned()) r.mesh.index = mesh->get<uint64_t>();
                }
                r.has_skin = node.contains("skin");
                r.has_camera = node.contains("camera");
                if (auto ext = node.find("extensions"); ext != node.end() && ext->is_object())
                    for (auto it = ext->begin(); it != ext->end(); ++it) r.extensions.push_back(it.key());
            }
            table.nodes.push_back(std::move(r));
        }
    }
    auto scenes = doc.find("scenes");
    if (scenes != doc.end() && scenes->is_array())
        for (const json& scene : *scenes)
            table.scenes.push_back(scene.is_object() ? read_indices(scene, "nodes", table) : IndexList{});
    return table;
}

}  // namespace shrt
