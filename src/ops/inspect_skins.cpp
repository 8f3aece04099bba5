#include "ops/inspect_skins.hpp"

#include <cmath>

#include "gltf/accessor.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "ops/lint_input.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

double largest_difference(const mat4& a, const mat4& b) {
    double out = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) {
            const double d = std::fabs(a[c][r] - b[c][r]);
            if (d > out || std::isnan(d)) out = d;
            if (std::isnan(out)) return out;
        }
    return out;
}

// One skin, or the reason it cannot be read.
std::optional<Skin> read_skin(const Document& doc, BufferCache& buffers, const NodeTable& nodes, const NodeGraph& graph,
                              const std::vector<std::optional<mat4>>& world, int index, const json& entry,
                              SkinError& error) {
    const std::string at = "skins[" + std::to_string(index) + "]";
    error.skin = index;
    using Kind = SkinError::Kind;
    auto fail = [&](std::string message, Kind kind = Kind::skin) {
        error.message = std::move(message);
        error.kind = kind;
        return std::nullopt;
    };
    if (!entry.is_object()) return fail(at + ": not an object");
    Skin skin;
    skin.index = index;
    if (auto n = entry.find("name"); n != entry.end() && n->is_string()) skin.name = n->get<std::string>();
    if (auto s = entry.find("skeleton"); s != entry.end() && s->is_number_unsigned() && s->get<uint64_t>() < nodes.nodes.size())
        skin.skeleton = static_cast<int>(s->get<uint64_t>());
    auto joints = entry.find("joints");
    if (joints == entry.end() || !joints->is_array() || joints->empty())
        return fail(at + ".joints: expected an array of node indices, at least one");
    const size_t count = nodes.nodes.size();
    for (size_t j = 0; j < joints->size(); ++j) {
        const json& v = (*joints)[j];
        const std::string jat = at + ".joints[" + std::to_string(j) + "]: ";
        if (!v.is_number_unsigned() || v.get<uint64_t>() >= count)
            return fail(jat + dump_json(v, -1, JsonZero::keep_sign) + " is not a node index (the file has " + std::to_string(count) + " node" +
                        (count == 1 ? "" : "s") + ")");
        const int node = static_cast<int>(v.get<uint64_t>());
        if (!world[node])
            return fail(jat + node_label(node, nodes.nodes[node].name) +
                        (graph.in_cycle[node] ? " is in a cycle, or below one"
                                              : " has no world transform (its transform or an ancestor's cannot be read)"));
        SkinJoint joint;
        joint.joint = static_cast<int>(j);
        joint.node = node;
        joint.name = nodes.nodes[node].name;
        joint.world = *world[node];
        skin.joints.push_back(std::move(joint));
    }
    if (auto ibm = entry.find("inverseBindMatrices"); ibm != entry.end()) {
        const std::string iat = at + ".inverseBindMatrices: ";
        if (!ibm->is_number_unsigned()) return fail(iat + dump_json(*ibm, -1, JsonZero::keep_sign) + " is not an accessor index", Kind::accessor);
        const size_t accessor = ibm->get<uint64_t>();
        skin.inverse_binds = static_cast<int>(accessor);
        std::string why;
        std::optional<AccessorData> data = read_accessor(doc, buffers, accessor, why);
        if (!data) return fail(iat + why, Kind::accessor);
        const std::string name = "accessors[" + std::to_string(accessor) + "]";
        if (data->components != 16 || data->component_type != 5126)
            return fail(iat + name + " is not MAT4 of floats (glTF 2.0 §5.28)", Kind::accessor);
        if (data->count < skin.joints.size())
            return fail(iat + name + " has " + std::to_string(data->count) + " matri" + (data->count == 1 ? "x" : "ces") +
                            " for " + std::to_string(skin.joints.size()) + " joints",
                        Kind::accessor);
        size_t bad = 0, first = 0;
        for (size_t j = 0; j < skin.joints.size(); ++j) {
            mat4& m = skin.joints[j].inverse_bind;
            bool finite = true;
            for (int k = 0; k < 16; ++k) finite = std::isfinite(m[k / 4][k % 4] = data->values[j * 16 + k]) && finite;
            if (!finite && bad++ == 0) first = j;
        }
        if (bad)
            return fail(iat + name + ": " + std::to_string(bad) + " of " + std::to_string(skin.joints.size()) +
                            " matrices hold NaN or infinity (first: matrix " + std::to_string(first) + ")",
                        Kind::non_finite);
    }
    const mat4 reference = skin.joints[0].world * skin.joints[0].inverse_bind;
    for (SkinJoint& joint : skin.joints)
        joint.bind_pose_error = largest_difference(joint.world * joint.inverse_bind, reference);
    skin.joints[0].bind_pose_error = 0.0;
    return skin;
}

}  // namespace

SkinRead read_skins(const Document& doc, const NodeTable& nodes, const NodeGraph& graph,
                    const std::vector<std::optional<mat4>>& world) {
    SkinRead out;
    auto skins = doc.json.find("skins");
    if (skins == doc.json.end() || !skins->is_array()) return out;
    BufferCache buffers(doc);
    for (size_t i = 0; i < skins->size(); ++i) {
        SkinError error;
        if (std::optional<Skin> skin = read_skin(doc, buffers, nodes, graph, world, static_cast<int>(i), (*skins)[i], error))
            out.skins.push_back(std::move(*skin));
        else
            out.errors.push_back(std::move(error));
    }
    return out;
}

SkinRead read_skins(const Document& doc, const NodeTable& nodes) {
    if (!doc.json.contains("skins")) return {};
    const NodeGraph graph = build_node_graph(nodes);
    std::vector<std::optional<mat4>> local(nodes.nodes.size());
    for (size_t i = 0; i < nodes.nodes.size(); ++i) {
        if (!nodes.nodes[i].is_object) continue;
        std::string why;
        if (std::optional<NodeTransform> t = read_node_transform(nodes.nodes[i], why)) local[i] = t->matrix;
    }
    return read_skins(doc, nodes, graph, world_matrices(graph, local));
}

std::optional<SkinRead> inspect_skins(std::shared_ptr<ByteSource> source, std::string name,
                                      std::filesystem::path base_dir, const LoadOptions& load, unsigned threads,
                                      std::optional<ContainerFormat>& format, std::string& error) {
    std::optional<LintInput> input = load_for_lint(std::move(source), std::move(name), std::move(base_dir), load, threads, error);
    if (!input) return std::nullopt;
    format = input->doc.format;
    return read_skins(input->doc, input->nodes);
}

}  // namespace shrt
