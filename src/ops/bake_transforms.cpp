#include "ops/bake_transforms.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "gltf/accessor.hpp"
#include "gltf/accessor_encode.hpp"
#include "gltf/data_references.hpp"
#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "gltf/repack_buffers.hpp"
#include "math/triangle_winding.hpp"
#include "math/vertex_transform.hpp"
#include "ops/bake_plan.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// What an accessor holds for a primitive, which decides how it transforms.
enum class Role { position, normal, tangent, position_delta, normal_delta, tangent_delta };

const char* role_name(Role role) {
    switch (role) {
        case Role::position: return "POSITION";
        case Role::normal: return "NORMAL";
        case Role::tangent: return "TANGENT";
        case Role::position_delta: return "target POSITION";
        case Role::normal_delta: return "target NORMAL";
        case Role::tangent_delta: return "target TANGENT";
    }
    return "";
}

int expected_components(Role role) { return role == Role::tangent ? 4 : 3; }

bool role_of(const std::string& semantic, bool target, Role& role) {
    if (semantic == "POSITION") role = target ? Role::position_delta : Role::position;
    else if (semantic == "NORMAL") role = target ? Role::normal_delta : Role::normal;
    else if (semantic == "TANGENT") role = target ? Role::tangent_delta : Role::tangent;
    else return false;
    return true;
}

std::string accessor_label(size_t index) { return "accessors[" + std::to_string(index) + "]"; }

// A transform as a map key: its 16 elements, -0 made +0 so that the key agrees with ==
// (the plan refuses non-finite transforms, so NaN never reaches here). Grouping a mesh's
// users by key keeps a 100,000-node file linear where comparing each with each is not.
using MatrixKey = std::array<double, 16>;
MatrixKey key_of(const mat4& m) {
    MatrixKey k;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) k[static_cast<size_t>(c * 4 + r)] = m[c][r] + 0.0;
    return k;
}

class Baker {
public:
    Baker(Document& doc, BakeResult& result) : doc_(doc), r_(result), buffers_(doc), views_(doc) {}

    // Rewrites every primitive of meshes[mesh] (a copy of meshes[original] or that mesh
    // itself) for transform group `group`; messages name the input's mesh and a node
    // that draws it.
    bool bake_mesh(size_t mesh, size_t original, const std::string& user, size_t group) {
        json& primitives = doc_.json["meshes"][mesh]["primitives"];
        const VertexTransform& t = transforms_[group];
        for (size_t p = 0; p < primitives.size(); ++p) {
            const std::string where =
                user + ": meshes[" + std::to_string(original) + "].primitives[" + std::to_string(p) + "]";
            if (!bake_primitive(primitives[p], group, t, where)) return false;
        }
        return true;
    }

    size_t group_of(const mat4& m) {
        auto [it, added] = groups_.emplace(key_of(m), transforms_.size());
        if (added) transforms_.push_back(vertex_transform(m));
        return it->second;
    }

    void finish() { views_.finish(); }
    BufferCache& buffers() { return buffers_; }

private:
    bool fail(const std::string& message) {
        r_.errors.push_back(message);
        return false;
    }

    std::optional<size_t> index_member(const json& obj, const std::string& key, const std::string& where) {
        const json& v = obj[key];
        const size_t n = doc_.json["accessors"].size();
        if (!v.is_number_unsigned() || v.get<uint64_t>() >= n) {
            fail(where + "." + key + ": not an accessor index");
            return std::nullopt;
        }
        return v.get<size_t>();
    }

    std::optional<AccessorData> read(size_t index) {
        std::string error;
        std::optional<AccessorData> data = read_accessor(doc_, buffers_, index, error);
        if (!data) fail(error);
        return data;
    }

