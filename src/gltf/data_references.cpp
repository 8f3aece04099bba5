#include "gltf/data_references.hpp"

#include <cstdint>
#include <functional>
#include <set>
#include <string_view>

namespace shrt {
namespace {

using json = nlohmann::ordered_json;
using Visit = std::function<void(json&)>;  // called with each member that holds an index

// Extensions known to hold no accessor or bufferView index, or whose indices are visited
// below (EXT_mesh_gpu_instancing, KHR_draco_mesh_compression).
const std::set<std::string>& extensions_without_hidden_references() {
    static const std::set<std::string> known = {
        "KHR_lights_punctual", "KHR_materials_anisotropy", "KHR_materials_clearcoat",
        "KHR_materials_dispersion", "KHR_materials_emissive_strength", "KHR_materials_ior",
        "KHR_materials_iridescence", "KHR_materials_sheen", "KHR_materials_specular",
        "KHR_materials_transmission", "KHR_materials_unlit", "KHR_materials_variants",
        "KHR_materials_volume", "KHR_mesh_quantization", "KHR_texture_basisu",
        "KHR_texture_transform", "KHR_xmp_json_ld", "EXT_mesh_gpu_instancing",
        "EXT_texture_webp", "EXT_texture_avif",
        // Their references are to buffers (a view's stream), or visited below (Draco's view).
        "EXT_meshopt_compression", "KHR_meshopt_compression", "KHR_draco_mesh_compression"};
    return known;
}

// An index as written, or as an operation set it (signed or unsigned); -1 for none.
int64_t index_of(const json& v) {
    if (v.is_number_unsigned()) return v.get<uint64_t>() > INT64_MAX ? -1 : static_cast<int64_t>(v.get<uint64_t>());
    if (v.is_number_integer()) return v.get<int64_t>() >= 0 ? v.get<int64_t>() : -1;
    return -1;
}

// Keys as string_views: compared by length first, not measured again for every member.
void visit_member(json& obj, std::string_view key, const Visit& visit) {
    if (obj.is_object()) {
        auto it = obj.find(key);
        if (it != obj.end()) visit(*it);
    }
}

void visit_values(json& obj, const Visit& visit) {
    if (obj.is_object())
        for (auto it = obj.begin(); it != obj.end(); ++it) visit(*it);
}

template <typename F>
void for_each_in(json& doc, std::string_view array, F f) {
    auto it = doc.find(array);
    if (it != doc.end() && it->is_array())
        for (json& item : *it) f(item);
}

void visit_accessor_references(json& doc, const Visit& visit) {
    for_each_in(doc, "meshes", [&](json& mesh) {
        if (!mesh.is_object()) return;
        for_each_in(mesh, "primitives", [&](json& p) {
            if (!p.is_object()) return;
            visit_member(p, "indices", visit);
            if (auto attributes = p.find(std::string_view("attributes")); attributes != p.end())
                visit_values(*attributes, visit);
            for_each_in(p, "targets", [&](json& t) { visit_values(t, visit); });
        });
    });
    for_each_in(doc, "skins", [&](json& s) { visit_member(s, "inverseBindMatrices", visit); });
    for_each_in(doc, "animations", [&](json& a) {
        if (!a.is_object()) return;
        for_each_in(a, "samplers", [&](json& s) {
            visit_member(s, "input", visit);
            visit_member(s, "output", visit);
        });
    });
    for_each_in(doc, "nodes", [&](json& n) {
        if (n.is_object() && n.contains("extensions") && n["extensions"].is_object() &&
            n["extensions"].contains("EXT_mesh_gpu_instancing")) {
            json& ext = n["extensions"]["EXT_mesh_gpu_instancing"];
            if (ext.is_object() && ext.contains("attributes")) visit_values(ext["attributes"], visit);
        }
    });
}

void visit_view_references(json& doc, const Visit& visit) {
    for_each_in(doc, "accessors", [&](json& a) {
        if (!a.is_object()) return;
        visit_member(a, "bufferView", visit);
        auto sparse = a.find(std::string_view("sparse"));
        if (sparse != a.end() && sparse->is_object())
            for (std::string_view part : {"indices", "values"})
                if (auto it = sparse->find(part); it != sparse->end()) visit_member(*it, "bufferView", visit);
    });
    for_each_in(doc, "images", [&](json& i) { visit_member(i, "bufferView", visit); });
    for_each_in(doc, "meshes", [&](json& mesh) {
        if (!mesh.is_object()) return;
        for_each_in(mesh, "primitives", [&](json& p) {
            auto ext = p.is_object() ? p.find(std::string_view("extensions")) : p.end();
            if (ext != p.end() && ext->is_object())
                visit_member(*ext, "KHR_draco_mesh_compression", [&](json& draco) { visit_member(draco, "bufferView", visit); });
        });
    });
}

std::vector<size_t> count(json& doc, const char* array, void (*walk)(json&, const Visit&)) {
    const size_t n = doc.contains(array) && doc[array].is_array() ? doc[array].size() : 0;
    std::vector<size_t> counts(n, 0);
    walk(doc, [&](json& v) {
        const int64_t i = index_of(v);
        if (i >= 0 && static_cast<uint64_t>(i) < n) ++counts[static_cast<size_t>(i)];
    });
    return counts;
}

// Drops the items of `array` flagged in `drop` and renumbers what `walk` visits.
void remove_items(json& doc, const char* array, const std::vector<bool>& drop, void (*walk)(json&, const Visit&)) {
    std::vector<size_t> new_index(drop.size());
    json kept = json::array();
    for (size_t i = 0; i < drop.size(); ++i) {
        new_index[i] = kept.size();
        if (!drop[i]) kept.push_back(std::move(doc[array][i]));
    }
    doc[array] = std::move(kept);
    walk(doc, [&](json& v) {
        const int64_t i = index_of(v);
        if (i >= 0 && static_cast<uint64_t>(i) < drop.size()) v = new_index[static_cast<size_t>(i)];
    });
}

}  // namespace

DataReferences count_data_references(const json& doc) {
    json& d = const_cast<json&>(doc);  // the walks only read when counting
    return {count(d, "accessors", visit_accessor_references), count(d, "bufferViews", visit_view_references)};
}

bool remove_orphaned_data(json& doc, const DataReferences& before, std::string& why_not) {
    if (doc.contains("extensionsUsed") && doc["extensionsUsed"].is_array())
        for (const json& e : doc["extensionsUsed"])
            if (e.is_string() && !extensions_without_hidden_references().count(e.get<std::string>())) {
                why_not = "extension " + e.get<std::string>() + " may refer to accessors or bufferViews";
                return false;
            }
    DataReferences now = count_data_references(doc);
    std::vector<bool> drop_accessors(now.accessors.size(), false);
    bool any = false;
    for (size_t i = 0; i < now.accessors.size() && i < before.accessors.size(); ++i)
        if (before.accessors[i] > 0 && now.accessors[i] == 0) drop_accessors[i] = any = true;
    if (any) remove_items(doc, "accessors", drop_accessors, visit_accessor_references);

    now = count_data_references(doc);  // dropped accessors no longer refer to their views
    std::vector<bool> drop_views(now.buffer_views.size(), false);
    any = false;
    for (size_t i = 0; i < now.buffer_views.size() && i < before.buffer_views.size(); ++i)
        if (before.buffer_views[i] > 0 && now.buffer_views[i] == 0) drop_views[i] = any = true;
    if (any) remove_items(doc, "bufferViews", drop_views, visit_view_references);
    return true;
}

}  // namespace shrt
