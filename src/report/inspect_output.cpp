#include "report/inspect_output.hpp"

#include "text/json_text.hpp"
#include "text/number_text.hpp"
#include "text/table.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;


std::string join(const std::vector<std::string>& words, const char* sep, const char* empty) {
    std::string s;
    for (const std::string& w : words) s += (s.empty() ? "" : sep) + w;
    return s.empty() ? empty : s;
}

std::string angle_label(const Convention& c, Sequence seq) {
    return "euler " + sequence_name(seq) + (c.unit == AngleUnit::degrees ? " (deg)" : " (rad)");
}

// translation … flags, as text cells.
std::vector<std::string> transform_cells(const TransformReport& r, const Convention& c, int digits) {
    const Decomposition& d = r.decomposition;
    std::vector<std::string> cells;
    if (!d.affine) {
        cells.assign(4 + c.orders.size(), "-");
    } else {
        cells.push_back(join_significant({d.translation.x, d.translation.y, d.translation.z}, digits));
        cells.push_back(join_significant({d.quaternion.x, d.quaternion.y, d.quaternion.z, d.quaternion.w}, digits));
        for (const EulerAngles& e : r.euler)
            cells.push_back(join_significant({angle_out(e.radians.x, c.unit), angle_out(e.radians.y, c.unit),
                                  angle_out(e.radians.z, c.unit)},
                                 digits));
        cells.push_back(join_significant({d.scale.x, d.scale.y, d.scale.z}, digits));
        cells.push_back(join_significant({d.shear.xy, d.shear.xz, d.shear.yz}, digits));
    }
    cells.push_back(format_significant(d.determinant, digits));
    cells.push_back(d.affine ? format_significant(r.reconstruction_error, digits) : "-");
    cells.push_back(join(r.flags, ",", "-"));
    return cells;
}

std::vector<std::string> transform_header(const Convention& c) {
    std::vector<std::string> h = {"translation", "quaternion xyzw"};
    for (Sequence seq : c.orders) h.push_back(angle_label(c, seq));
    for (const char* name : {"scale", "shear xy xz yz", "det", "error", "flags"}) h.emplace_back(name);
    return h;
}

Table node_table(const InspectResult& r, const InspectOutput& out, bool world) {
    Table t;
    t.header = {"node", "name", "parent", "source"};
    for (std::string& h : transform_header(out.convention)) t.header.push_back(std::move(h));
    t.right_aligned = {true, false, true};
    for (const NodeEntry& e : r.nodes) {
        if (world && !e.world) continue;
        std::vector<std::string> row = {std::to_string(e.index), e.name.value_or("-"),
                                        e.parent >= 0 ? std::to_string(e.parent) : "-",
                                        std::string(transform_source_name(e.source))};
        for (std::string& cell : transform_cells(world ? *e.world : e.local, out.convention, out.digits))
            row.push_back(std::move(cell));
        t.rows.push_back(std::move(row));
    }
    return t;
}

json node_json(const NodeEntry& e, const InspectOutput& out) {
    json j;
    j["index"] = e.index;
    j["name"] = e.name ? json(*e.name) : json(nullptr);
    j["parent"] = e.parent >= 0 ? json(e.parent) : json(nullptr);
    j["source"] = transform_source_name(e.source);
    json fields = transform_json(e.local, out.convention);
    for (auto& [key, value] : fields.items()) j[key] = std::move(value);
    if (out.world) j["world"] = e.world ? transform_json(*e.world, out.convention) : json(nullptr);
    return j;
}

std::vector<std::string> csv_transform_header(const Convention& c, const std::string& prefix) {
    std::vector<std::string> h;
    for (const char* name : {"tx", "ty", "tz", "qx", "qy", "qz", "qw"}) h.push_back(prefix + name);
    for (Sequence seq : c.orders)
        for (int i = 1; i <= 3; ++i) h.push_back(prefix + "euler_" + sequence_name(seq) + "_" + std::to_string(i));
    for (const char* name : {"sx", "sy", "sz", "shear_xy", "shear_xz", "shear_yz", "determinant",
                             "reconstruction_error", "flags"})
        h.push_back(prefix + name);
    return h;
}

