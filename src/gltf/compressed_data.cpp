#include "gltf/compressed_data.hpp"

#include <string_view>
#include <utility>

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

bool uint_member(const json& obj, const char* key, bool required, uint64_t& out, const std::string& where,
                 std::string& error) {
    auto it = obj.find(key);
    if (it == obj.end()) {
        if (!required) return true;
        error = where + "." + key + ": missing";
        return false;
    }
    if (!it->is_number_unsigned()) {
        error = where + "." + key + ": not a non-negative integer";
        return false;
    }
    out = it->get<uint64_t>();
    return true;
}

}  // namespace

json* meshopt_extension(json& view) { return const_cast<json*>(meshopt_extension(std::as_const(view))); }

const json* meshopt_extension(const json& view) {
    auto ext = view.find("extensions");
    if (ext == view.end() || !ext->is_object()) return nullptr;
    for (const char* name : {"EXT_meshopt_compression", "KHR_meshopt_compression"})
        if (auto it = ext->find(name); it != ext->end()) return &*it;
    return nullptr;
}

std::optional<MeshoptView> read_meshopt_view(const json& view, const json& extension, const std::string& where,
                                             std::string& error) {
    if (!extension.is_object()) {
        error = where + ": not an object";
        return std::nullopt;
    }
    MeshoptView out;
    uint64_t buffer = 0, view_length = 0;
    if (!uint_member(extension, "buffer", true, buffer, where, error) ||
        !uint_member(extension, "byteOffset", false, out.offset, where, error) ||
        !uint_member(extension, "byteLength", true, out.length, where, error) ||
        !uint_member(extension, "byteStride", true, out.stride, where, error) ||
        !uint_member(extension, "count", true, out.count, where, error) ||
        !uint_member(view, "byteLength", true, view_length, where, error))
        return std::nullopt;
    out.buffer = static_cast<size_t>(buffer);
    auto mode = extension.find("mode");
    if (mode == extension.end() || !mode->is_string() || !meshopt_mode(mode->get_ref<const std::string&>())) {
        error = where + ".mode: not ATTRIBUTES, TRIANGLES or INDICES";
        return std::nullopt;
    }
    out.mode = *meshopt_mode(mode->get_ref<const std::string&>());
    if (auto filter = extension.find("filter"); filter != extension.end()) {
        if (!filter->is_string() || !meshopt_filter(filter->get_ref<const std::string&>())) {
            error = where + ".filter: not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL";
            return std::nullopt;
        }
        out.filter = *meshopt_filter(filter->get_ref<const std::string&>());
    }
    // Overflow-safe: count × stride == the view's byteLength.
    if (out.stride == 0 || out.count > view_length / out.stride || out.count * out.stride != view_length) {
        error = where + ": count " + std::to_string(out.count) + " × byteStride " + std::to_string(out.stride) +
                " is not the bufferView's byteLength " + std::to_string(view_length);
        return std::nullopt;
    }
    return out;
}

std::unordered_map<size_t, DracoSource> draco_sources(const json& doc) {
    std::unordered_map<size_t, DracoSource> out;
    auto meshes = doc.find("meshes");
    if (meshes == doc.end() || !meshes->is_array()) return out;
    for (size_t m = 0; m < meshes->size(); ++m) {
        const json& mesh = (*meshes)[m];
        auto primitives = mesh.is_object() ? mesh.find("primitives") : mesh.end();
        if (primitives == mesh.end() || !primitives->is_array()) continue;
        for (size_t p = 0; p < primitives->size(); ++p) {
            const json& prim = (*primitives)[p];
            auto ext = prim.is_object() ? prim.find("extensions") : prim.end();
            if (ext == prim.end() || !ext->is_object()) continue;
            auto draco = ext->find("KHR_draco_mesh_compression");
            if (draco == ext->end() || !draco->is_object()) continue;
            auto view = draco->find("bufferView");
            auto ids = draco->find("attributes");
            auto attributes = prim.find("attributes");
            if (view == draco->end() || !view->is_number_unsigned() || ids == draco->end() || !ids->is_object() ||
                attributes == prim.end() || !attributes->is_object())
                continue;  // a malformed extension holds nothing: its accessors read as they say
            const size_t v = view->get<size_t>();
            for (auto it = ids->begin(); it != ids->end(); ++it) {
                auto accessor = attributes->find(it.key());
                if (accessor != attributes->end() && accessor->is_number_unsigned() && it->is_number_unsigned())
                    out.try_emplace(accessor->get<size_t>(), DracoSource{v, it->get<int64_t>(), m, p});
            }
            if (auto indices = prim.find("indices"); indices != prim.end() && indices->is_number_unsigned())
                out.try_emplace(indices->get<size_t>(), DracoSource{v, kDracoIndices, m, p});
        }
    }
    return out;
}

void forget_unused_compression(json& doc) {
    bool draco = false, ext_meshopt = false, khr_meshopt = false;
    if (auto meshes = doc.find("meshes"); meshes != doc.end() && meshes->is_array())
        for (const json& mesh : *meshes) {
            auto primitives = mesh.is_object() ? mesh.find("primitives") : mesh.end();
            if (primitives == mesh.end() || !primitives->is_array()) continue;
            for (const json& prim : *primitives) {
                auto ext = prim.is_object() ? prim.find("extensions") : prim.end();
                draco = draco || (ext != prim.end() && ext->is_object() && ext->contains("KHR_draco_mesh_compression"));
            }
        }
    if (auto views = doc.find("bufferViews"); views != doc.end() && views->is_array())
        for (const json& view : *views) {
            auto ext = view.is_object() ? view.find("extensions") : view.end();
            if (ext == view.end() || !ext->is_object()) continue;
            ext_meshopt = ext_meshopt || ext->contains("EXT_meshopt_compression");
            khr_meshopt = khr_meshopt || ext->contains("KHR_meshopt_compression");
        }
    for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
        auto names = doc.find(list);
        if (names == doc.end() || !names->is_array()) continue;
        json kept = json::array();
        for (json& name : *names)
            if (!((name == "KHR_draco_mesh_compression" && !draco) || (name == "EXT_meshopt_compression" && !ext_meshopt) ||
                  (name == "KHR_meshopt_compression" && !khr_meshopt)))
                kept.push_back(std::move(name));
        if (kept.empty())
            doc.erase(list);
        else
            *names = std::move(kept);
    }
}

}  // namespace shrt
