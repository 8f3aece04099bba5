// shrt flatten: the nodes that draw or carry something made scene roots, their world
// transforms exact (ops/flatten_nodes.hpp).
#include <memory>

#include "cli/command.hpp"
#include "cli/convention_options.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/free_later.hpp"
#include "cli/input_options.hpp"
#include "cli/node_selection.hpp"
#include "cli/output_options.hpp"
#include "cli/parallel_files.hpp"
#include "ops/flatten_document.hpp"
#include "report/flatten_report.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

struct FlattenArgs {
    std::vector<std::string> files;
    OutputArgs output;
    std::string shear = "split";
    bool prune = false;
    std::string nodes;
    std::string report;
    bool quiet = false;
    unsigned jobs = 0;
    ConventionArgs convention;
    InputArgs input;
};

FlattenShear flatten_shear(const std::string& name) {
    if (name == "bake") return FlattenShear::bake;
    if (name == "error") return FlattenShear::error;
    if (name == "keep") return FlattenShear::keep;
    return FlattenShear::split;
}

int flatten_one(const std::string& input, const FlattenArgs& args, const FlattenOptions& options, json& report,
                OutputWriter& outputs) {
    const std::string& output = output_for(args.output, input);
    std::string error = obj_input_refusal(input, args.input, "flatten");
    std::optional<UnparsedDocument> loaded;
    if (error.empty()) loaded = load_unparsed_document(input, resolve_input(args.input), error);
    std::optional<FlattenInput> read;
    if (loaded) read = read_for_flatten(*loaded, options, error);
    if (!read) {
        print_error(input, error);
        FlattenResult failed;
        failed.ok = false;
        failed.errors.push_back(error);
        report.push_back(flatten_file_json(input, output, failed));
        return exit_bad_input;
    }
    std::vector<std::string> inputs = inputs_of(loaded->doc, input);
    const DocumentFlatten flattened = flatten_document(*loaded, std::move(*read), options);
    const FlattenResult& r = flattened.result;
    report.push_back(flatten_file_json(input, output, r));
    print_outcome(input, flatten_notes(r), r.warnings, r.errors, args.quiet);
    int status = exit_ok;
    if (r.nothing_selected) {
        status = exit_usage;
    } else if (!r.ok) {
        status = exit_bad_input;
    } else {
        JsonAsText given;
        if (flattened.nodes_text) given.members.push_back({"nodes", *flattened.nodes_text});
        status = outputs.write(loaded->doc, input, std::move(inputs), given);
    }
    free_later_value(std::move(*loaded));
    return status;
}

int run_flatten(const FlattenArgs& args) {
    if (int usage = check_output_args(args.output, args.files, "flatten")) return usage;
    if (int usage = check_report_output(args.report, args.output)) return usage;
    FlattenOptions options;
    options.shear = flatten_shear(args.shear);
    options.prune = args.prune;
    options.nodes = node_selector_of(args.nodes);
    options.convention = resolve_convention(args.convention);
    options.jobs = args.jobs;
    OutputWriter outputs(args.output);
    json report = json::array();
    const int status = outputs.for_each(
        args.files, [&](const std::string& file) { return flatten_one(file, args, options, report, outputs); });
    print_file_report(args.report, std::move(report));
    return status;
}

}  // namespace

Command add_flatten_command(CLI::App& parent) {
    auto args = std::make_shared<FlattenArgs>();
    CLI::App* app = parent.add_subcommand("flatten", "Make every node that draws something a scene root, its world transform exact");
    app->footer(
        "Each node with a mesh, camera, light or other extension becomes a root of its scenes with its\n"
        "world transform: TRS, or a sheared one as --shear says. Animated nodes and those below them,\n"
        "skin joints and skinned meshes stay where they are (a note says so). Empty nodes stay, without\n"
        "the children that moved, unless --prune. The file draws exactly what it drew.\n");
    app->add_option("files", args->files, "glTF file(s) ('-' is standard input)")->required()->type_name("FILE");
    add_output_options(*app, args->output);
    app->add_option("--shear", args->shear,
                    "sheared world transforms: split (exact, into two TRS nodes), keep (matrices, which glTF "
                    "does not allow for nodes), bake (shear and scale into the mesh), error (refuse)")
        ->check(CLI::IsMember({"keep", "split", "bake", "error"}))
        ->capture_default_str();
    app->add_flag("--prune", args->prune,
                  "remove the nodes left with nothing, renumbering every reference to the nodes after them");
    add_nodes_option(*app, args->nodes);
    add_report_option(*app, args->report, "what moved and what stayed");
    app->add_flag("-q,--quiet", args->quiet, "no notes or warnings on standard error");
    add_jobs_option(*app, args->jobs, "the nodes read, their new text made, and --shear bake's vertex data made");
    add_decomposition_options(*app, args->convention);
    add_input_options(*app, args->input, true);
    return {app, [args] { return run_flatten(*args); }};
}

}  // namespace shrt
