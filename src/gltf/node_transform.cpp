#include "gltf/node_transform.hpp"

#include <algorithm>
#include <cmath>

#include "math/compose.hpp"
#include "math/quaternion.hpp"
#include "math/svd3.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

template <size_t N>
bool read_numbers(const NumberMember<N>& member, const char* key, double* out, bool& present, std::string& error) {
    present = member.shape != NumberMember<N>::Shape::absent;
    if (!present) return true;
    if (member.shape == NumberMember<N>::Shape::wrong) {
        error = std::string(key) + ": expected an array of " + std::to_string(N) + " numbers";
        return false;
    }
    if (member.bad >= 0) {
        error = std::string(key) + "[" + std::to_string(member.bad) + "]: " +
                (member.bad_is_number ? "not finite" : "not a number");
        return false;
    }
    std::copy(member.values.begin(), member.values.end(), out);
    return true;
}

}  // namespace

std::string_view transform_source_name(TransformSource source) {
    switch (source) {
        case TransformSource::matrix: return "matrix";
        case TransformSource::trs: return "trs";
        case TransformSource::none: return "none";
    }
    return "none";
}

std::optional<NodeTransform> read_node_transform(const json& node, std::string& error) {
    return read_node_transform(transform_members_from_json(node), error);
}

std::optional<NodeTransform> read_node_transform(const NodeRecord& node, std::string& error) {
    NodeTransform t;
    double m[16], tr[3], r[4], s[3];
    bool has_t = false, has_r = false, has_s = false;
    if (!read_numbers(node.matrix, "matrix", m, t.has_matrix, error) ||
        !read_numbers(node.translation, "translation", tr, has_t, error) ||
        !read_numbers(node.rotation, "rotation", r, has_r, error) || !read_numbers(node.scale, "scale", s, has_s, error))
        return std::nullopt;
    t.has_trs = has_t || has_r || has_s;
    if (has_t) t.translation = vec3(tr[0], tr[1], tr[2]);
    if (has_r) t.rotation = quat(r[3], r[0], r[1], r[2]);
    if (has_s) t.scale = vec3(s[0], s[1], s[2]);
    if (t.has_matrix) {
        t.source = TransformSource::matrix;
        for (int i = 0; i < 16; ++i) t.matrix[i / 4][i % 4] = m[i];  // column-major, as glTF
    } else if (t.has_trs) {
        t.source = TransformSource::trs;
        if (has_r && t.rotation == quat(0, 0, 0, 0)) {
            error = "rotation: zero quaternion";
            return std::nullopt;
        }
        t.matrix = compose(t.translation, matrix_from_quaternion(t.rotation), Shear{}, t.scale);
    }
    return t;
}

namespace {
// + 0.0 turns -0 into 0.
json vec_json(const vec3& v) { return json::array({v.x + 0.0, v.y + 0.0, v.z + 0.0}); }
}  // namespace

json quaternion_json(const quat& q) { return json::array({q.x + 0.0, q.y + 0.0, q.z + 0.0, q.w + 0.0}); }

json trs_members(const vec3& t, const quat& q, const vec3& s) {
    json m = json::object();
    if (t != vec3(0.0)) m["translation"] = vec_json(t);
    if (q != quat(1, 0, 0, 0)) m["rotation"] = quaternion_json(q);
    if (s != vec3(1.0)) m["scale"] = vec_json(s);
    return m;
}

ShearSplit split_shear(const mat4& m) {
    Svd3 svd = svd3(linear_part(m));
    return {trs_members(translation_part(m), quaternion_from_matrix(svd.u), svd.sigma),
            trs_members(vec3(0.0), quaternion_from_matrix(glm::transpose(svd.v)), vec3(1.0))};
}

namespace {

bool is_transform_member(const std::string& key) {
    return key == "matrix" || key == "translation" || key == "rotation" || key == "scale";
}

}  // namespace

void clear_transform(json& node) {
    // The members are nearly always in one run (a matrix, or T, R and S together): one
    // erase of the run moves the members after it once. ordered_json moves them by
    // copying their keys, so erasing member by member would move them for each.
    auto& members = node.get_ref<json::object_t&>();
    auto first = std::find_if(members.begin(), members.end(), [](const auto& m) { return is_transform_member(m.first); });
    auto last = std::find_if(first, members.end(), [](const auto& m) { return !is_transform_member(m.first); });
    if (std::none_of(last, members.end(), [](const auto& m) { return is_transform_member(m.first); })) {
        if (first != last) members.erase(first, last);
        return;
    }
    node = with_transform(std::move(node), json::object());
}

json with_transform(json node, const json& transform) {
    json out = json::object();
    bool placed = false;
    for (auto it = node.begin(); it != node.end(); ++it) {
        if (is_transform_member(it.key())) {
            if (!placed)
                for (auto t = transform.begin(); t != transform.end(); ++t) out[t.key()] = t.value();
            placed = true;
            continue;
        }
        out[it.key()] = std::move(it.value());
    }
    if (!placed)
        for (auto t = transform.begin(); t != transform.end(); ++t) out[t.key()] = t.value();
    return out;
}

json matrix_json(const mat4& m) {
    json a = json::array();
    for (int i = 0; i < 16; ++i) a.push_back(m[i / 4][i % 4] + 0.0);
    return a;
}

}  // namespace shrt