    bool bake_primitive(json& prim, size_t group, const VertexTransform& t, const std::string& where) {
        if (!prim.is_object() || !prim.contains("attributes") || !prim["attributes"].is_object())
            return fail(where + ": attributes are required");
        if (prim.contains("extensions") && prim["extensions"].is_object() &&
            prim["extensions"].contains("KHR_draco_mesh_compression"))
            return fail(where + ": Draco-compressed geometry cannot be baked");
        json& attributes = prim["attributes"];
        // Bases of the target deltas, as the primitive had them before this bake.
        std::optional<size_t> base_normal, base_tangent, position;
        for (auto it = attributes.begin(); it != attributes.end(); ++it) {
            if (it.key() != "POSITION" && it.key() != "NORMAL" && it.key() != "TANGENT") continue;
            std::optional<size_t> index = index_member(attributes, it.key(), where + ".attributes");
            if (!index) return false;
            (it.key() == "NORMAL" ? base_normal : it.key() == "TANGENT" ? base_tangent : position) = index;
        }
        if (prim.contains("targets")) {
            if (!prim["targets"].is_array()) return fail(where + ".targets: not an array");
            for (size_t k = 0; k < prim["targets"].size(); ++k) {
                json& target = prim["targets"][k];
                const std::string twhere = where + ".targets[" + std::to_string(k) + "]";
                if (!target.is_object()) return fail(twhere + ": not an object");
                for (auto it = target.begin(); it != target.end(); ++it) {
                    Role role;
                    if (!role_of(it.key(), true, role)) continue;
                    std::optional<size_t> index = index_member(target, it.key(), twhere);
                    if (!index) return false;
                    const std::optional<size_t>& base_of = role == Role::normal_delta ? base_normal : base_tangent;
                    const int64_t base = role != Role::position_delta && base_of ? static_cast<int64_t>(*base_of) : -1;
                    std::optional<size_t> out = transformed(*index, role, base, group, t, twhere + "." + it.key());
                    if (!out) return false;
                    it.value() = *out;
                }
            }
        }
        for (auto it = attributes.begin(); it != attributes.end(); ++it) {
            Role role;
            if (!role_of(it.key(), false, role)) continue;
            std::optional<size_t> out = transformed(it.value().get<size_t>(), role, -1, group, t,
                                                    where + ".attributes." + it.key());
            if (!out) return false;
            it.value() = *out;
        }
        return t.det < 0.0 ? reverse_faces(prim, position, where) : true;
    }

    // The accessor holding `source` transformed for `role` under group `group`; made once
    // per (source, role, base, group) and shared by every primitive that asks for it.
    // `base` is the accessor of the base normals or tangents of a delta, -1 for none.
    std::optional<size_t> transformed(size_t source, Role role, int64_t base, size_t group,
                                      const VertexTransform& t, const std::string& where) {
        const std::string key = std::to_string(source) + ":" + std::to_string(static_cast<int>(role)) + ":" +
                                std::to_string(base) + ":" + std::to_string(group);
        if (auto it = made_.find(key); it != made_.end()) return it->second;
        std::optional<AccessorData> data = read(source);
        if (!data) return std::nullopt;
        if (data->components != expected_components(role)) {
            fail(where + ": " + accessor_label(source) + " has " + std::to_string(data->components) +
                 " components, " + role_name(role) + " needs " + std::to_string(expected_components(role)));
            return std::nullopt;
        }
        // NaN or infinity cannot be transformed into anything meaningful, nor bounded by
        // min/max: the input is refused, as lint's non-finite check reports it.
        for (size_t i = 0; i < data->values.size(); ++i)
            if (!std::isfinite(data->values[i])) {
                fail(where + ": " + accessor_label(source) + " element " + std::to_string(i / data->components) +
                     " holds NaN or infinity, which cannot be baked");
                return std::nullopt;
            }
        size_t skipped = 0;
        switch (role) {
            case Role::position: transform_positions(t, data->values); break;
            case Role::position_delta: transform_position_deltas(t, data->values); break;
            case Role::normal: skipped = transform_normals(t, data->values); break;
            case Role::tangent: skipped = transform_tangents(t, data->values); break;
            case Role::normal_delta:
            case Role::tangent_delta: {
                std::optional<AccessorData> b;
                if (base >= 0 && !(b = read(static_cast<size_t>(base)))) return std::nullopt;
                const std::vector<double> none;
                skipped = role == Role::normal_delta ? transform_normal_deltas(t, b ? b->values : none, data->values)
                                                     : transform_tangent_deltas(t, b ? b->values : none, data->values);
                if (b && b->count < data->count) {
                    fail(where + ": " + accessor_label(source) + " has more deltas than the primitive has vertices");
                    return std::nullopt;
                }
                break;
            }
        }
        if (skipped)
            r_.warnings.push_back(where + ": " + std::to_string(skipped) + " of " + std::to_string(data->count) + " " +
                                  role_name(role) + " values map to zero length and were left as they were");
        const size_t out = write_accessor(source, *data, role == Role::position || role == Role::position_delta, where);
        made_[key] = out;
        return out;
    }

