// Baker's planning: each primitive of a baked mesh pointed at the accessors it will have,
// one planned accessor for each (source, role, base, transform group), shared by every
// primitive that asks for it; faces reversed under a negative determinant; Draco
// primitives made plain.
#include <algorithm>
#include <utility>

#include "math/triangle_winding.hpp"
#include "ops/bake_accessors.hpp"

namespace shrt::bake {

namespace {

// Keys as string_views where a lookup is hot: compared by length first, not measured
// again against every member.
using namespace std::string_view_literals;

MatrixKey key_of(const mat4& m) {
    MatrixKey k;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) k[static_cast<size_t>(c * 4 + r)] = m[c][r] + 0.0;
    return k;
}

// The members reserve_accessor leaves out, told apart by length first: compared with
// each name in turn, they were a third of the call.
bool is_data_member(std::string_view k) {
    switch (k.size()) {
        case 3: return k == "min" || k == "max";
        case 6: return k == "sparse";
        case 10: return k == "bufferView" || k == "byteOffset";
        default: return false;
    }
}

}  // namespace

bool Baker::plan_mesh(size_t mesh, size_t original, size_t user, size_t group) {
    json& primitives = doc_.json["meshes"][mesh]["primitives"];
    for (size_t p = 0; p < primitives.size(); ++p)
        if (!plan_primitive(primitives[p], group, Where::of_primitive(table_, user, original, p))) return false;
    return true;
}

size_t Baker::group_of(const mat4& m) {
    auto [it, added] = groups_.try_emplace(key_of(m), transforms_.size());
    if (added) transforms_.push_back(vertex_transform(m));
    return it->second;
}

// obj[key] as the index of an accessor that is an object (a planned accessor copies it).
// `where` names obj[key].
std::optional<size_t> Baker::index_member(const json& obj, const std::string& key, const Where& where) {
    const json& v = obj[key];
    auto accessors = std::as_const(doc_.json).find("accessors");
    if (!v.is_number_unsigned() || accessors == doc_.json.cend() || !accessors->is_array() ||
        v.get<uint64_t>() >= accessors->size()) {
        fail(where.text() + ": not an accessor index");
        return std::nullopt;
    }
    if (!(*accessors)[v.get<size_t>()].is_object()) {
        fail(accessor_label(v.get<size_t>()) + ": not an object");
        return std::nullopt;
    }
    return v.get<size_t>();
}

bool Baker::plan_primitive(json& prim, size_t group, const Where& where) {
    // Each member looked up once: the accessors planned below touch no primitive.
    const auto attributes_it = prim.is_object() ? prim.find("attributes"sv) : prim.end();
    if (attributes_it == prim.end() || !attributes_it->is_object())
        return fail(where.text() + ": attributes are required");
    const auto extensions = prim.find("extensions"sv);
    const bool draco = extensions != prim.end() && extensions->is_object() &&
                       extensions->contains("KHR_draco_mesh_compression"sv);
    json& attributes = *attributes_it;
    // Bases of the target deltas, as the primitive had them before this bake.
    std::optional<size_t> base_normal, base_tangent, position;
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
        if (it.key() != "POSITION" && it.key() != "NORMAL" && it.key() != "TANGENT") continue;
        std::optional<size_t> index = index_member(attributes, it.key(), where.attribute(it.key()));
        if (!index) return false;
        (it.key() == "NORMAL" ? base_normal : it.key() == "TANGENT" ? base_tangent : position) = index;
    }
    if (const auto targets = prim.find("targets"sv); targets != prim.end()) {
        if (!targets->is_array()) return fail(where.member("targets").text() + ": not an array");
        for (size_t k = 0; k < targets->size(); ++k) {
            json& target = (*targets)[k];
            if (!target.is_object()) return fail(where.in_target(k).text() + ": not an object");
            for (auto it = target.begin(); it != target.end(); ++it) {
                Role role;
                if (!role_of(it.key(), true, role)) continue;
                std::optional<size_t> index = index_member(target, it.key(), where.in_target(k, it.key()));
                if (!index) return false;
                const std::optional<size_t>& base_of = role == Role::normal_delta ? base_normal : base_tangent;
                const int64_t base = role != Role::position_delta && base_of ? static_cast<int64_t>(*base_of) : -1;
                it.value() = transformed(*index, role, base, group, where.in_target(k, it.key()));
            }
        }
    }
    bool compressed = false;  // data of the primitive's that lies in a compressed view
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
        Role role;
        if (!role_of(it.key(), false, role)) continue;
        const size_t source = it.value().get<size_t>();
        it.value() = transformed(source, role, -1, group, where.attribute(it.key()));
        const std::optional<AccessorLayout>& layout = layouts_.at(source);
        compressed = compressed || (layout && layout->decoded);
    }
    const std::optional<size_t> indices_before =
        prim.contains("indices"sv) && prim["indices"sv].is_number_unsigned() ? std::optional(prim["indices"sv].get<size_t>())
                                                                             : std::nullopt;
    if (transforms_[group].det < 0.0 && !reverse_faces(prim, position, where)) return false;
    if (draco && !make_plain(prim, attributes, indices_before, where)) return false;
    if (draco || compressed) decompressed_.insert({where.mesh, where.primitive});
    return true;
}

