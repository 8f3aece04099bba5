// shrt bake: node transforms written into vertex data, nodes left with identity.

#include <memory>
#include <utility>

#include "cli/command.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/free_later.hpp"
#include "cli/input_options.hpp"
#include "cli/node_selection.hpp"
#include "cli/output_options.hpp"
#include "cli/parallel_files.hpp"
#include "gltf/save_document.hpp"
#include "io/atomic_file.hpp"
#include "io/file_path.hpp"
#include "io/platform.hpp"
#include "ops/bake_document.hpp"
#include "parallel/run_in_order.hpp"
#include "report/bake_report.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

struct BakeArgs {
    std::vector<std::string> files;
    OutputArgs output;
    std::string scene;  // N, "all", or empty for the default scene
    std::string nodes;  // --nodes SELECTOR, empty for every node
    std::string keep = "none";
    std::string report;
    bool quiet = false;
    unsigned jobs = 0;
    InputArgs input;
};

// Vertex data made while the output is written needs outputs that a failure of it can
// still leave unwritten: files written through temporary ones (not standard output, nor a
// device or FIFO written to directly), a .gltf's .bin as well.
bool can_make_later(const std::string& output, ContainerFormat format) {
    if (!AtomicFileWriter::goes_through_temporary(output)) return false;
    return format != ContainerFormat::gltf ||
           AtomicFileWriter::goes_through_temporary(utf8_of(buffer_file_beside(path_from_utf8(output))));
}

int bake_one(const std::string& input, const BakeArgs& args, const BakeOptions& options, json& report,
             OutputWriter& outputs) {
    std::string error = obj_input_refusal(input, args.input, "bake");
    std::optional<UnparsedDocument> loaded;
    if (error.empty()) loaded = load_unparsed_document(input, resolve_input(args.input), error);
    std::optional<BakeInput> read;
    if (loaded) read = read_for_bake(*loaded, error, true, ScanOptions{job_count(args.jobs)});
    if (!read) {
        print_error(input, error);
        BakeResult failed;
        failed.ok = false;
        failed.errors.push_back(error);
        report.push_back(bake_file_json(input, output_for(args.output, input), failed));
        return exit_bad_input;
    }
    std::vector<std::string> inputs = inputs_of(loaded->doc, input);
    const std::string& output = output_for(args.output, input);
    BakeOptions file_options = options;
    file_options.make_later = job_count(args.jobs) > 1 && can_make_later(output, outputs.format_for(loaded->doc, input));
    DocumentBake baked = bake_document(*loaded, std::move(*read), file_options);
    BakeResult& r = baked.result;
    // With data still being made, what the bake says waits for the output; else it comes
    // first, as it did before (on a terminal, or mixed with the output's own bytes).
    const bool later = r.later != nullptr;
    auto tell = [&] {
        report.push_back(bake_file_json(input, output, r));
        std::vector<std::string> notes = kept_transform_notes(r.kept);
        notes.insert(notes.end(), r.notes.begin(), r.notes.end());
        print_outcome(input, notes, r.warnings, r.errors, args.quiet);
    };
    if (!later) tell();
    SaveResult saved;
    if (r.ok) {
        JsonAsText given;
        if (baked.nodes_text) given.members.push_back({"nodes", *baked.nodes_text});
        saved = outputs.save(loaded->doc, input, given);
        finish_later(r);  // a failure of the data made meanwhile is the bake's (the output is not there)
    }
    if (later) tell();
    int status = r.ok ? outputs.saved(saved, input, std::move(inputs)) : r.nothing_selected ? exit_usage : exit_bad_input;
    free_later_value(std::make_pair(std::move(*loaded), std::move(baked)));
    return status;
}

int run_bake(const BakeArgs& args) {
    if (int usage = check_output_args(args.output, args.files, "bake")) return usage;
    // A bake allocates and frees accessor-sized arrays one after another: freed memory is
    // kept for the next instead of being returned and faulted in again.
    platform::keep_freed_heap_memory();
    if (int usage = check_report_output(args.report, args.output)) return usage;
    BakeOptions options;
    options.jobs = args.jobs;
    if (args.scene == "all") {
        options.all_scenes = true;
    } else if (!args.scene.empty()) {
        options.scene = std::stoi(args.scene);  // checked by the option's validator
    }
    options.nodes = node_selector_of(args.nodes);
    options.keep = *parse_bake_keep(args.keep);  // checked by the option's validator
    OutputWriter outputs(args.output, job_count(args.jobs));
    json report = json::array();
    const int status =
        outputs.for_each(args.files, [&](const std::string& file) { return bake_one(file, args, options, report, outputs); });
    print_file_report(args.report, std::move(report));
    return status;
}

}  // namespace

Command add_bake_command(CLI::App& parent) {
    auto args = std::make_shared<BakeArgs>();
    CLI::App* app = parent.add_subcommand("bake", "Write node transforms into vertex data; nodes become identity");
    app->footer(
        "Transforms are pushed down the hierarchy (parent x child). Animated nodes, skins and joints,\n"
        "cameras, lights and instanced nodes keep their transforms, and notes on standard error say so;\n"
        "their subtrees are baked relative to them. With --nodes, only the selected subtrees are baked:\n"
        "the transforms above each stay on their nodes. With --keep, the nodes keep their translation\n"
        "(and rotation) and hand the rest to their meshes and children. The output format follows\n"
        "-o's extension.\n");
    app->add_option("files", args->files, "glTF file(s) ('-' is standard input)")->required()->type_name("FILE");
    add_output_options(*app, args->output);
    app->add_option("--scene", args->scene, "N or all (default: the default scene, else all; with --nodes, all)")
        ->check(CLI::Validator(
            [](std::string& value) {
                if (value == "all" || (!value.empty() && value.size() < 10 &&
                                       value.find_first_not_of("0123456789") == std::string::npos))
                    return std::string();
                return "'" + value + "' is neither a scene number nor 'all'";
            },
            ""))
        ->type_name("N|all");
    add_nodes_option(*app, args->nodes);
    app->add_option("--keep", args->keep,
                    "what the nodes keep: none, translation, or translation,rotation (the rest goes into the data)")
        ->check(CLI::Validator(
            [](std::string& value) {
                return parse_bake_keep(value) ? std::string()
                                              : "'" + value + "' is not none, translation or translation,rotation";
            },
            ""))
        ->type_name("PARTS")
        ->default_str("none");
    add_report_option(*app, args->report, "what was baked and kept");
    app->add_flag("-q,--quiet", args->quiet, "no notes or warnings on standard error");
    add_jobs_option(*app, args->jobs, "a file's new vertex data made");
    add_input_options(*app, args->input, true);
    return {app, [args] { return run_bake(*args); }};
}

}  // namespace shrt
