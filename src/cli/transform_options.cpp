#include "cli/transform_options.hpp"

#include <cmath>

#include "math/compose.hpp"
#include "math/euler.hpp"
#include "math/quaternion.hpp"
#include "text/matrix_text.hpp"

namespace shrt {

void add_transform_options(CLI::App& app, TransformArgs& args) {
    app.add_option("--translate", args.translate, "translation X,Y,Z")->check(number_list({3}))->type_name("X,Y,Z");
    auto* rotate = app.add_option("--rotate", args.rotate, "Euler angles A,B,C in the order of --order")
                       ->check(number_list({3}))
                       ->type_name("A,B,C");
    auto* quaternion = app.add_option("--quaternion", args.quaternion, "rotation as quaternion X,Y,Z,W (normalised)")
                           ->check(number_list({4}))
                           ->type_name("X,Y,Z,W");
    app.add_option("--scale", args.scale, "scale S or SX,SY,SZ")->check(number_list({1, 3}))->type_name("S|SX,SY,SZ");
    app.add_option("--shear", args.shear, "shear HXY,HXZ,HYZ")->check(number_list({3}))->type_name("HXY,HXZ,HYZ");
    auto* matrix = app.add_option("--matrix", args.matrix, "the whole matrix: 16 numbers (see --layout)")
                       ->check(number_list({16}))
                       ->type_name("M");
    app.add_option("--layout", args.layout, "order of matrix numbers: column-major (as glTF) or row-major")
        ->check(CLI::IsMember({"column-major", "row-major"}))
        ->capture_default_str();
    rotate->excludes(quaternion);
    for (const char* name : {"--translate", "--rotate", "--quaternion", "--scale", "--shear"})
        matrix->excludes(app.get_option(name));
}

void add_preset_option(CLI::App& app, TransformArgs& args) {
    auto* preset = app.add_option("--preset", args.preset,
                                  "a named transform instead of the options above: z-up-to-y-up (-90 degrees about x) "
                                  "or y-up-to-z-up (+90 degrees about x)")
                       ->check(CLI::IsMember({"z-up-to-y-up", "y-up-to-z-up"}))
                       ->type_name("NAME");
    for (const char* name : {"--translate", "--rotate", "--quaternion", "--scale", "--shear", "--matrix"})
        preset->excludes(app.get_option(name));
}

mat3 preset_rotation(const std::string& name) {
    const double s = name == "z-up-to-y-up" ? -1.0 : 1.0;  // sin of the angle; its cos is 0
    mat3 r(1.0);
    r[1] = vec3(0, 0, s);   // y ↦ (0, 0, sin)
    r[2] = vec3(0, -s, 0);  // z ↦ (0, −sin, 0)
    return r;
}

std::optional<mat4> transform_from_args(const TransformArgs& args, const Convention& c, std::string& error) {
    Layout layout = *parse_layout(args.layout);
    if (!args.preset.empty()) return affine(preset_rotation(args.preset), vec3(0.0));
    if (!args.matrix.empty()) return parse_matrix(args.matrix, layout).matrix;
    if (c.orders.size() != 1 && !args.rotate.empty()) {
        error = "--rotate takes one --order, got " + std::to_string(c.orders.size());
        return std::nullopt;
    }

    vec3 t(0.0), s(1.0);
    mat3 r(1.0);
    Shear h;
    if (!args.translate.empty()) {
        auto v = parse_number_list(args.translate);
        t = vec3(v[0], v[1], v[2]);
    }
    if (!args.rotate.empty()) {
        auto v = parse_number_list(args.rotate);
        r = euler_to_matrix(c.orders.front(), c.frame, vec3(v[0], v[1], v[2]), c.unit);
    }
    if (!args.quaternion.empty()) {
        auto v = parse_number_list(args.quaternion);
        double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        if (!(n > 0.0)) {
            error = "--quaternion: zero quaternion has no rotation";
            return std::nullopt;
        }
        r = matrix_from_quaternion(quat(v[3], v[0], v[1], v[2]));
    }
    if (!args.scale.empty()) {
        auto v = parse_number_list(args.scale);
        s = v.size() == 1 ? vec3(v[0]) : vec3(v[0], v[1], v[2]);
    }
    if (!args.shear.empty()) {
        auto v = parse_number_list(args.shear);
        h = Shear{v[0], v[1], v[2]};
    }
    return compose(t, r, h, s);
}

}  // namespace shrt
