// shrt rewrite: node matrices to TRS (or back), everything else in the file kept.
#include <memory>

#include "cli/command.hpp"
#include "cli/convention_options.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/free_later.hpp"
#include "cli/input_options.hpp"
#include "cli/node_selection.hpp"
#include "cli/output_options.hpp"
#include "ops/rewrite_document.hpp"

namespace shrt {
namespace {

struct RewriteArgs {
    std::vector<std::string> files;
    OutputArgs output;
    std::string to = "trs";
    std::string shear = "keep";
    bool extras = false;
    std::string nodes;
    bool quiet = false;
    ConventionArgs convention;
    InputArgs input;
};

ShearPolicy shear_policy(const std::string& name) {
    if (name == "split") return ShearPolicy::split;
    if (name == "drop") return ShearPolicy::drop;
    if (name == "error") return ShearPolicy::error;
    return ShearPolicy::keep;
}

int rewrite_one(const std::string& input, const RewriteArgs& args, const RewriteOptions& options,
                OutputWriter& outputs) {
    std::string error = obj_input_refusal(input, args.input, "rewrite");
    std::optional<UnparsedDocument> loaded;
    if (error.empty()) loaded = load_unparsed_document(input, resolve_input(args.input), error);
    std::optional<DocumentRewrite> r;
    if (loaded) r = rewrite_document(*loaded, outputs.format_for(loaded->doc, input), options, error);
    if (!r) {
        print_error(input, error);
        return exit_bad_input;
    }
    print_outcome(input, {}, r->result.warnings, r->result.errors, args.quiet);
    if (r->result.nothing_selected) return exit_usage;
    if (!r->result.ok) return exit_bad_input;
    int status = outputs.write(loaded->doc, input, inputs_of(loaded->doc, input),
                               JsonAsText{r->text ? &r->text->pieces() : nullptr, {}});
    r.reset();  // views of loaded->text, which goes now
    free_later_value(std::move(*loaded));
    return status;
}

int run_rewrite(const RewriteArgs& args) {
    if (int usage = check_output_args(args.output, args.files, "rewrite")) return usage;
    RewriteOptions options;
    options.to = args.to == "matrix" ? RewriteTarget::matrix : RewriteTarget::trs;
    options.shear = shear_policy(args.shear);
    options.extras = args.extras;
    options.convention = resolve_convention(args.convention);
    options.nodes = node_selector_of(args.nodes);

    OutputWriter outputs(args.output);
    return outputs.for_each(args.files, [&](const std::string& file) { return rewrite_one(file, args, options, outputs); });
}

}  // namespace

Command add_rewrite_command(CLI::App& parent) {
    auto args = std::make_shared<RewriteArgs>();
    CLI::App* app = parent.add_subcommand("rewrite", "Rewrite node transforms: matrix to TRS, or TRS to matrix");
    app->footer(
        "Only the nodes that must change are touched; every other part of the file is kept.\n"
        "The output format follows -o's extension (.gltf, .glb) unless --output-format says.\n");
    app->add_option("files", args->files, "glTF file(s) ('-' is standard input)")->required()->type_name("FILE");
    add_output_options(*app, args->output);
    app->add_option("--to", args->to, "trs (node matrices become translation/rotation/scale) or matrix")
        ->check(CLI::IsMember({"trs", "matrix"}))
        ->capture_default_str();
    app->add_option("--shear", args->shear,
                    "sheared matrices: keep (stay matrices), split (exact, into two TRS nodes), drop (lossy), "
                    "error (refuse)")
        ->check(CLI::IsMember({"keep", "split", "drop", "error"}))
        ->capture_default_str();
    app->add_flag("--extras", args->extras, "record each node's decomposition in node.extras.shrt");
    add_nodes_option(*app, args->nodes);
    app->add_flag("-q,--quiet", args->quiet, "no warnings on standard error");
    add_convention_options(*app, args->convention);
    add_input_options(*app, args->input, true);
    return {app, [args] { return run_rewrite(*args); }};
}

}  // namespace shrt