// A Draco primitive baked: every accessor it has becomes a plain one (those the bake
// did not transform are copied as they are), and it loses the extension, so that what
// it draws no longer depends on the Draco mesh (which primitives that keep their
// transform may still use).
bool Baker::make_plain(json& prim, json& attributes, std::optional<size_t> indices_before, const Where& where) {
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
        Role role;
        if (role_of(it.key(), false, role)) continue;
        std::optional<size_t> index = index_member(attributes, it.key(), where.attribute(it.key()));
        if (!index) return false;
        // Group 0 for every copy: its transform is not applied, and one copy serves all.
        it.value() = transformed(*index, Role::copy, -1, 0, where.attribute(it.key()));
    }
    if (indices_before && prim["indices"sv].get<size_t>() == *indices_before) {
        std::optional<size_t> indices = index_member(prim, "indices", where.member("indices"));
        if (!indices) return false;
        prim["indices"sv] = copied_indices(*indices, prim, where);
    }
    json& extensions = prim["extensions"sv];
    extensions.erase("KHR_draco_mesh_compression");
    if (extensions.empty()) prim.erase("extensions");
    return true;
}

// A plain copy of index accessor `source` (once, whatever the transform).
size_t Baker::copied_indices(size_t source, const json& prim, const Where& where) {
    const PlannedKey key{source, 0, 1, 0};
    if (auto it = planned_indices_.find(key); it != planned_indices_.end()) return it->second;
    Made m;
    m.indices = true;
    m.indexed = true;
    m.reverse = false;
    m.source = source;
    m.mode = prim.contains("mode"sv) && prim["mode"sv].is_number_integer()
                 ? static_cast<int>(std::clamp<int64_t>(prim["mode"sv].get<int64_t>(), -1, 1 << 20))
                 : kModeTriangles;
    m.where = where;
    m.accessor = reserve_accessor(doc_.json["accessors"][source]);
    locate(source);
    made_.push_back(std::move(m));
    return planned_indices_[key] = made_.back().accessor;
}

// A new accessor, like `like` (name, extras, extensions) but for its data members,
// at the end of the accessors; its index.
// The other members are copied one by one (a copy of the whole accessor, bounds
// included, then erasing its data members cost more than the rest of the plan).
size_t Baker::reserve_accessor(const json& like) {
    json made = json::object();
    auto& members = made.get_ref<json::object_t&>();
    members.reserve(like.size());
    for (auto it = like.begin(); it != like.end(); ++it)
        if (!is_data_member(it.key())) members.emplace_back(it.key(), it.value());  // keys of an object: no repeats
    json& accessors = doc_.json["accessors"];
    accessors.push_back(std::move(made));
    return accessors.size() - 1;
}

// The accessor that will hold `source` transformed for `role` under group `group`;
// planned once per (source, role, base, group) and shared by every primitive that asks
// for it.
size_t Baker::transformed(size_t source, Role role, int64_t base, size_t group, const Where& where) {
    const PlannedKey key{source, static_cast<int>(role), base, group};
    if (auto it = planned_.find(key); it != planned_.end()) return it->second;
    Made m;
    m.accessor = reserve_accessor(doc_.json["accessors"][source]);
    locate(source);
    if (base >= 0) locate(static_cast<size_t>(base));
    m.where = where;
    m.source = source;
    m.role = role;
    m.base = base;
    m.group = group;
    made_.push_back(std::move(m));
    return planned_[key] = made_.back().accessor;
}

// Where the float path will read accessor `index`, found once however many transforms
// it is made under (100,000 nodes may draw one mesh): nullopt when it does not check
// out, which the whole path then reports in its own words.
void Baker::locate(size_t index) {
    if (layouts_.count(index)) return;
    std::string unused;
    layouts_.emplace(index, accessor_layout(doc_, buffers_, index, unused));
}

// Under a negative determinant every face turns inside out: reverse it in the data.
bool Baker::reverse_faces(json& prim, std::optional<size_t> position, const Where& where) {
    auto mode_it = prim.find("mode"sv);
    if (mode_it != prim.end() && !mode_it->is_number_integer())
        return fail(where.member("mode").text() + ": not an integer");
    const int mode = mode_it == prim.end()
                         ? kModeTriangles
                         : static_cast<int>(std::clamp<int64_t>(mode_it->get<int64_t>(), -1, 1 << 20));
    if (!is_triangle_mode(mode)) return true;
    Made m;
    m.indices = true;
    m.mode = mode;
    m.where = where;
    if (prim.contains("indices"sv)) {
        std::optional<size_t> indices = index_member(prim, "indices", where.member("indices"));
        if (!indices) return false;
        m.indexed = true;
        m.source = *indices;
    } else {
        if (!position) return fail(where.text() + ": a primitive without indices needs POSITION");
        m.count = declared_count(std::as_const(doc_.json)["accessors"][*position]);
    }
    // An indexed primitive by its indices accessor, a non-indexed one by its count.
    const PlannedKey key{m.indexed ? m.source : m.count, m.indexed ? mode : -mode, 0, 0};
    auto it = planned_indices_.find(key);
    if (it == planned_indices_.end()) {
        m.accessor = m.indexed ? reserve_accessor(doc_.json["accessors"][m.source]) : reserve_accessor(json::object());
        it = planned_indices_.emplace(key, m.accessor).first;
        made_.push_back(std::move(m));
    }
    prim["indices"sv] = it->second;
    if (prim.contains("mode"sv)) prim["mode"sv] = static_cast<uint64_t>(kModeTriangles);
    ++r_.primitives_reversed;
    return true;
}

}  // namespace shrt::bake
