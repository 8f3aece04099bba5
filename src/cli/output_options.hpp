// -o/--output, --in-place, --output-format, --depfile and --fsync, for the commands that
// write files (rewrite, bake, apply): the checks of the options, writing each result, and
// the depfile of everything the outputs were made from.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "gltf/document.hpp"
#include "gltf/save_document.hpp"
#include "io/atomic_file.hpp"
#include "text/depfile.hpp"

namespace shrt {

struct OutputArgs {
    std::string output;         // "-" is standard output
    bool in_place = false;
    std::string output_format;  // empty: by -o's extension, else the input's format
    std::string depfile;        // empty: none
    bool fsync = false;         // sync every file written, the depfile too
};

// Whether a result is synced: with --in-place (it replaces the input, the only copy) or
// --fsync. The depfile is synced with --fsync only: it replaces no input.
Durability output_durability(const OutputArgs& args);

// What --output-format offers: gltf and glb, or (apply) obj too.
enum class OutputFormats { gltf, gltf_or_obj };
void add_output_options(CLI::App& app, OutputArgs& args, OutputFormats formats = OutputFormats::gltf);

// --report json, for the commands that write files (bake, flatten): an entry a file,
// printed on standard output once every file is done. `what` ends "a report of ...".
void add_report_option(CLI::App& app, std::string& report, const std::string& what);
// --report json with -o - would mix the report into the output: a usage error (printed;
// exit_usage returned), else exit_ok.
int check_report_output(const std::string& report, const OutputArgs& output);
// {"shrt": VERSION, "files": FILES} on standard output, when --report was given.
void print_file_report(const std::string& report, nlohmann::ordered_json files);

// Exactly one of -o and --in-place, -o with one input only, not naming the input itself;
// --depfile needs a named output; a command writing glTF only is not given -o X.obj (unless
// --output-format says). Prints the problem and returns exit_usage, else exit_ok.
int check_output_args(const OutputArgs& args, const std::vector<std::string>& files, const std::string& command,
                      OutputFormats formats = OutputFormats::gltf);

// Where the result for `input` goes: -o's target, or the input itself with --in-place.
const std::string& output_for(const OutputArgs& args, const std::string& input);

// What an output made from `doc` depends on: the asset as named and every file its
// buffers and images name. Call it before an operation changes the document.
std::vector<std::string> inputs_of(const Document& doc, const std::string& input);

// Writes the results of one run and, at its end, the depfile.
class OutputWriter {
public:
    // `threads`: how many may write a document's JSON (save_document).
    explicit OutputWriter(const OutputArgs& args, unsigned threads = 1) : args_(args), threads_(threads) {}
    // Saves `doc` for `input` (format by --output-format, else -o's extension, else the
    // input's); prints any error and returns the exit status.
    // `given`: JSON as text, as save_document takes it.
    int write(const Document& doc, const std::string& input, std::vector<std::string> inputs,
              const JsonAsText& given = {});
    // The same in two steps, for a caller with more to say before an error is printed:
    // save() writes, printing nothing; saved() prints any error and returns the status.
    SaveResult save(const Document& doc, const std::string& input, const JsonAsText& given) const;
    int saved(const SaveResult& result, const std::string& input, std::vector<std::string> inputs);
    // The container `input`'s output is written in.
    ContainerFormat format_for(const Document& doc, const std::string& input) const;
    // Records an output written some other way.
    void record(const std::string& output, std::vector<std::string> inputs);
    // Writes the depfile when one was asked for and `status` is success; returns the
    // status, raised to exit_write_failed if the depfile cannot be written.
    int finish(int status);
    // one(input) for every input, then finish() with the highest status met.
    int for_each(const std::vector<std::string>& inputs, const std::function<int(const std::string&)>& one);

private:
    const OutputArgs& args_;
    unsigned threads_;
    std::vector<DepRule> rules_;
};

}  // namespace shrt
