// shrt apply: one transform given on the command line, applied to glTF scenes (a new
// root node per scene, see ops/apply_root.hpp) or to an OBJ file's vertex data
// (streamed, see obj/apply_obj.hpp).
#include <algorithm>
#include <memory>
#include <thread>

#include "cli/command.hpp"
#include "cli/diagnostics.hpp"
#include "cli/exit_code.hpp"
#include "cli/free_later.hpp"
#include "cli/input_options.hpp"
#include "cli/number_checks.hpp"
#include "cli/output_options.hpp"
#include "cli/transform_options.hpp"
#include "io/atomic_file.hpp"
#include "obj/apply_obj.hpp"
#include "ops/apply_root.hpp"
#include "ops/bake_transforms.hpp"
#include "report/bake_report.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

struct ApplyArgs {
    std::vector<std::string> files;
    OutputArgs out;
    TransformArgs transform;
    ConventionArgs convention;  // the angles of --rotate
    InputArgs input;
    int precision = 0;  // 0: shortest at float precision
    bool bake = false;
    bool quiet = false;
};

// What every input gets.
struct ApplyPlan {
    mat4 m{1.0};
    ApplyRootOptions root;
    ObjApplyOptions obj;
};

// --input-format, else the extension, else the first bytes.
AssetKind input_kind(const std::string& input, const std::string& input_format, InputStream& stream,
                     std::string& error, bool& read_failed) {
    if (input_format == "obj") return AssetKind::obj;
    if (input_format == "gltf") return AssetKind::gltf;
    if (input_format == "glb") return AssetKind::glb;
    if (input != "-") {
        AssetKind by_name = kind_from_extension(input);
        if (by_name != AssetKind::unknown) return by_name;
    }
    std::string_view head;
    read_failed = !stream.peek(4096, head, error);
    return kind_from_bytes(head);
}

std::string output_name(const std::string& output) { return output == "-" ? "standard output" : output; }

// Refuses a conversion between OBJ and glTF, which apply does not do.
bool output_matches(bool obj, const std::string& output, const std::string& output_format) {
    AssetKind by_name = kind_from_extension(output);
    if (obj && ((!output_format.empty() && output_format != "obj") ||
                (output_format.empty() && (by_name == AssetKind::gltf || by_name == AssetKind::glb)))) {
        print_error(output, "the input is OBJ and is written as OBJ; apply does not convert it to glTF");
        return false;
    }
    if (!obj && (output_format == "obj" || (output_format.empty() && by_name == AssetKind::obj))) {
        print_error(output, "the input is glTF and is written as glTF; apply does not convert it to OBJ");
        return false;
    }
    return true;
}

int apply_gltf(Document& doc, const std::string& input, const ApplyArgs& args, const ApplyPlan& plan,
               OutputWriter& outputs) {
    std::vector<std::string> inputs = inputs_of(doc, input);
    ApplyRootResult r = apply_root(doc.json, plan.m, plan.root);
    print_outcome(input, {}, r.warnings, r.errors, args.quiet);
    if (!r.ok) return exit_bad_input;
    if (args.bake) {
        // The roots apply_root made carry M; baking writes it, with every other node
        // transform, into the vertex data (every scene: each got a root).
        BakeOptions options;
        options.all_scenes = true;
        BakeResult b = bake_transforms(doc, options);
        print_outcome(input, kept_transform_notes(b.kept), b.warnings, b.errors, args.quiet);
        if (!b.ok) return exit_bad_input;
    }
    return outputs.write(doc, input, std::move(inputs));
}

int apply_obj_file(InputStream& in, const std::string& input, const std::string& output, const ApplyArgs& args,
                   const ApplyPlan& plan, OutputWriter& outputs) {
    std::string error;
    AtomicFileWriter out;
    if (!out.open(output, error, output_durability(args.out))) {
        print_error(output, error);
        return exit_write_failed;
    }
    ObjApplyResult r = apply_obj(in, out, plan.obj);
    using Failure = LinePipelineResult::Failure;
    switch (r.run.failure) {
        case Failure::none: break;
        case Failure::line:  // line 0: the file as a whole (UTF-16, say), as inspect and lint name it
            print_error(r.run.line == 0 ? input : input + ":" + std::to_string(r.run.line), r.run.error);
            return exit_bad_input;
        case Failure::read: print_error(input, r.run.error); return exit_bad_input;
        case Failure::write: print_error(output_name(output), r.run.error); return exit_write_failed;
    }
    if (!out.commit(error)) {
        print_error(output_name(output), error);
        return exit_write_failed;
    }
    if (!args.quiet && r.counts.zero_normals > 0)
        print_warning(input, std::to_string(r.counts.zero_normals) +
                                 (r.counts.zero_normals == 1 ? " normal maps" : " normals map") +
                                 " to zero length under the transform; left as written");
    outputs.record(output, {input});
    return exit_ok;
}

