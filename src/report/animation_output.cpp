#include "report/animation_output.hpp"

#include "gltf/node_queries.hpp"
#include "text/number_text.hpp"
#include "text/printable.hpp"
#include "text/transform_json.hpp"

namespace shrt {
namespace {

Table channel_table() {
    return Table({"animation", "name", "channel", "node", "node name", "path", "interpolation", "keys", "from", "to"},
                 {true, false, true, true, false, false, false, true, true, true});
}

// What a key's value is called in JSON: the path it animates, as a node's member is
// named; "value" for a path glTF does not define.
std::string_view value_key(const std::string& path) {
    for (std::string_view known : {"translation", "rotation", "scale", "weights"})
        if (path == known) return known;
    return "value";
}

bool is_vector_path(const std::string& path) { return path == "translation" || path == "rotation" || path == "scale"; }

void append_numbers(std::string& out, const double* v, int n, int digits) {
    for (int i = 0; i < n; ++i) {
        if (i) out += ' ';
        append_significant(out, v[i], digits);
    }
}

void write_numbers(JsonWriter& w, const double* v, int n) {
    w.begin_array(true);
    for (int i = 0; i < n; ++i) w.value(v[i]);
    w.end_array();
}

}  // namespace

AnimationReport::AnimationReport(const AnimationOutput& settings, OutputBuffer& out)
    : settings_(settings), out_(out), document_(out.text(), 2) {}

void AnimationReport::begin() {
    if (settings_.format == InspectFormat::json) {
        document_.begin_object();
        document_.key("shrt").value(SHRT_VERSION);
        document_.key("files").begin_array(false);
        return;
    }
    if (settings_.format != InspectFormat::csv) return;
    std::string& line = out_.text();
    if (!settings_.keys) {
        line += "file,animation,animation_name,channel,node,node_name,path,interpolation,keys,time_first,time_last\n";
        return;
    }
    line += "file,animation,channel,node,path,interpolation,key,time,component,x,y,z,w";
    for (Sequence seq : settings_.convention.orders)
        for (int i = 1; i <= 3; ++i) line += ",euler_" + sequence_name(seq) + "_" + std::to_string(i);
    line += ",in_x,in_y,in_z,in_w,out_x,out_y,out_z,out_w\n";
}

void AnimationReport::begin_file(const std::string& file, std::string_view format,
                                 const AnimationInspection& inspection) {
    written_ = 0;
    switch (settings_.format) {
        case InspectFormat::text: {
            std::string& t = out_.text();
            if (!first_file_) t += '\n';
            first_file_ = false;
            const size_t n = inspection.channels.size();
            size_t animations = 0;
            if (auto a = inspection.input.doc.json.find("animations"); a != inspection.input.doc.json.end() && a->is_array())
                animations = a->size();
            t += printable(file) + " (" + std::string(format) + "): " + std::to_string(n) +
                 (n == 1 ? " channel in " : " channels in ") + std::to_string(animations) +
                 (animations == 1 ? " animation\n" : " animations\n");
            channels_ = channel_table();
            break;
        }
        case InspectFormat::json: {
            JsonWriter& w = document_;
            w.begin_object();
            write_file_members(w, file, format, settings_.convention, inspection.errors);
            w.key("channels").begin_array(false);
            channels_depth_ = w.depth();
            break;
        }
        case InspectFormat::jsonl: {  // the members every line begins with: rendered once
            line_prefix_.clear();
            JsonWriter w(line_prefix_);
            w.begin_object();
            w.key("file").value(file);
            w.key("format").value(format);
            w.key("convention");
            write_convention_json(w, settings_.convention);
            line_prefix_.erase(0, 1);  // the members without the object's brace
            break;
        }
        case InspectFormat::csv:
            line_prefix_.clear();
            append_csv_field(line_prefix_, file);
            break;
    }
}

void AnimationReport::add(const AnimationInspection& inspection, size_t channel, const ChannelKeys& keys) {
    if (!settings_.keys && settings_.format == InspectFormat::text) {
        table_row(inspection, inspection.channels[channel], keys);
        return;
    }
    std::string text;
    channel_text(inspection, channel, keys, text);
    add_text(text);
}

void AnimationReport::channel_text(const AnimationInspection& inspection, size_t channel, const ChannelKeys& keys,
                                   std::string& text) const {
    const AnimationChannel& c = inspection.channels[channel];
    switch (settings_.format) {
        case InspectFormat::text: keys_text(inspection, c, keys, text); break;
        case InspectFormat::json: {
            // As the channels array's first item: add_text puts the comma before the others.
            JsonWriter w(text, 2, channels_depth_, 0);
            json_channel(w, true, inspection, c, keys);
            break;
        }
        case InspectFormat::jsonl: {
            JsonWriter w(text);  // one writer for every line, each a top-level object
            if (!settings_.keys) {
                w.begin_object();
                w.members(line_prefix_, 3);
                json_channel(w, false, inspection, c, keys);
                w.end_object();
                text += '\n';
                break;
            }
            // What every key's line of this channel begins with, rendered once.
            std::string members = line_prefix_;
            JsonWriter m(members);
            m.begin_object();
            m.key("animation").value(c.animation);
            m.key("channel").value(c.channel);
            if (c.node >= 0)
                m.key("node").value(c.node);
            else
                m.key("node").null();
            m.key("path").value(c.path);
            m.key("interpolation").value(c.interpolation);
            members[line_prefix_.size()] = ',';  // for the brace begin_object wrote
            for (size_t k = 0; k < keys.keys.times.size(); ++k) {
                w.begin_object();
                w.members(members, 8);
                w.key("key").value(k);
                write_key(w, c, keys, k);
                w.end_object();
                text += '\n';
            }
            break;
        }
        case InspectFormat::csv: csv_channel(inspection, c, keys, text); break;
    }
}

void AnimationReport::add_text(std::string_view text) {
    if (settings_.format == InspectFormat::json) {
        if (written_) out_.text() += ',';
        document_.add_items(1);
    }
    ++written_;
    out_.append(text);
    out_.flush_if_full();
}

void AnimationReport::table_row(const AnimationInspection& inspection, const AnimationChannel& c,
                                const ChannelKeys& keys) {
    const int digits = settings_.digits;
    const std::vector<double>& times = keys.keys.times;
    const std::optional<std::string>& node_name = inspection.node_name(c.node);

    Table& t = channels_;
    append_integer(t.cell_text(), static_cast<int64_t>(c.animation)), t.end_cell();
    t.cell(c.animation_name ? printable(*c.animation_name) : "-");
    append_integer(t.cell_text(), static_cast<int64_t>(c.channel)), t.end_cell();
    if (c.node >= 0)
        append_integer(t.cell_text(), c.node), t.end_cell();
    else
        t.cell("-");
    t.cell(node_name ? printable(*node_name) : "-");
    t.cell(printable(c.path));
    t.cell(printable(c.interpolation));
    append_integer(t.cell_text(), static_cast<int64_t>(times.size())), t.end_cell();
    append_significant(t.cell_text(), times.front(), digits), t.end_cell();
    append_significant(t.cell_text(), times.back(), digits), t.end_cell();
    t.end_row();
}

void AnimationReport::keys_text(const AnimationInspection& inspection, const AnimationChannel& c,
                                const ChannelKeys& keys, std::string& out) const {
    const int digits = settings_.digits;
    const std::vector<double>& times = keys.keys.times;
    const std::optional<std::string>& node_name = inspection.node_name(c.node);
    // A heading and a table of keys a channel: the widths of one channel's columns, and
    // nothing held from one channel to the next.
    out += "  animations[" + std::to_string(c.animation) + "]";
    if (c.animation_name) out += " \"" + printable(*c.animation_name) + "\"";
    out += " channels[" + std::to_string(c.channel) + "]: ";
    out += c.node >= 0 ? node_label(c.node, node_name) : std::string("no node");
    out += ", " + printable(c.path) + ", " + printable(c.interpolation) + ", " + std::to_string(times.size()) +
           (times.size() == 1 ? " key\n" : " keys\n");
    const Convention& conv = settings_.convention;
    const bool rotation = c.path == "rotation";
    std::vector<std::string> header = {"key", "time", rotation ? "quaternion xyzw" : "value"};
    if (rotation)
        for (Sequence seq : conv.orders)
            header.push_back("euler " + sequence_name(seq) + (conv.unit == AngleUnit::degrees ? " (deg)" : " (rad)"));
    if (c.cubic()) header.insert(header.end(), {"in-tangent", "out-tangent"});
    Table t(std::move(header), {true, true});
    const int width = keys.keys.width;
    for (size_t k = 0; k < times.size(); ++k) {
        append_integer(t.cell_text(), static_cast<int64_t>(k)), t.end_cell();
        append_significant(t.cell_text(), times[k], digits), t.end_cell();
        append_numbers(t.cell_text(), keys.keys.value(k, c.cubic()), width, digits), t.end_cell();
        if (rotation)
            for (const std::vector<EulerAngles>& curve : keys.euler) {
                const vec3 a = curve[k].radians;
                const double angles[3] = {angle_out(a.x, conv.unit), angle_out(a.y, conv.unit), angle_out(a.z, conv.unit)};
                append_numbers(t.cell_text(), angles, 3, digits), t.end_cell();
            }
        if (c.cubic()) {
            const double* value = keys.keys.value(k, true);
            append_numbers(t.cell_text(), value - width, width, digits), t.end_cell();
            append_numbers(t.cell_text(), value + width, width, digits), t.end_cell();
        }
        t.end_row();
    }
    t.format(out, "    ");
}

void AnimationReport::write_key(JsonWriter& w, const AnimationChannel& c, const ChannelKeys& keys, size_t k) const {
    const int width = keys.keys.width;
    const double* value = keys.keys.value(k, c.cubic());
    w.key("time").value(keys.keys.times[k]);
    w.key(value_key(c.path));
    if (c.path == "rotation") {
        const Convention& conv = settings_.convention;
        w.begin_object();
        w.key("quaternion");
        write_numbers(w, value, 4);
        if (!keys.euler.empty()) {
            w.key("euler").begin_object();
            for (size_t i = 0; i < conv.orders.size(); ++i) {
                const vec3 a = keys.euler[i][k].radians;
                const double angles[3] = {angle_out(a.x, conv.unit), angle_out(a.y, conv.unit), angle_out(a.z, conv.unit)};
                w.key(sequence_name(conv.orders[i]));
                write_numbers(w, angles, 3);
            }
            w.end_object();
        }
        w.end_object();
    } else {
        write_numbers(w, value, width);
    }
    if (c.cubic()) {
        w.key("in_tangent");
        write_numbers(w, value - width, width);
        w.key("out_tangent");
        write_numbers(w, value + width, width);
    }
}

void AnimationReport::json_channel(JsonWriter& w, bool whole, const AnimationInspection& inspection,
                                   const AnimationChannel& c, const ChannelKeys& keys) const {
    const std::vector<double>& times = keys.keys.times;
    if (whole) w.begin_object();
    w.key("animation").value(c.animation);
    if (c.animation_name) w.key("animation_name").value(*c.animation_name);
    w.key("channel").value(c.channel);
    if (c.node >= 0)
        w.key("node").value(c.node);
    else
        w.key("node").null();
    if (const std::optional<std::string>& name = inspection.node_name(c.node)) w.key("node_name").value(*name);
    w.key("path").value(c.path);
    w.key("interpolation").value(c.interpolation);
    w.key("key_count").value(times.size());
    w.key("time");
    const double range[2] = {times.front(), times.back()};
    write_numbers(w, range, 2);
    if (settings_.keys) {
        w.key("keys").begin_array(false);
        for (size_t k = 0; k < times.size(); ++k) {
            w.begin_object();
            write_key(w, c, keys, k);
            w.end_object();
        }
        w.end_array();
    }
    if (whole) w.end_object();
}

void AnimationReport::csv_channel(const AnimationInspection& inspection, const AnimationChannel& c,
                                  const ChannelKeys& keys, std::string& line) const {
    const std::vector<double>& times = keys.keys.times;
    auto num = [](std::string& line, double v) {
        line += ',';
        append_shortest(line, v);
    };
    // file,animation,channel,node,path,interpolation: the fields every key row begins with.
    std::string head = line_prefix_;
    head += ',';
    append_integer(head, static_cast<int64_t>(c.animation));
    if (!settings_.keys) {
        line += head;
        line += ',';
        if (c.animation_name) append_csv_field(line, *c.animation_name);
        line += ',';
        append_integer(line, static_cast<int64_t>(c.channel));
        line += ',';
        if (c.node >= 0) append_integer(line, c.node);
        line += ',';
        if (const std::optional<std::string>& name = inspection.node_name(c.node)) append_csv_field(line, *name);
        line += ',';
        append_csv_field(line, c.path);
        line += ',';
        append_csv_field(line, c.interpolation);
        line += ',';
        append_integer(line, static_cast<int64_t>(times.size()));
        num(line, times.front());
        num(line, times.back());
        line += '\n';
        return;
    }
    head += ',';
    append_integer(head, static_cast<int64_t>(c.channel));
    head += ',';
    if (c.node >= 0) append_integer(head, c.node);
    head += ',';
    append_csv_field(head, c.path);
    head += ',';
    append_csv_field(head, c.interpolation);
    const int width = keys.keys.width;
    const size_t orders = settings_.convention.orders.size();
    const bool vector = is_vector_path(c.path);
    for (size_t k = 0; k < times.size(); ++k) {
        const double* value = keys.keys.value(k, c.cubic());
        // A vector a row (x, y, z, w); a path of any other width (weights), a row a component.
        const int rows = vector ? 1 : width;
        for (int r = 0; r < rows; ++r) {
                line += head;
            line += ',';
            append_integer(line, static_cast<int64_t>(k));
            num(line, times[k]);
            line += ',';
            if (!vector) append_integer(line, r);
            const int first = vector ? 0 : r, count = vector ? width : 1;
            auto cells = [&](const double* v) {
                for (int i = 0; i < 4; ++i)
                    if (i < count)
                        num(line, v[first + i]);
                    else
                        line += ',';
            };
            cells(value);
            for (size_t o = 0; o < orders; ++o)
                for (int i = 0; i < 3; ++i)
                    if (!keys.euler.empty())
                        num(line, angle_out(keys.euler[o][k].radians[i], settings_.convention.unit));
                    else
                        line += ',';
            if (c.cubic()) {
                cells(value - width);
                cells(value + width);
            } else {
                line.append(8, ',');
            }
            line += '\n';
        }
    }
}

void AnimationReport::end_file() {
    if (settings_.format == InspectFormat::json) {
        document_.end_array();
        document_.end_object();
    }
    if (settings_.format == InspectFormat::text && !settings_.keys && channels_.rows()) channels_.format(out_.text(), "  ");
    channels_ = Table();
    out_.flush_if_full();
}

void AnimationReport::unreadable(const std::string& file, std::string_view format, const std::string& error) {
    if (settings_.format == InspectFormat::json) {
        JsonWriter& w = document_;
        w.begin_object();
        write_file_and_format(w, file, format);
        w.key("error").value(error);
        w.end_object();
    }
    if (settings_.format == InspectFormat::jsonl) {
        std::string& t = out_.text();
        JsonWriter w(t);
        w.begin_object();
        w.key("file").value(file);
        w.key("error").value(error);
        w.end_object();
        t += '\n';
    }
}

void AnimationReport::finish() {
    if (settings_.format != InspectFormat::json) return;
    document_.end_array();
    document_.end_object();
    out_.text() += '\n';
}

}  // namespace shrt
