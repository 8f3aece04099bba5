// shrt decompose: matrices given as numbers, from the arguments or one a line on stdin.
#include <iostream>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "cli/convention_options.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "text/transform_json.hpp"
#include "text/json_text.hpp"
#include "text/matrix_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

struct DecomposeArgs {
    std::vector<std::string> numbers;
    std::string layout = "column-major";
    std::string format = "text";
    int precision = 6;
    ConventionArgs convention;
};

// Writes each report as soon as its matrix is read, so a long stream flows through.
class ReportWriter {
public:
    ReportWriter(const DecomposeArgs& args, Convention convention)
        : format_(args.format), precision_(args.precision), convention_(std::move(convention)) {}

    void add(const mat4& m, long line) {
        TransformReport report = report_transform(m, convention_);
        if (format_ == "text") {
            if (count_ > 0) std::cout << '\n';
            if (line > 0) std::cout << "line " << line << '\n';
            write_transform_text(std::cout, report, convention_, precision_);
        } else {
            json entry;
            entry["index"] = count_;
            if (line > 0) entry["line"] = line;
            if (format_ == "jsonl") entry["convention"] = convention_json(convention_);
            json fields = transform_json(report, convention_);
            for (auto& [key, value] : fields.items()) entry[key] = std::move(value);
            if (format_ == "jsonl")
                std::cout << dump_json(entry) << '\n';
            else
                entries_.push_back(std::move(entry));
        }
        ++count_;
    }

    void finish() {
        if (format_ != "json") return;
        json doc;
        doc["shrt"] = SHRT_VERSION;
        doc["convention"] = convention_json(convention_);
        doc["matrices"] = std::move(entries_);
        std::cout << dump_json(doc, 2) << '\n';
    }

private:
    std::string format_;
    int precision_;
    Convention convention_;
    json entries_ = json::array();
    long count_ = 0;
};

int run_decompose(const DecomposeArgs& args) {
    Layout layout = *parse_layout(args.layout);
    ReportWriter writer(args, resolve_convention(args.convention));

    if (!args.numbers.empty()) {
        MatrixParse parsed = parse_matrix(std::span<const std::string>(args.numbers), layout);
        if (!parsed.matrix) {
            print_error("decompose", parsed.error);
            return exit_usage;
        }
        writer.add(*parsed.matrix, 0);
        writer.finish();
        return exit_ok;
    }

    int status = exit_ok;
    std::string line;
    long line_number = 0;
    while (std::getline(std::cin, line)) {
        ++line_number;
        size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;  // blank or comment
        MatrixParse parsed = parse_matrix(line, layout);
        if (!parsed.matrix) {
            print_error("<stdin>:" + std::to_string(line_number), parsed.error);
            status = exit_bad_input;
            continue;
        }
        writer.add(*parsed.matrix, line_number);
    }
    if (std::cin.bad()) {
        print_error("<stdin>", "read failed");
        status = exit_bad_input;
    }
    writer.finish();
    return status;
}

}  // namespace

Command add_decompose_command(CLI::App& parent) {
    auto args = std::make_shared<DecomposeArgs>();
    CLI::App* app = parent.add_subcommand(
        "decompose", "Decompose matrices given as numbers into translation, rotation, shear and scale");
    app->footer(
        "Numbers: 16 (a 4x4), 12 (3x4, no bottom row) or 9 (3x3), separated by spaces or commas.\n"
        "Without NUMBERS, reads one matrix a line from standard input ('#' starts a comment).\n");
    app->add_option("numbers", args->numbers, "the matrix, if not read from standard input")->type_name("NUMBERS");
    app->add_option("--layout", args->layout, "order of the numbers: column-major (as glTF) or row-major")
        ->check(CLI::IsMember({"column-major", "row-major"}))
        ->capture_default_str();
    app->add_option("--format", args->format, "text, json (one document) or jsonl (one object a line)")
        ->check(CLI::IsMember({"text", "json", "jsonl"}))
        ->capture_default_str();
    add_precision_option(*app, args->precision);
    add_convention_options(*app, args->convention);
    return {app, [args] { return run_decompose(*args); }};
}

}  // namespace shrt
