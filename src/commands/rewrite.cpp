// shrt rewrite: node matrices to TRS (or back), everything else in the file kept.
#include <memory>

#include "cli/command.hpp"
#include "cli/convention_options.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/input_options.hpp"
#include "cli/output_options.hpp"
#include "ops/rewrite_nodes.hpp"

namespace shrt {
namespace {

struct RewriteArgs {
    std::vector<std::string> files;
    OutputArgs out;
    std::string to = "trs";
    std::string shear = "keep";
    bool extras = false;
    std::string output_format;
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

int rewrite_one(const std::string& input, const std::string& output, const RewriteArgs& args,
                const RewriteOptions& options) {
    std::string error;
    std::optional<Document> doc = load_document(input, resolve_input(args.input), error);
    if (!doc) {
        print_error(input, error);
        return exit_bad_input;
    }
    RewriteResult r = rewrite_nodes(doc->json, options);
    if (!args.quiet)
        for (const std::string& w : r.warnings) print_warning(input, w);
    for (const std::string& e : r.errors) print_error(input, e);
    if (!r.ok) return exit_bad_input;
    return save_as_requested(*doc, input, output, args.output_format);
}

int run_rewrite(const RewriteArgs& args) {
    RewriteOptions options;
    options.to = args.to == "matrix" ? RewriteTarget::matrix : RewriteTarget::trs;
    options.shear = shear_policy(args.shear);
    options.extras = args.extras;
    options.convention = resolve_convention(args.convention);
    return for_each_output(args.files, args.out, "rewrite", [&](const std::string& input, const std::string& output) {
        return rewrite_one(input, output, args, options);
    });
}

}  // namespace

Command add_rewrite_command(CLI::App& parent) {
    auto args = std::make_shared<RewriteArgs>();
    CLI::App* app = parent.add_subcommand("rewrite", "Rewrite node transforms: matrix to TRS, or TRS to matrix");
    app->footer(
        "Only the nodes that must change are touched; every other part of the file is kept.\n"
        "The output format follows -o's extension (.gltf, .glb) unless --output-format says.\n");
    app->add_option("files", args->files, "glTF file(s) ('-' is standard input)")->required()->type_name("FILE");
    add_output_options(*app, args->out);
    app->add_option("--to", args->to, "trs (node matrices become translation/rotation/scale) or matrix")
        ->check(CLI::IsMember({"trs", "matrix"}))
        ->capture_default_str();
    app->add_option("--shear", args->shear,
                    "sheared matrices: keep (stay matrices), split (exact, into two TRS nodes), drop (lossy), "
                    "error (refuse)")
        ->check(CLI::IsMember({"keep", "split", "drop", "error"}))
        ->capture_default_str();
    app->add_flag("--extras", args->extras, "record each node's decomposition in node.extras.shrt");
    app->add_option("--output-format", args->output_format, "gltf or glb, when -o's extension should not decide")
        ->check(CLI::IsMember({"gltf", "glb"}));
    app->add_flag("-q,--quiet", args->quiet, "no warnings on standard error");
    add_convention_options(*app, args->convention);
    add_input_options(*app, args->input, true);
    return {app, [args] { return run_rewrite(*args); }};
}

}  // namespace shrt
