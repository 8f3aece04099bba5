#include "ops/lint_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "gltf/accessor.hpp"
#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "math/decompose.hpp"
#include "math/euler.hpp"
#include "math/normal_matrix.hpp"
#include "ops/lint_animations.hpp"
#include "ops/lint_collector.hpp"
#include "ops/lint_skins.hpp"
#include "parallel/run_in_order.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

constexpr double kQuaternionTolerance = 5e-6;  // | |q| − 1 |, as glTF-Validator's ROTATION_NON_UNIT

// Where a node is, for its findings: made only when it has one, since most nodes of a
// large file have none.
class NodePlace {
public:
    NodePlace(int index, const NodeRecord& node) : index_(index), node_(node) {}
    const std::string& label() {
        if (label_.empty()) label_ = node_label(index_, node_.name);
        return label_;
    }
    std::string pointer(std::string_view member = {}) const {
        std::string p = "/nodes/";
        append_integer(p, index_);
        return p.append(member);
    }

private:
    int index_;
    const NodeRecord& node_;
    std::string label_;
};

// What every node's checks read.
struct NodeCheckContext {
    const LintPolicy& policy;
    Convention convention;
    std::set<int> animated;
};

// The checks of node i's own transform; `matrix` is left empty when it cannot be read.
void check_local(size_t i, const NodeRecord& node, const NodeCheckContext& k, LintCollector& out, std::optional<mat4>& matrix,
                 char& sheared) {
    if (!node.is_object) return;
    NodePlace at(static_cast<int>(i), node);
    std::string why;
    const std::optional<NodeTransform> local = read_node_transform(node, why);
    if (!local) {
        bool finite = why.find("not finite") == std::string::npos;
        out.add(finite ? "invalid-transform" : "non-finite", at.label(), at.pointer(), why);
        return;
    }
    const NodeTransform& t = *local;
    matrix = t.matrix;
    if (t.has_matrix && t.has_trs)
        out.add("matrix-and-trs", at.label(), at.pointer(), "has both matrix and translation/rotation/scale; the matrix is used",
                "shrt rewrite --to trs");
    // What report_transform would give lint, without the reconstruction error and the
    // report it does not read.
    const Decomposition d = decompose(t.matrix, k.convention.reflection);
    sheared = d.affine && has_shear(d.shear, k.policy.shear_tolerance);
    if (t.has_matrix) {
        if (!d.affine) {
            out.add("non-affine-matrix", at.label(), at.pointer("/matrix"),
                    "bottom row " + finding_number(d.bottom_row.x) + " " + finding_number(d.bottom_row.y) + " " + finding_number(d.bottom_row.z) + " " +
                        finding_number(d.bottom_row.w) + " is not 0 0 0 1");
            return;
        }
        if (has_shear(d.shear, k.policy.shear_tolerance))
            out.add("matrix-not-trs", at.label(), at.pointer("/matrix"),
                    largest_shear(d.shear) + " exceeds " + finding_number(k.policy.shear_tolerance), "shrt rewrite --shear split");
        if (t.matrix == mat4(1.0))
            out.add("identity-matrix", at.label(), at.pointer("/matrix"), "matrix is the identity", "shrt rewrite --to trs");
        if (k.animated.count(static_cast<int>(i)))
            out.add("animated-node-matrix", at.label(), at.pointer(), "animated, but uses a matrix (animation needs TRS)",
                    "shrt rewrite --to trs");
    }
    if (t.source == TransformSource::trs && node.rotation.shape != NumberMember<4>::Shape::absent) {
        double len = glm::length(t.rotation);
        if (std::fabs(len - 1.0) > kQuaternionTolerance)
            out.add("non-unit-quaternion", at.label(), at.pointer("/rotation"),
                    "rotation length " + format_significant(len, 9) + " is not 1");
    }
    if (d.affine) {
        if (d.determinant < 0.0)
            out.add("reflection", at.label(), at.pointer(), "determinant " + finding_number(d.determinant) + ": mirrored, winding flips");
        if (d.singular) {
            // A small scale under a column that is not negligible is kept as computed
            // (CONVENTIONS §3.5): it is not zero, and the message says what it is.
            const bool zero = d.scale.x == 0.0 || d.scale.y == 0.0 || d.scale.z == 0.0;
            out.add("singular-transform", at.label(), at.pointer(),
                    "scale " + finding_number(d.scale.x) + " " + finding_number(d.scale.y) + " " + finding_number(d.scale.z) +
                        (zero ? " has a zero" : " has one below " + finding_number(kZeroScaleRatio) + " × the largest"));
        }
        else if (!is_uniform_scale(d.scale, k.convention.tolerances.uniform_scale))
            out.add("non-uniform-scale", at.label(), at.pointer(),
                    "scale " + join_significant({std::fabs(d.scale.x), std::fabs(d.scale.y), std::fabs(d.scale.z)}, 6));
        const EulerAngles euler =
            matrix_to_euler(d.rotation, k.policy.order, k.convention.frame, k.convention.gimbal_tolerance);
        if (euler.gimbal_lock && t.source != TransformSource::none)
            out.add("gimbal-lock", at.label(), at.pointer(),
                    "rotation at gimbal lock in " + sequence_name(k.policy.order) + " (middle angle " +
                        finding_number(radians_to_degrees(euler.radians.y)) + " deg)");
    }
}

