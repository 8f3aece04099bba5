// shrt inspect: every node's transform in one or more glTF files.
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "cli/convention_options.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/input_options.hpp"
#include "gltf/load_node_table.hpp"
#include "report/inspect_output.hpp"

namespace shrt {
namespace {

struct InspectArgs {
    std::vector<std::string> files;
    bool world = false;
    int scene = -1;
    std::string format = "text";
    int precision = 6;
    ConventionArgs convention;
    InputArgs input;
};

// Reads one file and reports its problems on stderr; the result says what could be read.
InspectedFile inspect_one(const std::string& path, const InspectArgs& args, const InspectOptions& options,
                          int& status) {
    InspectedFile file;
    file.file = path;
    std::string error;
    std::shared_ptr<ByteSource> source = path == "-" ? read_stdin_source(error) : open_file_source(path, error);
    std::optional<LoadedNodes> doc;
    if (source) doc = load_node_table(*source, resolve_input(args.input), error);
    if (!doc) {
        print_error(path, error);
        file.error = error;
        status = std::max(status, static_cast<int>(exit_bad_input));
        return file;
    }
    file.format = std::string(container_name(doc->format));
    file.result = inspect_nodes(std::move(doc->table), options, error);
    if (!file.result) {
        print_error(path, error);
        file.error = error;
        status = std::max(status, static_cast<int>(exit_bad_input));
        return file;
    }
    for (const std::string& e : file.result->errors) print_error(path, e);
    if (!file.result->errors.empty()) status = std::max(status, static_cast<int>(exit_bad_input));
    for (int i : file.result->matrix_and_trs)
        print_warning(path, "nodes[" + std::to_string(i) + "]: has both matrix and TRS; the matrix is used");
    return file;
}

InspectFormat parse_format(const std::string& name) {
    if (name == "json") return InspectFormat::json;
    if (name == "jsonl") return InspectFormat::jsonl;
    if (name == "csv") return InspectFormat::csv;
    return InspectFormat::text;
}

int run_inspect(const InspectArgs& args) {
    InspectOptions options;
    options.convention = resolve_convention(args.convention);
    options.world = args.world;
    if (args.scene >= 0) options.scene = args.scene;
    const InspectOutput settings{options.convention, args.world, args.precision, parse_format(args.format)};

    int status = exit_ok;
    OutputBuffer out(&std::cout);
    InspectReport report(settings, out);
    report.begin();
    for (const std::string& path : args.files) {
        InspectedFile file = inspect_one(path, args, options, status);
        report.add(file);
        out.flush();  // before the next file's diagnostics, so a terminal shows them in order
    }
    report.finish();
    return status;
}

}  // namespace

Command add_inspect_command(CLI::App& parent) {
    auto args = std::make_shared<InspectArgs>();
    CLI::App* app = parent.add_subcommand("inspect", "Report every node's transform in glTF files");
    app->footer("FILE '-' reads standard input. A file that cannot be read is reported and the others still are.\n");
    app->add_option("files", args->files, "glTF files (.gltf, .glb)")->required()->type_name("FILE");
    app->add_flag("--world", args->world, "also report each node's world transform");
    app->add_option("--scene", args->scene, "only the nodes of scene N (default: every node, orphans too)")
        ->check(CLI::NonNegativeNumber)
        ->type_name("N");
    app->add_option("--format", args->format, "text, json, jsonl or csv")
        ->check(CLI::IsMember({"text", "json", "jsonl", "csv"}))
        ->capture_default_str();
    add_precision_option(*app, args->precision);
    add_convention_options(*app, args->convention);
    add_input_options(*app, args->input, false);
    return {app, [args] { return run_inspect(*args); }};
}

}  // namespace shrt
