#include "cli/output_options.hpp"

#include <algorithm>
#include <iostream>

#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "gltf/resources.hpp"
#include "gltf/save_document.hpp"
#include "io/asset_kind.hpp"
#include "io/atomic_file.hpp"
#include "io/file_path.hpp"
#include "text/json_text.hpp"

namespace shrt {

void add_report_option(CLI::App& app, std::string& report, const std::string& what) {
    app.add_option("--report", report, "json: a report of " + what + ", on standard output")
        ->check(CLI::IsMember({"json"}))
        ->type_name("FORMAT");
}

int check_report_output(const std::string& report, const OutputArgs& output) {
    if (report.empty() || output.output != "-") return exit_ok;
    print_error("", "--report json and -o - would both write to standard output");
    return exit_usage;
}

void print_file_report(const std::string& report, nlohmann::ordered_json files) {
    if (report.empty()) return;
    nlohmann::ordered_json doc;
    doc["shrt"] = SHRT_VERSION;
    doc["files"] = std::move(files);
    std::cout << dump_json(doc, 2) << '\n';
}

void add_output_options(CLI::App& app, OutputArgs& args, OutputFormats formats) {
    app.add_option("-o,--output", args.output, "output file ('-' is standard output)")->type_name("OUT");
    app.add_flag("--in-place", args.in_place, "replace each input (atomically, synced before the rename)");
    if (formats == OutputFormats::gltf_or_obj)
        app.add_option("--output-format", args.output_format,
                       "gltf or glb (glTF input), obj (OBJ input), when -o's extension should not decide")
            ->check(CLI::IsMember({"gltf", "glb", "obj"}));
    else
        app.add_option("--output-format", args.output_format, "gltf or glb, when -o's extension should not decide")
            ->check(CLI::IsMember({"gltf", "glb"}));
    app.add_option("--depfile", args.depfile, "write a Make/Ninja depfile of the files each output was made from")
        ->type_name("FILE");
    app.add_flag("--fsync", args.fsync,
                 "sync every written file before its rename, and its folder after (without it, only --in-place "
                 "syncs)");
}

Durability output_durability(const OutputArgs& args) {
    return args.in_place || args.fsync ? Durability::synced : Durability::none;
}

int check_output_args(const OutputArgs& args, const std::vector<std::string>& files, const std::string& command,
                      OutputFormats formats) {
    if (args.in_place == !args.output.empty()) {
        print_error("", "give either -o OUT or --in-place (see 'shrt " + command + " --help')");
        return exit_usage;
    }
    if (!args.output.empty() && files.size() != 1) {
        print_error("", "-o takes one input file; use --in-place for several (see 'shrt " + command + " --help')");
        return exit_usage;
    }
    if (!args.output.empty() && args.output != "-" && same_file(files[0], args.output)) {
        print_error(files[0], "-o names the input itself; use --in-place to replace it");
        return exit_usage;
    }
    if (!args.depfile.empty() && args.output == "-") {
        print_error("", "--depfile needs an output file: -o FILE or --in-place");
        return exit_usage;
    }
    if (formats == OutputFormats::gltf && args.output_format.empty() && kind_from_extension(args.output) == AssetKind::obj) {
        print_error(args.output, command + " writes glTF (.gltf, .glb), not OBJ; apply transforms OBJ");
        return exit_usage;
    }
    for (const std::string& file : files)
        if (args.in_place && file == "-") {
            print_error("", "--in-place cannot replace standard input");
            return exit_usage;
        }
    return exit_ok;
}

const std::string& output_for(const OutputArgs& args, const std::string& input) {
    return args.in_place ? input : args.output;
}

std::vector<std::string> inputs_of(const Document& doc, const std::string& input) {
    std::vector<std::string> out = {input};
    for (const std::filesystem::path& p : external_files(doc)) out.push_back(utf8_of(p));
    return out;
}

ContainerFormat OutputWriter::format_for(const Document& doc, const std::string& input) const {
    if (!args_.output_format.empty()) return args_.output_format == "glb" ? ContainerFormat::glb : ContainerFormat::gltf;
    if (std::optional<ContainerFormat> by_name = format_from_extension(output_for(args_, input))) return *by_name;
    return doc.format;
}

int OutputWriter::write(const Document& doc, const std::string& input, std::vector<std::string> inputs,
                        const JsonAsText& given) {
    return saved(save(doc, input, given), input, std::move(inputs));
}

SaveResult OutputWriter::save(const Document& doc, const std::string& input, const JsonAsText& given) const {
    return save_document(doc, output_for(args_, input), format_for(doc, input), given, threads_,
                         output_durability(args_));
}

int OutputWriter::saved(const SaveResult& result, const std::string& input, std::vector<std::string> inputs) {
    if (!result.ok) {
        print_error(result.write_failed ? "" : input, result.error);
        return result.write_failed ? exit_write_failed : exit_bad_input;
    }
    record(output_for(args_, input), std::move(inputs));
    return exit_ok;
}

void OutputWriter::record(const std::string& output, std::vector<std::string> inputs) {
    for (std::string& input : inputs) input = with_forward_slashes(std::move(input));
    rules_.push_back({with_forward_slashes(output), std::move(inputs)});
}

int OutputWriter::for_each(const std::vector<std::string>& inputs, const std::function<int(const std::string&)>& one) {
    int status = exit_ok;
    for (const std::string& input : inputs) status = std::max(status, one(input));
    return finish(status);
}

int OutputWriter::finish(int status) {
    if (args_.depfile.empty() || status != exit_ok) return status;
    std::string text, error;
    if (!make_depfile(rules_, text, error)) {
        print_error(args_.depfile, error);
        return exit_write_failed;
    }
    if (!write_file_atomically(args_.depfile, text, error, args_.fsync ? Durability::synced : Durability::none)) {
        print_error(args_.depfile, error);
        return exit_write_failed;
    }
    return status;
}

}  // namespace shrt
