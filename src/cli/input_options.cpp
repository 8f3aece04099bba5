#include "cli/input_options.hpp"

#include <algorithm>

#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "io/asset_kind.hpp"

namespace shrt {

void add_input_options(CLI::App& app, InputArgs& args, bool reads_uris, bool reads_obj) {
    if (reads_obj)
        app.add_option("--input-format", args.input_format, "gltf, glb or obj, when the name and bytes should not decide")
            ->check(CLI::IsMember({"gltf", "glb", "obj"}));
    else
        app.add_option("--input-format", args.input_format, "gltf or glb, when the bytes should not decide")
            ->check(CLI::IsMember({"gltf", "glb"}));
    if (reads_uris)
        app.add_flag("--allow-external-uris", args.allow_external_uris,
                     "follow buffer and image URIs outside the asset's folder");
}

LoadOptions resolve_input(const InputArgs& args) {
    LoadOptions o;
    o.allow_external_uris = args.allow_external_uris;
    if (args.input_format == "gltf") o.format = ContainerFormat::gltf;
    if (args.input_format == "glb") o.format = ContainerFormat::glb;
    return o;
}

int check_stdin_once(const std::vector<std::string>& files, const std::string& command) {
    if (std::count(files.begin(), files.end(), "-") < 2) return exit_ok;
    print_error("", "'-' (standard input) is named more than once; it can be read only once (see 'shrt " + command +
                        " --help')");
    return exit_usage;
}

std::string obj_input_refusal(const std::string& file, const InputArgs& args, const std::string& command) {
    if (!args.input_format.empty() || kind_from_extension(file) != AssetKind::obj) return {};
    return "an OBJ file: " + command + " reads glTF (.gltf, .glb); apply transforms OBJ";
}

}  // namespace shrt