    // A new accessor like `source` (name, extras, extensions) holding `data`.
    size_t write_accessor(size_t source, const AccessorData& data, bool bounds, const std::string& where) {
        json a = doc_.json["accessors"][source];
        bounds = bounds || a.contains("min") || a.contains("max");
        for (const char* k : {"bufferView", "byteOffset", "sparse", "min", "max"}) a.erase(k);
        int type = data.component_type;
        bool normalized = data.normalized;
        if (!values_fit(data.values, type, normalized)) {
            r_.warnings.push_back(where + ": " + accessor_label(source) + "'s values no longer fit component type " +
                                  std::to_string(type) + (normalized ? " (normalized)" : "") + "; written as float");
            ++r_.accessors_promoted;
            type = 5126;
            normalized = false;
            a.erase("normalized");
        }
        const size_t size = static_cast<size_t>(component_size(type));
        const size_t element = size * data.components;
        const size_t stride = (element + 3) / 4 * 4;  // vertex attributes are 4-byte aligned (§3.6.2.4)
        std::string packed = encode_values(data.values, type, normalized);
        if (stride != element) {
            std::string padded(stride * data.count, '\0');
            for (size_t i = 0; i < data.count; ++i) padded.replace(i * stride, element, packed, i * element, element);
            packed = std::move(padded);
        }
        a["bufferView"] = views_.add(std::move(packed), kArrayBuffer, stride != element ? stride : 0);
        a["componentType"] = static_cast<uint64_t>(type);
        a["count"] = data.count;
        if (bounds && data.count > 0) {
            json lo = json::array(), hi = json::array();
            for (int c = 0; c < data.components; ++c) {
                double mn = std::numeric_limits<double>::infinity(), mx = -mn;
                for (size_t i = 0; i < data.count; ++i) {
                    const double v = buffer_value(data.values[i * data.components + c], type, normalized);
                    mn = std::min(mn, v);
                    mx = std::max(mx, v);
                }
                lo.push_back(mn + 0.0);
                hi.push_back(mx + 0.0);
            }
            a["min"] = std::move(lo);
            a["max"] = std::move(hi);
        }
        json& accessors = doc_.json["accessors"];
        accessors.push_back(std::move(a));
        return accessors.size() - 1;
    }

