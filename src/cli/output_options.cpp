#include "cli/output_options.hpp"

#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "gltf/save_document.hpp"
#include "io/atomic_file.hpp"

namespace shrt {

void add_output_options(CLI::App& app, OutputArgs& args) {
    app.add_option("-o,--output", args.output, "output file ('-' is standard output)")->type_name("OUT");
    app.add_flag("--in-place", args.in_place, "replace each input (atomically)");
}

int for_each_output(const std::vector<std::string>& files, const OutputArgs& args, std::string_view command,
                    const std::function<int(const std::string&, const std::string&)>& one) {
    const std::string help = " (see 'shrt " + std::string(command) + " --help')";
    if (args.in_place == !args.output.empty()) {
        print_error("", "give either -o OUT or --in-place" + help);
        return exit_usage;
    }
    if (!args.output.empty() && files.size() != 1) {
        print_error("", "-o takes one input file; use --in-place for several" + help);
        return exit_usage;
    }
    if (!args.output.empty() && args.output != "-" && same_file(files[0], args.output)) {
        print_error(files[0], "-o names the input itself; use --in-place to replace it");
        return exit_usage;
    }
    int status = exit_ok;
    for (const std::string& file : files) {
        if (args.in_place && file == "-") {
            print_error("", "--in-place cannot replace standard input");
            status = std::max(status, static_cast<int>(exit_usage));
            continue;
        }
        status = std::max(status, one(file, args.in_place ? file : args.output));
    }
    return status;
}

int save_as_requested(const Document& doc, const std::string& input, const std::string& output,
                      const std::string& output_format) {
    ContainerFormat format = doc.format;
    if (!output_format.empty())
        format = output_format == "glb" ? ContainerFormat::glb : ContainerFormat::gltf;
    else if (std::optional<ContainerFormat> by_name = format_from_extension(output))
        format = *by_name;
    SaveResult saved = save_document(doc, output, format);
    if (!saved.ok) {
        print_error(saved.write_failed ? "" : input, saved.error);
        return saved.write_failed ? exit_write_failed : exit_bad_input;
    }
    return exit_ok;
}

}  // namespace shrt