int apply_one(const std::string& input, const ApplyArgs& args, const ApplyPlan& plan, OutputWriter& outputs) {
    const std::string& output = output_for(args.out, input);
    std::string error;
    std::unique_ptr<InputStream> stream = InputStream::open(input, error);
    if (!stream) {
        print_error(input, error);
        return exit_bad_input;
    }
    bool read_failed = false;
    AssetKind kind = input_kind(input, args.input.input_format, *stream, error, read_failed);
    if (read_failed) {
        print_error(input, error);
        return exit_bad_input;
    }
    if (!output_matches(kind == AssetKind::obj, output, args.out.output_format)) return exit_usage;
    if (kind == AssetKind::obj) {
        if (args.bake) {
            print_error(input, "--bake is for glTF; an OBJ file has its vertices transformed anyway");
            return exit_usage;
        }
        return apply_obj_file(*stream, input, output, args, plan, outputs);
    }

    LoadOptions load = resolve_input(args.input);
    std::optional<Document> doc;
    if (input == "-") {
        std::string bytes;
        if (stream->read_rest(bytes, error))
            doc = load_document_from(memory_source(std::move(bytes)), input, ".", load, error);
    } else {
        stream.reset();
        doc = load_document(input, load, error);
    }
    if (!doc) {
        print_error(input, error);
        return exit_bad_input;
    }
    int status = apply_gltf(*doc, input, args, plan, outputs);
    free_later_value(std::move(*doc));
    return status;
}

int run_apply(const ApplyArgs& args) {
    std::string error;
    std::optional<mat4> m = transform_from_args(args.transform, resolve_convention(args.convention), error);
    if (!m) {
        print_error("", error + " (see 'shrt apply --help')");
        return exit_usage;
    }
    const vec4 bottom((*m)[0][3], (*m)[1][3], (*m)[2][3], (*m)[3][3]);
    if (bottom != vec4(0, 0, 0, 1)) {
        print_error("", "the matrix's bottom row is " +
                            join_significant({bottom.x, bottom.y, bottom.z, bottom.w}, 17) +
                            ", not 0 0 0 1: apply takes affine transforms only (numbers in row-major order need "
                            "--layout row-major)");
        return exit_usage;
    }
    if (int usage = check_output_args(args.out, args.files, "apply", OutputFormats::gltf_or_obj)) return usage;
    ApplyPlan plan;
    plan.m = *m;
    plan.obj.transform = *m;
    plan.obj.precision = args.precision;
    // Each worker holds chunks in memory: their number bounds the memory used.
    plan.obj.chunks.threads = std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
    OutputWriter outputs(args.out);
    return outputs.for_each(args.files, [&](const std::string& file) { return apply_one(file, args, plan, outputs); });
}

}  // namespace

Command add_apply_command(CLI::App& parent) {
    auto args = std::make_shared<ApplyArgs>();
    CLI::App* app = parent.add_subcommand("apply", "Apply one transform to a glTF scene or an OBJ file");
    app->footer(
        "M = T*R*H*S from the transform options (none given: the identity), or a --preset.\n"
        "glTF: each scene gets a root node carrying M above its former roots; nothing else changes.\n"
        "OBJ: v by M, vn by the normal matrix, faces reversed under a mirror; every other byte kept.\n"
        "The format is the input's: -o's extension chooses .gltf or .glb for glTF.\n");
    app->add_option("files", args->files, "glTF or OBJ file(s) ('-' is standard input)")->required()->type_name("FILE");
    add_output_options(*app, args->out, OutputFormats::gltf_or_obj);
    add_transform_options(*app, args->transform);
    add_preset_option(*app, args->transform);
    add_angle_options(*app, args->convention);
    add_input_options(*app, args->input, true, true);
    app->add_flag("--bake", args->bake, "glTF: also bake the transforms into the vertex data (as shrt bake does)");
    app->add_option("--precision", args->precision,
                    "OBJ: significant digits of the numbers written (default: the shortest that reads back as the "
                    "same float)")
        ->check(integer_check(1, 17))
        ->type_name("N");
    app->add_flag("-q,--quiet", args->quiet, "no warnings on standard error");
    return {app, [args] { return run_apply(*args); }};
}

}  // namespace shrt