// Nodes a block, for run_in_order: each block's findings are made on a thread and handed
// on in node order, so that the report is the same whatever the threads.
constexpr size_t kNodesPerBlock = 4096;

// The graph and the world matrices, which the skins' checks read too.
struct NodeWorld {
    NodeGraph graph;
    std::vector<std::optional<mat4>> world;
};

NodeWorld lint_nodes(const NodeTable& table, const json& doc, const LintPolicy& policy, unsigned threads, LintCollector& out) {
    NodeWorld result;
    NodeGraph& graph = result.graph;
    graph = build_node_graph(table);
    for (const std::string& p : graph.problems) out.add("node-graph", "", "/nodes", p);
    const size_t n = table.nodes.size();
    NodeCheckContext k{policy, Convention{}, animated_nodes(doc)};
    k.convention.tolerances.shear = policy.shear_tolerance;

    std::vector<std::optional<mat4>> matrices(n);  // each node's local matrix, if it can be read
    std::vector<char> local_sheared(n, 0);  // not vector<bool>: blocks write their own elements at once
    const size_t blocks = (n + kNodesPerBlock - 1) / kNodesPerBlock;
    std::vector<std::vector<Finding>> found(blocks);
    auto block = [&](size_t b) { return std::make_pair(b * kNodesPerBlock, std::min(n, (b + 1) * kNodesPerBlock)); };
    run_in_order(
        blocks, threads,
        [&](size_t b) {
            LintCollector here = out.for_block(found[b]);
            for (auto [i, end] = block(b); i < end; ++i) check_local(i, table.nodes[i], k, here, matrices[i], local_sheared[i]);
        },
        [](size_t) {});
    out.take(found);

    // World transforms, walking the checked forest only.
    std::vector<std::optional<mat4>>& world = result.world;
    world = world_matrices(graph, matrices);
    // world-shear is reported where shear first appears: a sheared world under an unsheared
    // parent world, the node itself unsheared. Each world matrix is decomposed once, in
    // blocks on the threads, then the findings are made parents before children.
    const bool check_world_shear = out.enabled("world-shear");
    std::vector<char> world_sheared(n, 0);
    std::vector<Shear> world_shear(check_world_shear ? n : 0);
    if (check_world_shear)
        run_in_order(
            blocks, threads,
            [&](size_t b) {
                for (auto [i, end] = block(b); i < end; ++i) {
                    if (!world[i]) continue;
                    Decomposition wd = decompose(*world[i]);
                    world_sheared[i] = wd.affine && has_shear(wd.shear, policy.shear_tolerance);
                    world_shear[i] = wd.shear;
                }
            },
            [](size_t) {});
    for (int i : graph.order) {
        if (!world[i]) continue;
        NodePlace at(i, table.nodes[i]);
        if (table.nodes[i].has_skin && *world[i] != mat4(1.0))
            out.add("skinned-node-transform", at.label(), at.pointer(),
                    "skinned mesh node has a non-identity world transform, which renderers ignore");
        if (!check_world_shear) continue;
        int p = graph.parent[i];
        if (p >= 0 && world_sheared[i] && !local_sheared[i] && !world_sheared[p])
            out.add("world-shear", at.label(), at.pointer(),
                    "world " + largest_shear(world_shear[i]) + " from a non-uniform scale above a rotated node");
    }
    return result;
}

