#include "ops/lint_skins.hpp"

#include <algorithm>
#include <cmath>

#include "gltf/node_queries.hpp"
#include "math/decompose.hpp"
#include "ops/inspect_skins.hpp"

namespace shrt {
namespace {


std::string joint_label(const Skin& skin, const SkinJoint& j) {
    return "skins[" + std::to_string(skin.index) + "] joints[" + std::to_string(j.joint) + "] " + node_label(j.node, j.name);
}

void check_bind_matrices(const Skin& skin, double shear_tolerance, LintCollector& out) {
    if (!skin.inverse_binds) return;  // identities
    const std::string pointer = "/skins/" + std::to_string(skin.index) + "/inverseBindMatrices";
    for (const SkinJoint& j : skin.joints) {
        const Decomposition d = decompose(j.inverse_bind);
        if (!d.affine) {
            out.add("skin-bind-matrix", Severity::error, joint_label(skin, j), pointer,
                    "inverse bind matrix bottom row " + finding_number(d.bottom_row.x) + " " + finding_number(d.bottom_row.y) + " " +
                        finding_number(d.bottom_row.z) + " " + finding_number(d.bottom_row.w) + " is not 0 0 0 1");
            continue;
        }
        if (d.singular) {
            const bool zero = d.scale.x == 0.0 || d.scale.y == 0.0 || d.scale.z == 0.0;
            out.add("skin-bind-matrix", Severity::error, joint_label(skin, j), pointer,
                    "inverse bind matrix is singular: determinant " + finding_number(d.determinant) + ", scale " + finding_number(d.scale.x) +
                        " " + finding_number(d.scale.y) + " " + finding_number(d.scale.z) +
                        (zero ? " has a zero" : " has one below " + finding_number(kZeroScaleRatio) + " × the largest"));
            continue;
        }
        if (has_shear(d.shear, shear_tolerance))
            out.add("skin-bind-matrix", Severity::warning, joint_label(skin, j), pointer,
                    "inverse bind matrix " + largest_shear(d.shear) + " exceeds " + finding_number(shear_tolerance));
        if (d.determinant < 0.0)
            out.add("skin-bind-matrix", Severity::warning, joint_label(skin, j), pointer,
                    "inverse bind matrix determinant " + finding_number(d.determinant) + ": mirrored");
    }
}

double largest_entry(const mat4& m) {
    double out = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) out = std::max(out, std::fabs(m[c][r]));
    return out;
}

void check_bind_pose(const Skin& skin, LintCollector& out) {
    if (skin.joints.size() < 2) return;
    double scale = 1.0;
    for (const SkinJoint& j : skin.joints) scale = std::max({scale, largest_entry(j.world), largest_entry(j.inverse_bind)});
    const double tolerance = kBindPoseTolerance * scale;
    if (!std::isfinite(tolerance)) return;  // world matrices beyond double's range: nothing to judge by
    size_t differ = 0;
    const SkinJoint* worst = nullptr;
    for (const SkinJoint& j : skin.joints) {
        if (!(j.bind_pose_error <= tolerance)) {  // NaN too
            ++differ;
            if (!worst || j.bind_pose_error > worst->bind_pose_error || std::isnan(j.bind_pose_error)) worst = &j;
        }
    }
    if (!differ) return;
    const std::string at = "skins[" + std::to_string(skin.index) + "]";
    out.add("skin-bind-pose", at, "/skins/" + std::to_string(skin.index),
            std::to_string(differ) + " of " + std::to_string(skin.joints.size()) +
                " joints differ from joints[0] in jointWorld · inverseBind by more than " + finding_number(tolerance) + " (worst " +
                finding_number(worst->bind_pose_error) + " at joints[" + std::to_string(worst->joint) + "] " +
                node_label(worst->node, worst->name) + ")");
}

}  // namespace

void lint_skins(const Document& doc, const NodeTable& nodes, const NodeGraph& graph,
                const std::vector<std::optional<mat4>>& world, LintCollector& out) {
    if (!out.enabled("skin-bind-matrix") && !out.enabled("skin-bind-pose") && !out.enabled("invalid-accessor") &&
        !out.enabled("non-finite"))
        return;
    if (!doc.json.contains("skins")) return;
    const SkinRead read = read_skins(doc, nodes, graph, world);
    for (const SkinError& e : read.errors)
        if (e.kind != SkinError::Kind::skin) {
            // The location names the skin: the message goes on from its member.
            std::string at = "skins[" + std::to_string(e.skin) + "]";
            std::string message = e.message.rfind(at + ".", 0) == 0 ? e.message.substr(at.size() + 1) : e.message;
            out.add(e.kind == SkinError::Kind::accessor ? "invalid-accessor" : "non-finite", std::move(at), "/skins/" + std::to_string(e.skin) + "/inverseBindMatrices",
                    std::move(message));
        }
    for (const Skin& skin : read.skins) {
        check_bind_matrices(skin, out.shear_tolerance(), out);
        check_bind_pose(skin, out);
    }
}

}  // namespace shrt
