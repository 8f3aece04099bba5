#include "report/skin_output.hpp"

#include <cmath>

#include "report/transform_cells.hpp"
#include "text/number_text.hpp"
#include "text/printable.hpp"
#include "text/transform_json.hpp"

namespace shrt {
namespace {

// "joint", "node", "name", "inverse_bind", "bind_pose_error": a joint's members, shared
// by json and jsonl.
void write_joint_members(JsonWriter& w, const SkinJoint& j, const TransformReport& r, const Convention& c) {
    w.key("joint").value(j.joint);
    w.key("node").value(j.node);
    if (j.name)
        w.key("name").value(*j.name);
    else
        w.key("name").null();
    w.key("inverse_bind");
    w.begin_object();
    write_transform_json(w, r, c);
    w.end_object();
    w.key("bind_pose_error").value(j.bind_pose_error);
}

}  // namespace

SkinReport::SkinReport(const InspectOutput& settings, OutputBuffer& out)
    : settings_(settings), out_(out), document_(out.text(), 2) {}

void SkinReport::begin() {
    if (settings_.format == InspectFormat::json) {
        begin_files_document(document_);
    } else if (settings_.format == InspectFormat::csv) {
        std::string& line = out_.text();
        line += "file,skin,joint,node,name";
        csv_columns(line, settings_.convention, "");
        line += ",bind_pose_error\n";
    }
}

void SkinReport::add(const InspectedSkins& file) {
    switch (settings_.format) {
        case InspectFormat::text: add_text(file); break;
        case InspectFormat::json: add_json(file); break;
        case InspectFormat::jsonl: add_jsonl(file); break;
        case InspectFormat::csv: add_csv(file); break;
    }
    out_.flush_if_full();
}

void SkinReport::finish() {
    if (settings_.format == InspectFormat::json) end_files_document(document_);
}

void SkinReport::add_text(const InspectedSkins& file) {
    if (!file.skins) return;
    const Convention& c = settings_.convention;
    std::vector<std::string> header = {"skin", "joint", "node", "name"};
    append_transform_headers(header, c);
    header.emplace_back("bind error");
    Table t(std::move(header), {true, true, true, false});
    size_t joints = 0, sheared = 0, mirrored = 0;
    double largest = 0.0;
    TransformReport r;
    for (const Skin& skin : file.skins->skins)
        for (const SkinJoint& j : skin.joints) {
            report_transform(j.inverse_bind, c, r);
            ++joints;
            if (r.decomposition.affine && has_shear(r.decomposition.shear, c.tolerances.shear)) ++sheared;
            if (r.decomposition.reflection) ++mirrored;
            if (!(j.bind_pose_error <= largest) && !std::isnan(largest)) largest = j.bind_pose_error;  // NaN stays
            append_integer(t.cell_text(), skin.index), t.end_cell();
            append_integer(t.cell_text(), j.joint), t.end_cell();
            append_integer(t.cell_text(), j.node), t.end_cell();
            t.cell(j.name ? printable(*j.name) : "-");
            transform_cells(t, r, c, settings_.digits);
            append_significant(t.cell_text(), j.bind_pose_error, settings_.digits), t.end_cell();
            t.end_row();
        }
    std::string& text = out_.text();
    if (!first_text_) text += '\n';
    first_text_ = false;
    const size_t skins = file.skins->skins.size();
    text += file.file + " (" + file.format + "): " + std::to_string(skins) + " skin" + (skins == 1 ? "" : "s");
    if (joints == 0) {
        text += '\n';
        return;
    }
    text += ", " + std::to_string(joints) + " joint" + (joints == 1 ? "" : "s") + ", " + std::to_string(sheared) +
            " with shear, " + std::to_string(mirrored) + " mirrored, largest bind pose error ";
    append_significant(text, largest, settings_.digits);
    text += '\n';
    t.format(text, "  ");
}

void SkinReport::add_json(const InspectedSkins& file) {
    JsonWriter& w = document_;
    w.begin_object();
    write_file_and_format(w, file.file, file.format);
    if (!file.skins) {
        w.key("error").value(file.error);
        w.end_object();
        return;
    }
    w.key("convention");
    write_convention_json(w, settings_.convention);
    if (!file.skins->errors.empty()) {
        w.key("errors").begin_array(true);
        for (const SkinError& e : file.skins->errors) w.value(e.message);
        w.end_array();
    }
    w.key("skins").begin_array(false);
    TransformReport r;
    for (const Skin& skin : file.skins->skins) {
        w.begin_object();
        w.key("index").value(skin.index);
        if (skin.name) w.key("name").value(*skin.name);
        w.key("skeleton");
        if (skin.skeleton)
            w.value(*skin.skeleton);
        else
            w.null();
        w.key("joints").begin_array(false);
        for (const SkinJoint& j : skin.joints) {
            report_transform(j.inverse_bind, settings_.convention, r);
            w.begin_object();
            write_joint_members(w, j, r, settings_.convention);
            w.end_object();
        }
        w.end_array();
        w.end_object();
    }
    w.end_array();
    w.end_object();
}

void SkinReport::add_jsonl(const InspectedSkins& file) {
    std::string& text = out_.text();
    if (!file.skins) {
        JsonWriter w(text);
        w.begin_object();
        w.key("file").value(file.file);
        w.key("error").value(file.error);
        w.end_object();
        text += '\n';
        return;
    }
    std::string convention;  // the same on every line: rendered once
    {
        JsonWriter c(convention);
        write_convention_json(c, settings_.convention);
    }
    TransformReport r;
    for (const Skin& skin : file.skins->skins)
        for (const SkinJoint& j : skin.joints) {
            report_transform(j.inverse_bind, settings_.convention, r);
            JsonWriter w(text);
            w.begin_object();
            w.key("file").value(file.file);
            w.key("format").value(file.format);
            w.key("convention").raw(convention);
            w.key("skin").value(skin.index);
            w.key("skin_name");
            if (skin.name)
                w.value(*skin.name);
            else
                w.null();
            write_joint_members(w, j, r, settings_.convention);
            w.end_object();
            text += '\n';
        }
}

void SkinReport::add_csv(const InspectedSkins& file) {
    if (!file.skins) return;
    std::string& line = out_.text();
    std::string name;
    append_csv_field(name, file.file);
    TransformReport r;
    for (const Skin& skin : file.skins->skins)
        for (const SkinJoint& j : skin.joints) {
            report_transform(j.inverse_bind, settings_.convention, r);
            line += name;
            line += ',';
            append_integer(line, skin.index);
            line += ',';
            append_integer(line, j.joint);
            line += ',';
            append_integer(line, j.node);
            line += ',';
            if (j.name) append_csv_field(line, *j.name);
            csv_transform_cells(line, &r, settings_.convention);
            line += ',';
            append_shortest(line, j.bind_pose_error);
            line += '\n';
        }
}

}  // namespace shrt