// Every accessor a mesh primitive uses as an attribute, with its semantic; morph targets
// are marked, since their NORMAL deltas are not unit vectors.
struct AttributeUse {
    std::string semantic;
    bool target = false;
};

void lint_accessors(const Document& doc, LintCollector& out) {
    std::map<size_t, AttributeUse> uses;
    for (const json& mesh : doc.json.value("meshes", json::array())) {
        if (!mesh.is_object()) continue;
        for (const json& prim : mesh.value("primitives", json::array())) {
            if (!prim.is_object()) continue;
            auto note = [&](const json& attributes, bool target) {
                if (!attributes.is_object()) return;
                for (auto it = attributes.begin(); it != attributes.end(); ++it)
                    if (it->is_number_unsigned()) uses.emplace(it->get<size_t>(), AttributeUse{it.key(), target});
            };
            note(prim.value("attributes", json::object()), false);
            for (const json& t : prim.value("targets", json::array())) note(t, true);
        }
    }
    BufferCache buffers(doc);
    for (const auto& [index, use] : uses) {
        const std::string label = "accessor " + std::to_string(index) + " (" + use.semantic + (use.target ? ", morph target" : "") + ")";
        const std::string pointer = "/accessors/" + std::to_string(index);
        if (!out.enabled("non-finite") && !out.enabled("non-unit-normal") && !out.enabled("invalid-tangent-w") &&
            !out.enabled("invalid-accessor"))
            return;
        std::string error;
        std::optional<AccessorData> a = read_accessor(doc, buffers, index, error);
        if (!a) {
            out.add("invalid-accessor", label, pointer, error);
            continue;
        }
        size_t bad = 0, first = 0;
        for (size_t i = 0; i < a->count; ++i)
            for (int k = 0; k < a->components; ++k)
                if (!std::isfinite(a->values[i * a->components + k])) {
                    if (bad++ == 0) first = i;
                    break;
                }
        if (bad)
            out.add("non-finite", label, pointer,
                    std::to_string(bad) + " of " + std::to_string(a->count) + " elements hold NaN or infinity (first: element " +
                        std::to_string(first) + ")");
        if (use.semantic == "NORMAL" && !use.target && a->components == 3) {
            size_t off = 0, worst_at = 0;
            double worst = 0;
            for (size_t i = 0; i < a->count; ++i) {
                const double* v = &a->values[i * 3];
                double dev = std::fabs(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - 1.0);
                if (dev > kNormalTolerance) {
                    ++off;
                    if (dev > worst) worst = dev, worst_at = i;
                }
            }
            if (off)
                out.add("non-unit-normal", label, pointer,
                        std::to_string(off) + " of " + std::to_string(a->count) + " normals are off unit length by more than " +
                            finding_number(kNormalTolerance) + " (worst " + finding_number(worst) + " at element " + std::to_string(worst_at) + ")");
        }
        if (use.semantic == "TANGENT" && !use.target && a->components == 4) {
            size_t badw = 0, at = 0;
            double example = 0;
            for (size_t i = 0; i < a->count; ++i) {
                double w = a->values[i * 4 + 3];
                if (w != 1.0 && w != -1.0) {
                    if (badw++ == 0) at = i, example = w;
                }
            }
            if (badw)
                out.add("invalid-tangent-w", label, pointer,
                        std::to_string(badw) + " of " + std::to_string(a->count) + " tangents have w other than 1 or -1 (w=" +
                            finding_number(example) + " at element " + std::to_string(at) + ")");
        }
    }
}

}  // namespace

std::string_view severity_name(Severity s) {
    switch (s) {
        case Severity::error: return "error";
        case Severity::warning: return "warning";
        case Severity::info: return "info";
    }
    return "error";
}

std::optional<Severity> parse_severity(std::string_view name) {
    if (name == "error") return Severity::error;
    if (name == "warning") return Severity::warning;
    if (name == "info") return Severity::info;
    return std::nullopt;
}

