#include "report/inspect_output.hpp"

#include "report/transform_cells.hpp"
#include "text/number_text.hpp"
#include "text/printable.hpp"
#include "text/table.hpp"
#include "text/transform_json.hpp"

namespace shrt {
namespace {

Table node_table(const Convention& c) {
    std::vector<std::string> header = {"node", "name", "parent", "source"};
    append_transform_headers(header, c);
    return Table(std::move(header), {true, false, true});
}

void node_row(Table& t, const NodeEntry& e, const TransformReport& r, const InspectOutput& out) {
    append_integer(t.cell_text(), e.index), t.end_cell();
    t.cell(e.name ? printable(*e.name) : "-");
    if (e.parent >= 0)
        append_integer(t.cell_text(), e.parent), t.end_cell();
    else
        t.cell("-");
    t.cell(transform_source_name(e.source));
    transform_cells(t, r, out.convention, out.digits);
    t.end_row();
}

// index, name, parent, source, the transform's members, world: the members of a node's
// JSON object, shared by json and jsonl.
void write_node_members(JsonWriter& w, const NodeEntry& e, const InspectOutput& out) {
    w.key("index").value(e.index);
    if (e.name)
        w.key("name").value(*e.name);
    else
        w.key("name").null();
    if (e.parent >= 0)
        w.key("parent").value(e.parent);
    else
        w.key("parent").null();
    w.key("source").value(transform_source_name(e.source));
    write_transform_json(w, e.local, out.convention);
    if (!out.world) return;
    w.key("world");
    if (e.has_world) {
        w.begin_object();
        write_transform_json(w, e.world, out.convention);
        w.end_object();
    } else {
        w.null();
    }
}

// "errors": [...] when there are any.
void write_errors(JsonWriter& w, const std::vector<std::string>& errors) {
    if (errors.empty()) return;
    w.key("errors").begin_array(true);
    for (const std::string& e : errors) w.value(e);
    w.end_array();
}

void write_point(JsonWriter& w, const vec3& p) {
    w.begin_array(true);
    for (int i = 0; i < 3; ++i) w.value(p[i]);
    w.end_array();
}

}  // namespace

void write_file_and_format(JsonWriter& w, std::string_view file, std::string_view format) {
    w.key("file").value(file);
    if (format.empty())
        w.key("format").null();
    else
        w.key("format").value(format);
}

void write_file_members(JsonWriter& w, std::string_view file, std::string_view format, const Convention& convention,
                        const std::vector<std::string>& errors) {
    w.key("file").value(file);
    w.key("format").value(format);
    w.key("convention");
    write_convention_json(w, convention);
    write_errors(w, errors);
}

InspectReport::InspectReport(const InspectOutput& settings, OutputBuffer& out)
    : settings_(settings), out_(out), document_(out.text(), 2) {}

void begin_files_document(JsonWriter& w) {
    w.begin_object();
    w.key("shrt").value(SHRT_VERSION);
    w.key("files").begin_array(false);
}

void end_files_document(JsonWriter& w) {
    w.end_array();
    w.end_object();
    w.out() += '\n';
}

void InspectReport::begin() {
    if (settings_.format == InspectFormat::json) begin_files_document(document_);
}

bool InspectReport::fits(const InspectedFile& file) {
    if (settings_.format != InspectFormat::csv) return true;
    const CsvTable table = file.format == "obj" ? CsvTable::obj : CsvTable::nodes;
    if (csv_table_ == CsvTable::none) {
        csv_table_ = table;
        csv_header(table == CsvTable::obj);
    }
    return table == csv_table_ || (!file.result && !file.obj);  // no rows fit anywhere
}

void InspectReport::csv_header(bool obj) {
    std::string& line = out_.text();
    if (obj) {
        line += "file,index,statement,name,vertices,normals,faces,non_unit_normals,min_x,min_y,min_z,max_x,max_y,max_z\n";
        return;
    }
    line += "file,index,name,parent,source";
    csv_columns(line, settings_.convention, "");
    if (settings_.world) csv_columns(line, settings_.convention, "world_");
    line += '\n';
}

void InspectReport::add(const InspectedFile& file) {
    if (has_rows(file)) {
        // The rows in pieces, handed on between them.
        constexpr size_t kPiece = 256;
        begin_rows(file);
        for (size_t first = 0; first < file.result->size(); first += kPiece) {
            const size_t last = std::min(first + kPiece, file.result->size());
            rows(file, first, last, out_.text());
            file.result->done_before(last);
            out_.flush_if_full();
        }
        end_rows(file);
    } else if (file.obj) {
        if (settings_.format == InspectFormat::text) add_obj_text(file);
        if (settings_.format == InspectFormat::json) add_json(file);
        if (settings_.format == InspectFormat::jsonl) add_jsonl(file);
        if (settings_.format == InspectFormat::csv) add_obj_csv(file);
    } else {
        switch (settings_.format) {
            case InspectFormat::text: add_text(file); break;
            case InspectFormat::json: add_json(file); break;
            case InspectFormat::jsonl: add_jsonl(file); break;
            case InspectFormat::csv: break;  // an unreadable file has no rows
        }
    }
    out_.flush_if_full();
}

bool InspectReport::has_rows(const InspectedFile& file) const {
    return file.result && settings_.format != InspectFormat::text;
}

void InspectReport::begin_rows(const InspectedFile& file) {
    switch (settings_.format) {
        case InspectFormat::json: {
            JsonWriter& w = document_;
            w.begin_object();
            write_file_members(w, file.file, file.format, settings_.convention, file.result->errors);
            w.key("nodes").begin_array(false);
            break;
        }
        case InspectFormat::jsonl: {  // the same convention on every line: rendered once
            row_prefix_.clear();
            JsonWriter c(row_prefix_);
            write_convention_json(c, settings_.convention);
            break;
        }
        case InspectFormat::csv:
            row_prefix_.clear();
            append_csv_field(row_prefix_, file.file);
            break;
        case InspectFormat::text: break;
    }
}

void InspectReport::rows(const InspectedFile& file, size_t first, size_t last, std::string& text) const {
    NodeEntry e;
    JsonWriter json(text, 2, document_.depth(), first);  // json: inside "nodes", `first` written
    for (size_t k = first; k < last; ++k) {
        file.result->entry(k, e);
        if (settings_.format == InspectFormat::json) {
            json.begin_object();
            write_node_members(json, e, settings_);
            json.end_object();
        } else if (settings_.format == InspectFormat::jsonl) {
            JsonWriter w(text);
            w.begin_object();
            w.key("file").value(file.file);
            w.key("format").value(file.format);
            w.key("convention").raw(row_prefix_);
            write_node_members(w, e, settings_);
            w.end_object();
            text += '\n';
        } else {
            text += row_prefix_;
            text += ',';
            append_integer(text, e.index);
            text += ',';
            if (e.name) append_csv_field(text, *e.name);
            text += ',';
            if (e.parent >= 0) append_integer(text, e.parent);
            text += ',';
            text += transform_source_name(e.source);
            csv_transform_cells(text, &e.local, settings_.convention);
            if (settings_.world) csv_transform_cells(text, e.has_world ? &e.world : nullptr, settings_.convention);
            text += '\n';
        }
    }
}

void InspectReport::end_rows(const InspectedFile& file) {
    if (settings_.format != InspectFormat::json) return;
    document_.add_items(file.result->size());
    document_.end_array();
    document_.end_object();
}

void InspectReport::finish() {
    if (settings_.format == InspectFormat::json) end_files_document(document_);
}

void InspectReport::cells(const InspectedFile& file, size_t first, size_t last, Table* local, Table* world,
                          NodeSummary* summary) const {
    using Transforms = InspectResult::Transforms;
    const Transforms transforms = !world ? Transforms::local : !local ? Transforms::world : Transforms::both;
    NodeEntry e;
    for (size_t k = first; k < last; ++k) {
        file.result->entry(k, e, transforms);
        if (summary) summary->count(e, settings_.convention);
        if (local) node_row(*local, e, e.local, settings_);
        if (world && e.has_world) node_row(*world, e, e.world, settings_);
    }
}

InspectReport::TextBlock InspectReport::text_block(const InspectedFile& file, size_t first, size_t last) const {
    TextBlock b{first, last, node_table(settings_.convention), node_table(settings_.convention), {}, {}, {}, true};
    cells(file, first, last, &b.local, settings_.world ? &b.world : nullptr, &b.summary);
    b.local_widths = b.local.header_widths();
    b.local.widen(b.local_widths);
    b.world_widths = b.world.header_widths();
    b.world.widen(b.world_widths);
    return b;
}

bool InspectReport::keep(TextBlock& block, size_t& held) const {
    block.local.shrink_to_fit(), block.world.shrink_to_fit();  // held until the rows are written
    held += block.local.bytes() + block.world.bytes();
    if (held <= settings_.text_cells_held) return true;
    for (Table* t : {&block.local, &block.world}) {
        Table gone = std::move(*t);  // freed: assigning an empty table would keep its text's buffer
        *t = Table();
    }
    block.held = false;
    return false;
}

bool InspectReport::begin_text(const InspectedFile& file, const std::vector<TextBlock>& blocks) {
    NodeSummary s;
    for (const TextBlock& b : blocks) s.add(b.summary);
    std::string& text = out_.text();
    if (!first_text_) text += '\n';
    first_text_ = false;
    text += file.file + " (" + file.format + "): " + std::to_string(s.nodes) + " node" + (s.nodes == 1 ? "" : "s") +
            ", " + std::to_string(s.with_matrix) + " with matrices, " + std::to_string(s.with_shear) + " with shear, " +
            std::to_string(s.mirrored) + " mirrored\n";
    if (s.nodes == 0) return false;
    const Table header = node_table(settings_.convention);
    local_widths_ = world_widths_ = header.header_widths();
    auto widen = [](std::vector<size_t>& widths, const std::vector<size_t>& by) {
        for (size_t c = 0; c < by.size() && c < widths.size(); ++c) widths[c] = std::max(widths[c], by[c]);
    };
    for (const TextBlock& b : blocks) {
        widen(local_widths_, b.local_widths);
        widen(world_widths_, b.world_widths);
    }
    header.format_header(text, "  ", local_widths_);
    return true;
}

size_t InspectReport::text_piece_rows(bool world) const {
    constexpr size_t kPieceBytes = size_t{4} << 20;
    return std::max<size_t>(1, kPieceBytes / Table::row_bytes("  ", world ? world_widths_ : local_widths_));
}

std::vector<InspectReport::TextPiece> InspectReport::text_pieces(const std::vector<TextBlock>& blocks,
                                                                 bool world) const {
    std::vector<TextPiece> pieces;
    const size_t step = text_piece_rows(world);
    for (size_t b = 0; b < blocks.size(); ++b) {
        const TextBlock& block = blocks[b];
        // A block let go is cut by entries: a piece has at most as many rows.
        const size_t first = block.held ? 0 : block.first, last = block.held ? block.rows(world) : block.last;
        for (size_t r = first; r < last; r += step) pieces.push_back({b, r, std::min(last, r + step), !block.held});
    }
    return pieces;
}

void InspectReport::text_piece(const InspectedFile& file, const std::vector<TextBlock>& blocks,
                               const TextPiece& piece, bool world, std::string& text) const {
    const std::vector<size_t>& widths = world ? world_widths_ : local_widths_;
    const TextBlock& block = blocks[piece.block];
    if (!piece.made_again) return (world ? block.world : block.local).format_rows(text, "  ", widths, piece.first, piece.last);
    Table t = node_table(settings_.convention);
    cells(file, piece.first, piece.last, world ? nullptr : &t, world ? &t : nullptr, nullptr);
    t.format_rows(text, "  ", widths);
}

void InspectReport::world_header() {
    std::string& text = out_.text();
    text += "  world transforms:\n";
    node_table(settings_.convention).format_header(text, "  ", world_widths_);
}

void InspectReport::add_text(const InspectedFile& file) {
    if (!file.result) return;
    std::vector<TextBlock> blocks;
    blocks.push_back(text_block(file, 0, file.result->size()));
    if (!begin_text(file, blocks)) return;
    auto rows = [&](bool world) {
        for (const TextPiece& piece : text_pieces(blocks, world)) {
            text_piece(file, blocks, piece, world, out_.text());
            out_.flush_if_full();
        }
    };
    rows(false);
    if (!settings_.world) return;
    world_header();
    rows(true);
}

void InspectReport::add_json(const InspectedFile& file) {
    JsonWriter& w = document_;
    w.begin_object();
    write_file_and_format(w, file.file, file.format);
    if (file.obj) {
        write_errors(w, file.obj->errors);
        w.key("objects").begin_array(false);
        for (size_t k = 0; k < file.obj->entries.size(); ++k) {
            w.begin_object();
            write_obj_entry(w, file.obj->entries[k], k);
            w.end_object();
        }
        w.end_array();
        w.end_object();
        return;
    }
    w.key("error").value(file.error);  // not readable: glTF nodes are rows
    w.end_object();
}

void InspectReport::add_jsonl(const InspectedFile& file) {
    std::string& text = out_.text();
    JsonWriter w(text);
    if (file.obj) {
        for (size_t k = 0; k < file.obj->entries.size(); ++k) {
            w.begin_object();
            w.key("file").value(file.file);
            w.key("format").value(file.format);
            write_obj_entry(w, file.obj->entries[k], k);
            w.end_object();
            text += '\n';
        }
        return;
    }
    w.begin_object();  // not readable: glTF nodes are rows
    w.key("file").value(file.file);
    w.key("error").value(file.error);
    w.end_object();
    text += '\n';
}

void InspectReport::write_obj_entry(JsonWriter& w, const ObjEntry& e, size_t index) {
    w.key("index").value(index);
    const bool named = !e.statement.empty();  // else what comes before the first o or g
    if (named) {
        w.key("statement").value(e.statement);
        w.key("name").value(e.name);
    } else {
        w.key("statement").null();
        w.key("name").null();
    }
    w.key("vertices").value(static_cast<int64_t>(e.vertices));
    w.key("normals").value(static_cast<int64_t>(e.normals));
    w.key("faces").value(static_cast<int64_t>(e.faces));
    w.key("non_unit_normals").value(static_cast<int64_t>(e.non_unit_normals));
    w.key("bounds");
    if (!e.has_bounds) return w.null();
    w.begin_object();
    w.key("min");
    write_point(w, e.min);
    w.key("max");
    write_point(w, e.max);
    w.end_object();
}

void InspectReport::add_obj_text(const InspectedFile& file) {
    const ObjInspection& obj = *file.obj;
    Table t({"entry", "statement", "name", "vertices", "normals", "faces", "non-unit normals", "bounds min",
             "bounds max"},
            {true, false, false, true, true, true, true});
    ObjEntry total;
    auto point = [&](const vec3& p) {
        append_joined(t.cell_text(), {p.x, p.y, p.z}, settings_.digits);
        t.end_cell();
    };
    for (size_t k = 0; k < obj.entries.size(); ++k) {
        const ObjEntry& e = obj.entries[k];
        append_integer(t.cell_text(), static_cast<int64_t>(k)), t.end_cell();
        t.cell(e.statement.empty() ? "-" : e.statement);
        t.cell(e.name.empty() ? "-" : printable(e.name));
        for (uint64_t count : {e.vertices, e.normals, e.faces, e.non_unit_normals})
            append_integer(t.cell_text(), static_cast<int64_t>(count)), t.end_cell();
        if (e.has_bounds)
            point(e.min), point(e.max);
        else
            t.cell("-"), t.cell("-");
        t.end_row();
        total.vertices += e.vertices, total.normals += e.normals, total.faces += e.faces;
        total.non_unit_normals += e.non_unit_normals;
    }
    std::string& text = out_.text();
    if (!first_text_) text += '\n';
    first_text_ = false;
    auto count = [&](uint64_t n, const char* one, const char* many) {
        text += std::to_string(n) + " " + (n == 1 ? one : many);
    };
    text += file.file + " (obj): ";
    count(obj.entries.size(), "object or group", "objects and groups");
    text += ", ";
    count(total.vertices, "vertex", "vertices");
    text += ", ";
    count(total.normals, "normal", "normals");
    text += ", ";
    count(total.faces, "face", "faces");
    text += ", ";
    count(total.non_unit_normals, "normal", "normals");
    text += " not unit length\n";
    if (!obj.entries.empty()) t.format(text, "  ");
}

void InspectReport::add_obj_csv(const InspectedFile& file) {
    std::string& line = out_.text();
    std::string name;
    append_csv_field(name, file.file);
    for (size_t k = 0; k < file.obj->entries.size(); ++k) {
        const ObjEntry& e = file.obj->entries[k];
        line += name;
        line += ',';
        append_integer(line, static_cast<int64_t>(k));
        line += ',';
        line += e.statement;
        line += ',';
        append_csv_field(line, e.name);
        for (uint64_t count : {e.vertices, e.normals, e.faces, e.non_unit_normals}) {
            line += ',';
            append_integer(line, static_cast<int64_t>(count));
        }
        for (const vec3* p : {&e.min, &e.max})
            for (int i = 0; i < 3; ++i) {
                line += ',';
                if (e.has_bounds) append_shortest(line, (*p)[i]);
            }
        line += '\n';
    }
}

}  // namespace shrt