    // Under a negative determinant every face turns inside out: reverse it in the data.
    bool reverse_faces(json& prim, std::optional<size_t> position, const std::string& where) {
        auto mode_it = prim.find("mode");
        if (mode_it != prim.end() && !mode_it->is_number_integer()) return fail(where + ".mode: not an integer");
        const int mode = mode_it == prim.end()
                             ? kModeTriangles
                             : static_cast<int>(std::clamp<int64_t>(mode_it->get<int64_t>(), -1, 1 << 20));
        if (!is_triangle_mode(mode)) return true;
        std::vector<uint32_t> order;
        std::optional<size_t> indices;
        int type = 0;
        if (prim.contains("indices")) {
            indices = index_member(prim, "indices", where);
            if (!indices) return false;
            std::optional<AccessorData> data = read(*indices);
            if (!data) return false;
            if (data->components != 1) return fail(where + ".indices: " + accessor_label(*indices) + " is not SCALAR");
            type = data->component_type;
            order.assign(data->values.begin(), data->values.end());
        } else {
            if (!position) return fail(where + ": a primitive without indices needs POSITION");
            const size_t count = doc_.json["accessors"][*position].value("count", size_t{0});
            order.resize(count);
            std::iota(order.begin(), order.end(), 0u);
            // 65535 is the primitive restart value of 16-bit indices.
            type = count < 65535 ? 5123 : 5125;
        }
        const std::string key = (indices ? std::to_string(*indices) : "n" + std::to_string(order.size())) + ":" +
                                std::to_string(mode);
        auto it = made_indices_.find(key);
        if (it == made_indices_.end()) {
            std::vector<uint32_t> faces = reversed_triangle_list(mode, order);
            json a = indices ? doc_.json["accessors"][*indices] : json::object();
            for (const char* k : {"bufferView", "byteOffset", "sparse", "min", "max"}) a.erase(k);
            std::vector<double> values(faces.begin(), faces.end());
            a["bufferView"] = views_.add(encode_values(values, type, false), kElementArrayBuffer);
            a["componentType"] = static_cast<uint64_t>(type);
            a["count"] = faces.size();
            a["type"] = "SCALAR";
            json& accessors = doc_.json["accessors"];
            accessors.push_back(std::move(a));
            it = made_indices_.emplace(key, accessors.size() - 1).first;
        }
        prim["indices"] = it->second;
        if (prim.contains("mode")) prim["mode"] = static_cast<uint64_t>(kModeTriangles);
        ++r_.primitives_reversed;
        return true;
    }

    Document& doc_;
    BakeResult& r_;
    BufferCache buffers_;
    NewBufferViews views_;
    std::map<MatrixKey, size_t> groups_;
    std::vector<VertexTransform> transforms_;
    std::map<std::string, size_t> made_, made_indices_;
};

std::vector<int> scenes_to_bake(const json& doc, const BakeOptions& options, std::string& error) {
    const size_t count = doc.contains("scenes") && doc["scenes"].is_array() ? doc["scenes"].size() : 0;
    std::vector<int> all(count);
    std::iota(all.begin(), all.end(), 0);
    if (options.scene) {
        if (*options.scene < 0 || static_cast<size_t>(*options.scene) >= count) {
            error = "--scene " + std::to_string(*options.scene) + ": the file has " + std::to_string(count) +
                    (count == 1 ? " scene" : " scenes");
            return {};
        }
        return {*options.scene};
    }
    if (!options.all_scenes && doc.contains("scene") && doc["scene"].is_number_unsigned() &&
        doc["scene"].get<uint64_t>() < count)
        return {doc["scene"].get<int>()};
    return all;
}

bool uses_compressed_data(const json& doc) {
    if (!doc.contains("extensionsUsed") || !doc["extensionsUsed"].is_array()) return false;
    for (const json& e : doc["extensionsUsed"])
        if (e == "KHR_draco_mesh_compression" || e == "EXT_meshopt_compression" || e == "KHR_meshopt_compression")
            return true;
    return false;
}

}  // namespace