std::vector<std::string> csv_transform_cells(const TransformReport* r, const Convention& c) {
    size_t count = 7 + 3 * c.orders.size() + 9;
    if (!r) return std::vector<std::string>(count);
    const Decomposition& d = r->decomposition;
    std::vector<std::string> cells;
    auto num = [&](double v) { cells.push_back(format_shortest(v)); };
    if (d.affine) {
        for (int i = 0; i < 3; ++i) num(d.translation[i]);
        num(d.quaternion.x), num(d.quaternion.y), num(d.quaternion.z), num(d.quaternion.w);
        for (const EulerAngles& e : r->euler)
            for (int i = 0; i < 3; ++i) num(angle_out(e.radians[i], c.unit));
        for (int i = 0; i < 3; ++i) num(d.scale[i]);
        num(d.shear.xy), num(d.shear.xz), num(d.shear.yz);
    } else {
        cells.resize(7 + 3 * c.orders.size() + 6);
    }
    num(d.determinant);
    if (d.affine)
        num(r->reconstruction_error);
    else
        cells.emplace_back();
    cells.push_back(csv_field(join(r->flags, ";", "")));
    return cells;
}

std::string csv_line(const std::vector<std::string>& cells) {
    std::string line;
    for (size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
    return line + "\n";
}

}  // namespace

std::string inspect_text(const InspectedFile& file, const InspectOutput& out) {
    const InspectResult& r = *file.result;
    const NodeSummary& s = r.summary;
    std::string text = file.file + " (" + file.format + "): " + std::to_string(s.nodes) + " node" +
                       (s.nodes == 1 ? "" : "s") + ", " + std::to_string(s.with_matrix) + " with matrices, " +
                       std::to_string(s.with_shear) + " with shear, " + std::to_string(s.mirrored) + " mirrored\n";
    if (r.nodes.empty()) return text;
    text += format_table(node_table(r, out, false), "  ");
    if (out.world) {
        text += "  world transforms:\n";
        text += format_table(node_table(r, out, true), "  ");
    }
    return text;
}

json inspect_file_json(const InspectedFile& file, const InspectOutput& out) {
    json j;
    j["file"] = file.file;
    j["format"] = file.format.empty() ? json(nullptr) : json(file.format);
    if (!file.result) {
        j["error"] = file.error;
        return j;
    }
    j["convention"] = convention_json(out.convention);
    if (!file.result->errors.empty()) j["errors"] = file.result->errors;
    json nodes = json::array();
    for (const NodeEntry& e : file.result->nodes) nodes.push_back(node_json(e, out));
    j["nodes"] = std::move(nodes);
    return j;
}

std::string inspect_jsonl(const InspectedFile& file, const InspectOutput& out) {
    if (!file.result) {
        json j = {{"file", file.file}, {"error", file.error}};
        return dump_json(j) + "\n";
    }
    std::string text;
    json convention = convention_json(out.convention);
    for (const NodeEntry& e : file.result->nodes) {
        json j;
        j["file"] = file.file;
        j["format"] = file.format;
        j["convention"] = convention;
        json fields = node_json(e, out);
        for (auto& [key, value] : fields.items()) j[key] = std::move(value);
        text += dump_json(j) + "\n";
    }
    return text;
}

std::string inspect_csv_header(const InspectOutput& out) {
    std::vector<std::string> h = {"file", "index", "name", "parent", "source"};
    for (std::string& c : csv_transform_header(out.convention, "")) h.push_back(std::move(c));
    if (out.world)
        for (std::string& c : csv_transform_header(out.convention, "world_")) h.push_back(std::move(c));
    return csv_line(h);
}

std::string inspect_csv_rows(const InspectedFile& file, const InspectOutput& out) {
    if (!file.result) return {};
    std::string text;
    for (const NodeEntry& e : file.result->nodes) {
        std::vector<std::string> row = {csv_field(file.file), std::to_string(e.index), csv_field(e.name.value_or("")),
                                        e.parent >= 0 ? std::to_string(e.parent) : "",
                                        std::string(transform_source_name(e.source))};
        for (std::string& c : csv_transform_cells(&e.local, out.convention)) row.push_back(std::move(c));
        if (out.world)
            for (std::string& c : csv_transform_cells(e.world ? &*e.world : nullptr, out.convention))
                row.push_back(std::move(c));
        text += csv_line(row);
    }
    return text;
}

}  // namespace shrt
