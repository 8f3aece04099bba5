#include "ops/node_rewrite.hpp"

#include "math/decompose.hpp"
#include "math/transform_flags.hpp"
#include "text/number_text.hpp"
#include "text/transform_json.hpp"

namespace shrt {

bool graph_is_sound(const NodeGraph& graph, RewriteResult& result) {
    for (const std::string& p : graph.problems) result.errors.push_back("node-graph: " + p);
    if (graph.problems.empty()) return true;
    result.ok = false;
    return false;
}

std::string shear_text(const Shear& h) {
    return "shear xy=" + format_significant(h.xy, 6) + " xz=" + format_significant(h.xz, 6) +
           " yz=" + format_significant(h.yz, 6);
}

TrsFromMatrix trs_from_matrix(const NodeTransform& t, const std::string& label, const RewriteOptions& options,
                              RewriteResult& result) {
    const Convention& c = options.convention;
    TrsFromMatrix out;
    out.decomposition = decompose(t.matrix, c.reflection);
    const Decomposition& d = out.decomposition;
    if (t.has_trs) result.warnings.push_back(label + ": had both matrix and TRS; the matrix is used");
    if (!d.affine) {
        result.errors.push_back(label + ".matrix: bottom row is not 0 0 0 1");
        result.ok = false;
        out.outcome = TrsOutcome::invalid;
        return out;
    }
    // Representable as TRS: no shear, and a zero scale that loses nothing.
    const double trs_error = error_without_shear(t.matrix, d);
    const bool sheared = has_shear(d.shear, c.tolerances.shear) || trs_error > c.tolerances.shear;
    if (!sheared || options.shear == ShearPolicy::drop) {
        if (sheared)
            result.warnings.push_back(label + ": " + shear_text(d.shear) + " dropped, error " +
                                      format_significant(trs_error, 3));
        out.outcome = TrsOutcome::replace;
        out.members = trs_members(d.translation, d.quaternion, d.scale);
        ++result.changed;
    } else if (options.shear == ShearPolicy::error) {
        result.errors.push_back(label + ": " + shear_text(d.shear) + " cannot be TRS (--shear error)");
        result.ok = false;
        out.outcome = TrsOutcome::refuse;
    } else if (options.shear == ShearPolicy::split) {
        out.outcome = TrsOutcome::split;
    } else {
        result.warnings.push_back(label + ": " + shear_text(d.shear) +
                                  " kept as matrix (--shear split makes it exact TRS)");
        out.outcome = TrsOutcome::keep;
    }
    return out;
}

MatrixFromTrs matrix_from_trs(const NodeTransform& t, bool animated, const std::string& label, const Convention& c,
                              RewriteResult& result) {
    MatrixFromTrs out;
    if (t.has_matrix && t.has_trs) {
        // Invalid both ways (NODE_MATRIX_TRS); the matrix is the one in effect.
        out.outcome = MatrixOutcome::drop_trs;
        result.warnings.push_back(label + ": had both matrix and TRS; the TRS members were removed");
        ++result.changed;
    } else if (t.source == TransformSource::trs) {
        if (animated) {
            out.outcome = MatrixOutcome::keep;
            result.warnings.push_back(label + ": animated, keeps TRS");
        } else if (!is_finite(t.matrix)) {
            out.outcome = MatrixOutcome::keep;
            result.warnings.push_back(label + ": its TRS makes a matrix that is not finite, keeps TRS");
        } else if (decompose(t.matrix, c.reflection).singular) {
            out.outcome = MatrixOutcome::keep;
            result.warnings.push_back(label + ": zero scale, keeps TRS (a singular matrix is not valid glTF)");
        } else {
            out.outcome = MatrixOutcome::replace;
            out.matrix = matrix_json(t.matrix);
            ++result.changed;
        }
    }
    return out;
}

std::optional<nlohmann::ordered_json> extras_with_decomposition(const nlohmann::ordered_json* extras,
                                                                const TransformReport& report, const Convention& c,
                                                                std::vector<std::string>& warnings,
                                                                const std::string& label) {
    if (extras && !extras->is_object()) {
        warnings.push_back(label + ": extras is not an object; decomposition not recorded");
        return std::nullopt;
    }
    nlohmann::ordered_json record = convention_json(c);
    nlohmann::ordered_json full = transform_json(report, c);
    if (full["rotation"].is_object()) record["euler"] = full["rotation"]["euler"];
    record["shear"] = full["shear"];
    nlohmann::ordered_json out = extras ? *extras : nlohmann::ordered_json::object();
    out["shrt"] = std::move(record);
    return out;
}

void move_payload(nlohmann::ordered_json& from, nlohmann::ordered_json& to) {
    for (const char* key : {"mesh", "camera", "skin", "weights", "children"}) {
        if (!from.contains(key)) continue;
        to[key] = from[key];
        from.erase(key);
    }
    if (from.contains("extensions") && from["extensions"].is_object()) {
        nlohmann::ordered_json& ext = from["extensions"];
        for (const char* key : {"KHR_lights_punctual", "EXT_mesh_gpu_instancing"}) {
            if (!ext.contains(key)) continue;
            to["extensions"][key] = ext[key];
            ext.erase(key);
        }
        if (ext.empty()) from.erase("extensions");
    }
}

size_t split_sheared_node(nlohmann::ordered_json& nodes, size_t index, const mat4& m) {
    using json = nlohmann::ordered_json;
    const ShearSplit parts = split_shear(m);
    json child = json::object();
    json& node = nodes[index];
    if (node.contains("name") && node["name"].is_string()) child["name"] = node["name"].get<std::string>() + ".shear";
    for (auto it = parts.inner.begin(); it != parts.inner.end(); ++it) child[it.key()] = it.value();
    move_payload(node, child);
    node = with_transform(node, parts.outer);
    const size_t at = nodes.size();
    node["children"] = json::array({static_cast<uint64_t>(at)});
    nodes.push_back(std::move(child));
    return at;
}

}  // namespace shrt
