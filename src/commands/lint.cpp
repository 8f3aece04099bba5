// shrt lint: transform and vertex-data checks for CI, files checked in parallel and
// reported in input order.
#include <algorithm>
#include <iostream>
#include <memory>
#include <new>

#include "cli/command.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/free_later.hpp"
#include "cli/input_options.hpp"
#include "cli/lint_policy.hpp"
#include "cli/number_checks.hpp"
#include "cli/parallel_files.hpp"
#include "gltf/input_kind.hpp"
#include "io/file_path.hpp"
#include "io/find_assets.hpp"
#include "io/memory_reserve.hpp"
#include "io/platform.hpp"
#include "ops/lint_input.hpp"
#include "report/lint_output.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

struct LintArgs {
    std::vector<std::string> paths;
    std::string format = "text";
    unsigned jobs = 0;
    LintPolicyArgs policy;
    InputArgs input;
};

// `threads`: how many the scan and the checks of the file's nodes may use.
LintedFile lint_one(const std::string& path, const LintPolicy& policy, const LoadOptions& load, unsigned threads) {
    LintedFile out;
    out.file = path;
    std::string error;
    std::shared_ptr<ByteSource> source = path == "-" ? read_stdin_source(error) : open_file_source(path, error);
    if (source && is_obj_input(path, *source)) {
        out.findings = lint_obj(*source, policy, error);
        if (error.empty()) return out;
        source.reset();
    }
    std::optional<LintInput> input;
    if (source) input = load_for_lint(source, path, input_folder(path), load, threads, error);
    if (!input) {
        out.unreadable = error;
        return out;
    }
    out.findings = lint_document(input->doc, input->nodes, policy, threads);
    free_later_value(std::move(*input));  // 100,000 nodes' records: freed off the critical path
    return out;
}

int run_lint(const LintArgs& args) {
    if (int usage = check_stdin_once(args.paths, "lint")) return usage;
    // A large file's node table, findings and report are arrays that grow one after
    // another: freed memory is kept for the next instead of being faulted in again.
    platform::keep_freed_heap_memory();
    std::string error;
    std::optional<ResolvedLintPolicy> policy = resolve_lint_policy(args.policy, error);
    if (!policy) {
        print_error("", error + " (see 'shrt lint --help')");
        return exit_usage;
    }
    FoundAssets found = find_assets(args.paths);
    int status = exit_ok;
    for (const std::string& e : found.errors) {
        print_error("", e);
        status = exit_bad_input;
    }

    const size_t n = found.files.size();
    // One file has every thread for its nodes; several share them a file a thread.
    const unsigned node_threads = n == 1 ? job_count(args.jobs) : 1;
    std::vector<LintedFile> results(n);
    // Every report format needs all files' findings (totals, one document), so done() only
    // reports the unreadable ones, in order.
    run_in_order(
        n, args.jobs,
        [&](size_t i) {
            try {
                results[i] = lint_one(found.files[i], policy->policy, resolve_input(args.input), node_threads);
            } catch (const std::bad_alloc&) {  // this file is too large here; the others are still read
                results[i] = LintedFile{};
                results[i].file = found.files[i];
                results[i].unreadable = kOutOfMemory;
                keep_memory_reserve();  // given back when the allocation failed
            }
        },
        [&](size_t i) {
            if (results[i].unreadable.empty()) return;
            print_error(results[i].file, results[i].unreadable);
            status = exit_bad_input;
        });
    LintSummary summary = summarize(results);
    if (args.format == "json") {
        std::cout << dump_json(lint_json(results), 2) << '\n';
    } else if (args.format == "sarif") {
        std::cout << dump_json(lint_sarif(results), 2) << '\n';
    } else {
        for (const LintedFile& f : results) std::cout << (args.format == "github" ? lint_github(f) : lint_text(f));
        if (args.format == "text" && summary.unreadable + summary.errors + summary.warnings + summary.infos > 0)
            std::cout << lint_text_summary(summary);
    }

    if (status == exit_ok && policy->fail_on) {
        Severity level = *policy->fail_on;
        bool fail = (summary.errors > 0 && level <= Severity::error) ||
                    (summary.warnings > 0 && level <= Severity::warning) || (summary.infos > 0 && level <= Severity::info);
        if (fail) status = exit_findings;
    }
    free_later_value(std::move(results));  // a finding is five strings, and there may be 100,000s
    return status;
}

std::string check_list() {
    std::string text = "Checks (default severity):\n";
    for (const CheckInfo& c : all_checks())
        text += "  " + std::string(c.id) + " (" + std::string(severity_name(c.severity)) +
                (c.validator_code.empty() ? "" : "; glTF-Validator " + std::string(c.validator_code)) +
                "): " + std::string(c.summary) + "\n";
    return text;
}

}  // namespace

Command add_lint_command(CLI::App& parent) {
    auto args = std::make_shared<LintArgs>();
    CLI::App* app = parent.add_subcommand("lint", "Check transforms and vertex data; exit 1 on findings");
    app->footer("Directories are searched recursively for .gltf, .glb and .obj files.\n" + check_list());
    app->add_option("paths", args->paths, "files or directories ('-' is standard input)")->required()->type_name("PATH");
    app->add_option("--format", args->format, "text, json, sarif (SARIF 2.1.0) or github (workflow annotations)")
        ->check(CLI::IsMember({"text", "json", "sarif", "github"}))
        ->capture_default_str();
    app->add_option("--fail-on", args->policy.fail_on, "exit 1 on findings at or above: error (default), warning, info, never")
        ->check(CLI::IsMember({"error", "warning", "info", "never"}))
        ->type_name("LEVEL");
    app->add_option("--enable", args->policy.enable, "turn a check on (comma list allowed)")
        ->delimiter(',')
        ->type_name("ID")
        ->allow_extra_args(false)
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    app->add_option("--disable", args->policy.disable, "turn a check off (comma list allowed)")
        ->delimiter(',')
        ->type_name("ID")
        ->allow_extra_args(false)
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    app->add_option("--severity", args->policy.severity, "change a check's severity")
        ->type_name("ID=LEVEL")
        ->allow_extra_args(false)
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    app->add_option("--shear-tolerance", args->policy.shear_tolerance, "shear at or below this counts as none (1e-6)")
        ->check(non_negative_number)
        ->type_name("EPS");
    app->add_option("--order", args->policy.order, "Euler sequence for gimbal-lock (xyz)")->type_name("SEQ");
    app->add_option("--config", args->policy.config,
                    "JSON file with fail_on, enable, disable, severity, shear_tolerance, order; flags win")
        ->type_name("FILE");
    add_jobs_option(*app, args->jobs, "files checked, and a single file's nodes,");
    app->add_flag("--allow-external-uris", args->input.allow_external_uris,
                  "follow buffer URIs outside the asset's folder");
    return {app, [args] { return run_lint(*args); }};
}

}  // namespace shrt
