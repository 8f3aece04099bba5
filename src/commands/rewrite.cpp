// shrt rewrite: node matrices to TRS (or back), everything else in the file kept.
#include <memory>

#include "cli/command.hpp"
#include "cli/convention_options.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/free_later.hpp"
#include "cli/input_options.hpp"
#include "cli/output_options.hpp"
#include "gltf/save_document.hpp"
#include "gltf/scan_node_table.hpp"
#include "ops/rewrite_nodes.hpp"
#include "ops/rewrite_nodes_in_text.hpp"

namespace shrt {
namespace {

struct RewriteArgs {
    std::vector<std::string> files;
    OutputArgs output;
    std::string to = "trs";
    std::string shear = "keep";
    bool extras = false;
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

// The text path (ops/rewrite_nodes_in_text): nullopt when it does not apply, and the
// document goes to the tree path as loaded.
std::optional<int> rewrite_text(UnparsedDocument& loaded, const std::string& input, const RewriteArgs& args,
                                const RewriteOptions& options, OutputWriter& outputs) {
    Document& doc = loaded.doc;
    const std::string_view text = without_bom(loaded.text);
    NodeSpans spans;
    std::optional<ScannedNodes> scanned = scan_node_table(text, spans);
    if (!scanned || !spans.plain) return std::nullopt;
    std::string error;
    if (!check_asset_version(scanned->asset, error)) {
        print_error(input, error);
        return exit_bad_input;
    }
    const ContainerFormat format = outputs.format_for(doc, input);
    std::optional<TextRewrite> r;
    if (parse_top_level_members(text, spans, {"buffers", "bufferViews", "images", "animations", "skins"}, doc.json) &&
        container_keeps_json(doc, format))
        r = rewrite_nodes_in_text(text, scanned->table, spans, doc.json, options,
                                  format == ContainerFormat::glb ? -1 : 2);
    if (!r) {
        doc.json = nullptr;
        return std::nullopt;
    }
    std::vector<std::string> inputs = inputs_of(doc, input);
    print_outcome(input, {}, r->result.warnings, r->result.errors, args.quiet);
    if (!r->result.ok) return exit_bad_input;
    int status = outputs.write(doc, input, std::move(inputs), &r->text);
    free_later_value(std::move(loaded));
    return status;
}

int rewrite_one(const std::string& input, const RewriteArgs& args, const RewriteOptions& options,
                OutputWriter& outputs) {
    std::string error;
    std::optional<UnparsedDocument> loaded = load_unparsed_document(input, resolve_input(args.input), error);
    if (!loaded) {
        print_error(input, error);
        return exit_bad_input;
    }
    if (std::optional<int> status = rewrite_text(*loaded, input, args, options, outputs)) return *status;
    Document& doc = loaded->doc;
    if (!parse_gltf_json(loaded->text, doc.json, error)) {
        print_error(input, error);
        return exit_bad_input;
    }
    loaded->text = std::string();
    std::vector<std::string> inputs = inputs_of(doc, input);
    RewriteResult r = rewrite_nodes(doc.json, options);
    print_outcome(input, {}, r.warnings, r.errors, args.quiet);
    if (!r.ok) return exit_bad_input;
    int status = outputs.write(doc, input, std::move(inputs));
    free_later_value(std::move(doc));
    return status;
}

int run_rewrite(const RewriteArgs& args) {
    if (int usage = check_output_args(args.output, args.files, "rewrite")) return usage;
    RewriteOptions options;
    options.to = args.to == "matrix" ? RewriteTarget::matrix : RewriteTarget::trs;
    options.shear = shear_policy(args.shear);
    options.extras = args.extras;
    options.convention = resolve_convention(args.convention);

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
    app->add_flag("-q,--quiet", args->quiet, "no warnings on standard error");
    add_convention_options(*app, args->convention);
    add_input_options(*app, args->input, true);
    return {app, [args] { return run_rewrite(*args); }};
}

}  // namespace shrt