const std::vector<CheckInfo>& all_checks() {
    static const std::vector<CheckInfo> checks = {
        {"matrix-not-trs", Severity::error, "node matrix has shear beyond tolerance", "NODE_MATRIX_NON_TRS"},
        {"non-affine-matrix", Severity::error, "node matrix bottom row is not 0 0 0 1", "NODE_MATRIX_NON_TRS"},
        {"matrix-and-trs", Severity::error, "node has both matrix and TRS", "NODE_MATRIX_TRS"},
        {"animated-node-matrix", Severity::error, "animation targets a node that uses a matrix", ""},
        {"non-unit-quaternion", Severity::error, "rotation not unit length", "ROTATION_NON_UNIT"},
        {"non-finite", Severity::error, "NaN or infinity in a transform or vertex attribute", ""},
        {"node-graph", Severity::error, "cycle or node with several parents", "NODE_LOOP, NODE_PARENT_OVERRIDE"},
        {"invalid-tangent-w", Severity::error, "TANGENT w not +1 or -1", ""},
        {"invalid-transform", Severity::error, "node transform member of the wrong type or size", ""},
        {"invalid-accessor", Severity::error, "vertex attribute data that cannot be read", ""},
        {"invalid-animation", Severity::error, "animation channel, sampler or keys that cannot be read", ""},
        {"non-unit-normal", Severity::warning, "NORMAL length off 1 by more than 1e-3", ""},
        {"reflection", Severity::warning, "negative determinant: mirrored node, winding flips", ""},
        {"singular-transform", Severity::warning, "a zero scale", ""},
        {"skinned-node-transform", Severity::warning, "skinned mesh node with a non-identity transform (ignored by renderers)",
         ""},
        {"world-shear", Severity::warning, "world transform sheared by a non-uniform scale above a rotated child", ""},
        {"identity-matrix", Severity::info, "matrix present but identity", "NODE_MATRIX_DEFAULT"},
        {"non-uniform-scale", Severity::info, "scale differs by axis", ""},
        {"gimbal-lock", Severity::info, "rotation at gimbal lock in the chosen --order", ""},
        {"animation-rotation-hemisphere", Severity::warning, "consecutive LINEAR rotation keys with a negative dot product",
         ""},
        {"animation-rotation-step", Severity::warning, "consecutive LINEAR rotation keys more than 90 deg apart", ""},
        {"animation-gimbal", Severity::info, "a rotation channel passes within 1 deg of gimbal lock of --order", ""},
        {"animation-scale-sign", Severity::warning, "a scale key that is zero or negative", ""},
        {"skin-bind-matrix", Severity::error,
         "inverse bind matrix not affine or singular (error); with shear or a mirror (warning)", ""},
        {"skin-bind-pose", Severity::info,
         "a skin's joints differ in jointWorld * inverseBind at the rest pose (by over 1e-5 x its largest entry)", ""},
        {"index-out-of-range", Severity::error, "OBJ face refers to a vertex that does not exist", ""},
        {"malformed-line", Severity::error, "OBJ statement that does not parse", ""},
    };
    return checks;
}

int check_index(std::string_view id) {
    const auto& checks = all_checks();
    for (size_t i = 0; i < checks.size(); ++i)
        if (checks[i].id == id) return static_cast<int>(i);
    return -1;
}

bool LintPolicy::is_enabled(std::string_view id) const {
    int i = check_index(id);
    return i >= 0 && enabled[i];
}

LintPolicy::LintPolicy() {
    for (const CheckInfo& c : all_checks()) {
        enabled.push_back(true);
        severity.push_back(c.severity);
        severity_set.push_back(false);
    }
}

std::vector<Finding> lint_document(const Document& doc, const LintPolicy& policy) {
    return lint_document(doc, node_table_from_json(doc.json), policy);
}

std::vector<Finding> lint_document(const Document& doc, const NodeTable& nodes, const LintPolicy& policy,
                                   unsigned threads) {
    std::vector<Finding> findings;
    LintCollector out(policy, findings);
    const NodeWorld rest = lint_nodes(nodes, doc.json, policy, threads, out);
    lint_accessors(doc, out);
    lint_animations(doc, nodes, policy, out);
    lint_skins(doc, nodes, rest.graph, rest.world, out);
    return findings;
}

}  // namespace shrt
