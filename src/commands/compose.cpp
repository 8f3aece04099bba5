// shrt compose: one matrix from translate/rotate/scale/shear, as 16 numbers or JSON.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/transform_options.hpp"
#include "text/json_text.hpp"
#include "text/matrix_text.hpp"

namespace shrt {
namespace {

struct ComposeArgs {
    TransformArgs transform;
    ConventionArgs convention;
    std::string format = "text";
};

int run_compose(const ComposeArgs& args) {
    Convention convention = resolve_convention(args.convention);
    std::string error;
    std::optional<mat4> m = transform_from_args(args.transform, convention, error);
    if (!m) {
        print_error("", error);
        return exit_usage;
    }
    Layout layout = *parse_layout(args.transform.layout);
    if (args.format == "json") {
        nlohmann::ordered_json doc;
        doc["shrt"] = SHRT_VERSION;
        doc["layout"] = args.transform.layout;
        doc["matrix"] = nlohmann::ordered_json::array();
        for (int i = 0; i < 16; ++i) {
            int major = i / 4, minor = i % 4;
            double v = layout == Layout::column_major ? (*m)[major][minor] : (*m)[minor][major];
            doc["matrix"].push_back(v);
        }
        std::cout << dump_json(doc, 2) << '\n';
    } else {
        std::cout << format_matrix(*m, layout) << '\n';
    }
    return exit_ok;
}

}  // namespace

Command add_compose_command(CLI::App& parent) {
    auto args = std::make_shared<ComposeArgs>();
    CLI::App* app = parent.add_subcommand("compose", "Build a matrix M = T*R*H*S from translation, rotation, shear and scale");
    app->footer("Prints the 16 numbers of M on one line, ready for 'shrt decompose'.\n");
    add_transform_options(*app, args->transform);
    add_angle_options(*app, args->convention);
    app->add_option("--format", args->format, "text (16 numbers) or json")
        ->check(CLI::IsMember({"text", "json"}))
        ->capture_default_str();
    return {app, [args] { return run_compose(*args); }};
}

}  // namespace shrt