BakeResult bake_transforms(Document& doc, const BakeOptions& options) {
    BakeResult r;
    json& j = doc.json;
    std::string error;
    r.scenes = scenes_to_bake(j, options, error);
    if (!error.empty()) {
        r.ok = false;
        r.errors.push_back(error);
        return r;
    }
    const NodeGraph graph = build_node_graph(j);
    BakePlan plan = plan_bake(j, graph, r.scenes);
    if (!plan.errors.empty()) {
        r.ok = false;
        r.errors = std::move(plan.errors);
        return r;
    }

    // Which transform each mesh is drawn under: nullopt where it stays as it is.
    const size_t mesh_count = j.contains("meshes") && j["meshes"].is_array() ? j["meshes"].size() : 0;
    std::vector<std::vector<std::pair<size_t, std::optional<mat4>>>> uses(mesh_count);
    bool any_data = false;
    for (size_t i = 0; i < plan.nodes.size(); ++i) {
        const json& node = j["nodes"][i];
        if (!node.contains("mesh")) continue;
        if (!node["mesh"].is_number_unsigned() || node["mesh"].get<uint64_t>() >= mesh_count) {
            r.ok = false;
            r.errors.push_back("nodes[" + std::to_string(i) + "].mesh: not a mesh index");
            continue;
        }
        const size_t m = node["mesh"].get<size_t>();
        if (!j["meshes"][m].is_object() || !j["meshes"][m].contains("primitives") ||
            !j["meshes"][m]["primitives"].is_array()) {
            r.ok = false;
            r.errors.push_back("meshes[" + std::to_string(m) + "]: primitives are required");
            continue;
        }
        uses[m].push_back({i, plan.nodes[i].mesh});
        any_data = any_data || plan.nodes[i].mesh.has_value();
    }
    if (any_data && uses_compressed_data(j)) {
        r.ok = false;
        r.errors.push_back("compressed geometry (Draco, meshopt) cannot be baked; decompress it first");
    }
    if (!r.ok) return r;

    if (any_data) {
        for (const char* array : {"accessors", "bufferViews", "buffers"})
            if (!j.contains(array) || !j[array].is_array()) j[array] = json::array();
        const DataReferences before = count_data_references(j);
        Baker baker(doc, r);
        // Meshes drawn under several transforms: the first (or the untouched) users keep
        // the mesh, each further transform gets a copy. Copies are made before any
        // primitive is rewritten so that they start from the original data.
        struct Work {
            size_t mesh, original, group;
            std::string user;
        };
        std::vector<Work> work;
        for (size_t m = 0; m < mesh_count; ++m) {
            // The users of each distinct transform, in order of first use.
            std::map<MatrixKey, size_t> seen;
            std::vector<std::pair<mat4, std::vector<size_t>>> distinct;
            bool original_taken = false;  // by a user that leaves the mesh as it is
            for (const auto& [node, transform] : uses[m]) {
                if (!transform) {
                    original_taken = true;
                    continue;
                }
                auto [it, added] = seen.emplace(key_of(*transform), distinct.size());
                if (added) distinct.push_back({*transform, {}});
                distinct[it->second].second.push_back(node);
            }
            for (const auto& [m4, users] : distinct) {
                size_t target = m;
                if (original_taken) {
                    j["meshes"].push_back(j["meshes"][m]);
                    target = j["meshes"].size() - 1;
                    ++r.meshes_added;
                }
                original_taken = true;
                for (size_t node : users) j["nodes"][node]["mesh"] = target;
                const std::string user = node_label(static_cast<int>(users[0]), j["nodes"][users[0]], LabelStyle::prose);
                work.push_back({target, m, baker.group_of(m4), user});
            }
        }
        for (const Work& w : work)
            if (!baker.bake_mesh(w.mesh, w.original, w.user, w.group)) {
                r.ok = false;
                return r;
            }
        r.meshes_baked = work.size();
        baker.finish();
        std::string why_not;
        if (!remove_orphaned_data(j, before, why_not))
            r.warnings.push_back("the data the bake replaced is kept in the file: " + why_not);
        if (!repack_buffers(doc, baker.buffers(), error)) {
            r.ok = false;
            r.errors.push_back(error);
            return r;
        }
        for (const char* array : {"accessors", "bufferViews"})
            if (j[array].empty()) j.erase(array);
    }

    for (size_t i = 0; i < plan.nodes.size(); ++i) {
        const NodeBake& b = plan.nodes[i];
        json& node = j["nodes"][i];
        if (b.role == BakeRole::cleared && b.rewrite_local) {
            node = with_transform(node, json::object());
            ++r.nodes_cleared;
        } else if (b.role == BakeRole::absorbed && b.rewrite_local) {
            node = with_transform(node, b.local == mat4(1.0) ? json::object() : json{{"matrix", matrix_json(b.local)}});
        }
        if ((b.role == BakeRole::kept || b.role == BakeRole::absorbed) && b.local != mat4(1.0))
            r.kept.push_back({static_cast<int>(i), node_label(static_cast<int>(i), node, LabelStyle::prose), b.reasons});
    }
    return r;
}

}  // namespace shrt
