// shrt inspect: every node's transform in glTF files, every object and group of OBJ files.
#include <iostream>
#include <limits>
#include <memory>
#include <new>

#include "cli/command.hpp"
#include "cli/convention_options.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/input_options.hpp"
#include "cli/number_checks.hpp"
#include "cli/parallel_files.hpp"
#include "gltf/input_kind.hpp"
#include "io/file_path.hpp"
#include "io/memory_reserve.hpp"
#include "report/animation_output.hpp"
#include "report/inspect_output.hpp"
#include "report/inspect_writer.hpp"
#include "report/skin_output.hpp"

namespace shrt {
namespace {

struct InspectArgs {
    std::vector<std::string> files;
    bool world = false;
    bool animations = false, keys = false;
    int scene = -1;
    bool skins = false;
    std::string format = "text";
    int precision = 6;
    unsigned jobs = 0;
    ConventionArgs convention;
    InputArgs input;
};

// One file's report (of its nodes, or with --skins its skins) and the diagnostics to
// print before it.
struct Inspected {
    InspectedFile file;
    InspectedSkins skins;
    std::vector<std::string> errors, warnings;
};

// --skins: the file's skins; OBJ has none.
void inspect_skins_of(const std::string& path, const InspectArgs& args, std::shared_ptr<ByteSource> source,
                      std::string error, Inspected& out) {
    InspectedSkins& file = out.skins;
    file.file = path;
    const std::string& forced = args.input.input_format;
    if (source && (forced == "obj" || (forced.empty() && is_obj_input(path, *source)))) {
        file.format = "obj";
        source.reset();
        error = "--skins: OBJ files have no skins";
    }
    std::optional<ContainerFormat> format;
    if (source)
        file.skins = inspect_skins(std::move(source), path, input_folder(path), resolve_input(args.input),
                                   job_count(args.jobs), format, error);
    if (format) file.format = std::string(container_name(*format));
    if (!file.skins) {
        file.error = error;
        out.errors.push_back(error);
        return;
    }
    for (const SkinError& e : file.skins->errors) out.errors.push_back(e.message);
}

// Reads and checks one file; touches nothing shared, so files can be read in parallel.
// Standard input was read before (`stdin_source`, or `stdin_error`).
Inspected inspect_one(const std::string& path, const InspectArgs& args, const InspectOptions& options,
                      std::shared_ptr<ByteSource> stdin_source, std::string stdin_error) {
    Inspected out;
    InspectedFile& file = out.file;
    file.file = path;
    std::string error = std::move(stdin_error);
    std::shared_ptr<ByteSource> source = path == "-" ? std::move(stdin_source) : open_file_source(path, error);
    if (args.skins) {
        inspect_skins_of(path, args, std::move(source), std::move(error), out);
        return out;
    }
    const std::string& forced = args.input.input_format;
    if (source && (forced == "obj" || (forced.empty() && is_obj_input(path, *source)))) {
        file.format = "obj";
        file.obj = inspect_obj(*source, error);
        if (!file.obj) {
            file.error = error;
            out.errors.push_back(error);
            return out;
        }
        out.errors = file.obj->errors;
        return out;
    }
    std::optional<ContainerFormat> format;
    if (source)
        file.result =
            inspect_gltf(source, path, resolve_input(args.input), ScanOptions{job_count(args.jobs)}, options, format, error);
    if (format) file.format = std::string(container_name(*format));
    if (!file.result) {
        file.error = error;
        out.errors.push_back(error);
        return out;
    }
    out.errors = file.result->errors;
    for (int i : file.result->matrix_and_trs)
        out.warnings.push_back("nodes[" + std::to_string(i) + "]: has both matrix and TRS; the matrix is used");
    return out;
}

InspectFormat parse_format(const std::string& name) {
    if (name == "json") return InspectFormat::json;
    if (name == "jsonl") return InspectFormat::jsonl;
    if (name == "csv") return InspectFormat::csv;
    return InspectFormat::text;
}

// --animations: the files one after the other, each channel's keys read, written and
// freed before the next channel's.
int run_inspect_animations(const InspectArgs& args) {
    const AnimationOutput settings{resolve_convention(args.convention), args.keys, args.precision,
                                   parse_format(args.format)};
    const LoadOptions load = resolve_input(args.input);
    int status = exit_ok;
    OutputBuffer out(&std::cout);
    AnimationReport report(settings, out);
    report.begin();
    for (const std::string& path : args.files) {
        std::string error;
        bool obj = false;
        std::shared_ptr<ByteSource> source = path == "-" ? read_stdin_source(error) : open_file_source(path, error);
        const std::string& forced = args.input.input_format;
        if (source && (forced == "obj" || (forced.empty() && is_obj_input(path, *source)))) {
            error = "--animations: OBJ files have no animations";
            obj = true;
            source.reset();
        }
        std::optional<AnimationInspection> inspection;
        try {
            if (source) inspection = inspect_animations(std::move(source), path, load, job_count(args.jobs), error);
        } catch (const std::bad_alloc&) {  // this file is too large here; the others are still read
            inspection.reset();
            error = kOutOfMemory;
            keep_memory_reserve();
        }
        const std::string format =
            inspection ? std::string(container_name(inspection->input.doc.format)) : obj ? "obj" : "";
        if (!inspection) {
            report.unreadable(path, format, error);
            out.flush();
            print_error(path, error);
            status = std::max(status, static_cast<int>(exit_bad_input));
            continue;
        }
        for (const std::string& e : inspection->errors) print_error(path, e);
        if (!inspection->errors.empty()) status = std::max(status, static_cast<int>(exit_bad_input));
        report.begin_file(path, format, *inspection);
        // Each channel's keys are read and, unless they are rows of one table, rendered on
        // the workers, and handed on in channel order; a few channels ahead at most, so
        // that memory stays that of a few channels' text.
        BufferCache buffers(inspection->input.doc);
        const size_t n = inspection->channels.size();
        const unsigned threads = job_count(args.jobs);
        const size_t ahead = 2 * static_cast<size_t>(threads);
        struct Made {
            bool read = false;
            std::optional<ChannelKeys> keys;  // when the report makes the channel's text itself
            std::string text, error;
        };
        std::vector<Made> made(ahead);  // by channel modulo `ahead`, their buffers reused
        run_in_order(
            n, threads,
            [&](size_t k) {
                Made& m = made[k % ahead];
                m.text.clear();
                try {
                    m.keys = channel_keys(*inspection, buffers, k, settings.convention, args.keys, m.error);
                    m.read = m.keys.has_value();
                    if (m.read && report.made_apart()) {
                        report.channel_text(*inspection, k, *m.keys, m.text);
                        m.keys.reset();
                    }
                } catch (const std::bad_alloc&) {  // this channel is too large here; the others are still read
                    m = Made{};
                    m.error = inspection->channels[k].place() + ": " + kOutOfMemory;
                    keep_memory_reserve();
                }
            },
            [&](size_t k) {
                Made& m = made[k % ahead];
                if (!m.read) {
                    out.flush();
                    print_error(path, m.error);
                    status = std::max(status, static_cast<int>(exit_bad_input));
                } else if (m.keys) {
                    report.add(*inspection, k, *m.keys);
                } else {
                    report.add_text(m.text);
                }
                m.keys.reset();
            },
            ahead);
        report.end_file();
        out.flush();
    }
    report.finish();
    return status;
}

int run_inspect(const InspectArgs& args) {
    if (int usage = check_stdin_once(args.files, "inspect")) return usage;
    if (args.animations) return run_inspect_animations(args);
    InspectOptions options;
    options.convention = resolve_convention(args.convention);
    options.world = args.world;
    if (args.scene >= 0) options.scene = args.scene;
    const InspectOutput settings{options.convention, args.world, args.precision, parse_format(args.format)};

    int status = exit_ok;
    OutputBuffer out(&std::cout);
    InspectReport report(settings, out);
    SkinReport skin_report(settings, out);
    if (args.skins)
        skin_report.begin();
    else
        report.begin();
    // Standard input (named once at most) is read here, not on a worker thread.
    std::vector<std::shared_ptr<ByteSource>> stdin_sources(args.files.size());
    std::string stdin_error;
    for (size_t i = 0; i < args.files.size(); ++i)
        if (args.files[i] == "-") stdin_sources[i] = read_stdin_source(stdin_error);
    std::vector<Inspected> files(args.files.size());
    run_in_order(
        files.size(), args.jobs,
        [&](size_t i) {
            try {
                files[i] = inspect_one(args.files[i], args, options, std::move(stdin_sources[i]),
                                       args.files[i] == "-" ? stdin_error : std::string());
            } catch (const std::bad_alloc&) {  // this file is too large here; the others are still read
                files[i] = Inspected{};
                files[i].file.file = args.files[i];
                files[i].file.error = kOutOfMemory;
                files[i].skins.file = args.files[i];
                files[i].skins.error = kOutOfMemory;
                files[i].errors.push_back(kOutOfMemory);
                keep_memory_reserve();  // given back when the allocation failed
            }
        },
        [&](size_t i) {
            Inspected done = std::move(files[i]);
            for (const std::string& e : done.errors) print_error(done.file.file, e);
            for (const std::string& w : done.warnings) print_warning(done.file.file, w);
            if (!done.errors.empty()) status = std::max(status, static_cast<int>(exit_bad_input));
            if (args.skins) {
                skin_report.add(done.skins);
                out.flush();
                return;
            }
            if (!report.fits(done.file)) {
                print_error(done.file.file, std::string("--format csv: ") +
                                                (done.file.obj ? "OBJ objects do not fit the table of glTF nodes"
                                                               : "glTF nodes do not fit the table of OBJ objects") +
                                                " begun by the first file; inspect it separately");
                status = std::max(status, static_cast<int>(exit_bad_input));
                return;
            }
            write_inspect_report(report, done.file, out, args.jobs);
            out.flush();  // before the next file's diagnostics, so a terminal shows them in order
            // Its rows were read again from the file as they were written.
            if (done.file.result && done.file.result->source_changed()) {
                print_error(done.file.file, "the file changed while it was being read: its report may be wrong");
                status = std::max(status, static_cast<int>(exit_bad_input));
            }
        },
        2 * job_count(args.jobs));  // files read ahead of the one being written: memory stays bounded
    if (args.skins)
        skin_report.finish();
    else
        report.finish();
    return status;
}

}  // namespace

Command add_inspect_command(CLI::App& parent) {
    auto args = std::make_shared<InspectArgs>();
    CLI::App* app = parent.add_subcommand("inspect", "Report every node's transform in glTF files (OBJ: objects and groups)");
    app->footer("FILE '-' reads standard input. A file that cannot be read is reported and the others still are.\n");
    app->add_option("files", args->files, "glTF or OBJ files (.gltf, .glb, .obj)")->required()->type_name("FILE");
    CLI::Option* world = app->add_flag("--world", args->world, "also report each node's world transform");
    CLI::Option* scene =
        app->add_option("--scene", args->scene, "only the nodes of scene N (default: every node, orphans too)")
            ->check(integer_check(0, std::numeric_limits<int>::max(), "a scene index, 0 or more"))
            ->type_name("N");
    CLI::Option* animations =
        app->add_flag("--animations", args->animations,
                      "report animation channels instead of nodes: target, path, interpolation, keys, time range")
            ->excludes(world)
            ->excludes(scene);
    app->add_flag("--keys", args->keys,
                  "with --animations, every key: time, value, and rotations as Euler angles without jumps between keys")
        ->needs(animations);
    app->add_flag("--skins", args->skins,
                  "report each skin's joints instead: inverse bind matrices decomposed, and bind pose errors")
        ->excludes(world)
        ->excludes(scene)
        ->excludes(animations);
    app->add_option("--format", args->format, "text, json, jsonl or csv")
        ->check(CLI::IsMember({"text", "json", "jsonl", "csv"}))
        ->capture_default_str();
    add_precision_option(*app, args->precision);
    add_jobs_option(*app, args->jobs, "files read, and a large file's rows made,");
    add_convention_options(*app, args->convention);
    add_input_options(*app, args->input, false, true);
    return {app, [args] { return run_inspect(*args); }};
}

}  // namespace shrt
