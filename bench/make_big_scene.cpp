// Writes a large, valid glTF 2.0 scene for whole-run benchmarks (bench/inspect_scale):
//
//   make_big_scene --nodes N --bin-mb M [--depth D] [--seed S] [--format glb|gltf]
//                  [--meshes K --vertices V [--morph] [--quantized]]
//                  [--anim-channels C [--anim-keys K]] OUT
//
// N nodes in a hierarchy at most D levels deep, a mix of TRS nodes and matrix nodes (plain,
// sheared and mirrored), about half of them drawing a mesh, and a filler bufferView (read
// through an unsigned-byte accessor) so that the binary data is M MB (1 MB = 1,000,000
// bytes; M may be fractional, 0 leaves only the meshes).
// The mesh is one triangle, or with --vertices V, K meshes of V vertices each (a wavy grid
// 100 vertices wide, or floor(sqrt(V)) wide below 200 vertices, with NORMAL, TANGENT, TEXCOORD_0 and indices), the mesh nodes taking
// them in turn; --morph adds a target with POSITION and NORMAL deltas, --quantized stores
// normals and tangents as normalized int8 (KHR_mesh_quantization); --nan-normal puts a
// NaN in the last mesh's normals (in the middle), data a bake must refuse.
// With --format gltf, OUT is the JSON and the binary data goes beside it as OUT's stem + .bin.
// --anim-channels C [--anim-keys K] adds one animation of C channels of K keys (10,000 by
// default) on nodes of their own after the N nodes ("Anim_J", each drawing the first mesh,
// a 4-ary tree below the scene's last root): in every ten channels seven rotations of seven
// nodes, two translations and a scale of three of them. A rotation is mostly a smooth path along the arcs between
// random control rotations a few dozen keys apart (normalised linear interpolation, the
// arcs of slerp); one in seven spins by 90 degrees a segment about the x or z axis, so that
// its Euler angle goes round through 180 degrees, and one in seven holds the middle angle
// of xyz near 90 degrees (gimbal lock), its first and third angles wandering. Translation
// and scale go linearly between random controls. Every eighth channel is STEP, every 32nd
// CUBICSPLINE (tangents from finite differences), the rest LINEAR; the keys share one
// input accessor of float times 1/30 s apart, and the outputs are floats.
//
// The bytes depend only on the arguments: the pseudo-random values come from SplitMix64
// and are turned into numbers with +, -, *, / and sqrt alone (IEEE-exact everywhere, no
// libm sin/cos), and numbers are written in their shortest round-trip form.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/glb.hpp"
#include "text/json_text.hpp"

namespace {

using json = nlohmann::ordered_json;

// SplitMix64 (Steele, Lea, Flood 2014): tiny, and the same sequence on every platform.
class Random {
public:
    explicit Random(uint64_t seed) : state_(seed) {}
    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    size_t index(size_t n) { return static_cast<size_t>(uniform() * static_cast<double>(n)); }
    bool chance(double p) { return uniform() < p; }

    // A unit quaternion (x, y, z, w): a point drawn in the 4-cube, kept when inside the unit
    // ball and not too near the centre, then normalised.
    void quaternion(double q[4]) {
        for (;;) {
            double n2 = 0;
            for (int i = 0; i < 4; ++i) {
                q[i] = uniform(-1, 1);
                n2 += q[i] * q[i];
            }
            if (n2 > 0.01 && n2 <= 1) {
                double n = std::sqrt(n2);
                for (int i = 0; i < 4; ++i) q[i] /= n;
                return;
            }
        }
    }

private:
    uint64_t state_;
};

// Rounded to a multiple of 2^-20 (about 1e-6): exporters write short numbers, and these
// print in at most ~8 significant digits.
double tidy(double v) { return std::round(v * 1048576.0) / 1048576.0; }

// Column-major 3×3 rotation of a unit quaternion.
void rotation_matrix(const double q[4], double r[9]) {
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    r[0] = 1 - 2 * (y * y + z * z), r[1] = 2 * (x * y + z * w), r[2] = 2 * (x * z - y * w);
    r[3] = 2 * (x * y - z * w), r[4] = 1 - 2 * (x * x + z * z), r[5] = 2 * (y * z + x * w);
    r[6] = 2 * (x * z + y * w), r[7] = 2 * (y * z - x * w), r[8] = 1 - 2 * (x * x + y * y);
}

enum class Kind { trs, trs_partial, matrix, sheared, mirrored, identity };

Kind pick_kind(Random& rng) {
    double u = rng.uniform();
    if (u < 0.30) return Kind::trs;
    if (u < 0.40) return Kind::trs_partial;
    if (u < 0.65) return Kind::matrix;
    if (u < 0.80) return Kind::sheared;
    if (u < 0.95) return Kind::mirrored;
    return Kind::identity;
}

const char* kind_name(Kind k) {
    switch (k) {
        case Kind::trs: return "trs";
        case Kind::trs_partial: return "trs_partial";
        case Kind::matrix: return "matrix";
        case Kind::sheared: return "sheared";
        case Kind::mirrored: return "mirrored";
        case Kind::identity: return "identity";
    }
    return "";
}

// What the Khronos glTF-Validator (2.0.0-dev.3.10) checks before it reports
// NODE_MATRIX_NON_TRS: the matrix decomposed as T · R · S (S from the column lengths, R the
// quaternion of the normalised columns) and recomposed has the same maximum absolute column
// sum, within 5e-5. Most sheared matrices pass; the few that do not are drawn again, here
// with half the tolerance since the validator computes in single precision.
double max_column_sum(const double m[16]) {
    double best = 0;
    for (int c = 0; c < 4; ++c) {
        double sum = 0;
        for (int r = 0; r < 4; ++r) sum += std::fabs(m[c * 4 + r]);
        best = std::max(best, sum);
    }
    return best;
}

bool validator_accepts(const double m[16]) {
    const double det = m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
                       m[8] * (m[1] * m[6] - m[5] * m[2]);
    if (det == 0) return false;
    double s[3];
    for (int c = 0; c < 3; ++c)
        s[c] = std::sqrt(m[c * 4] * m[c * 4] + m[c * 4 + 1] * m[c * 4 + 1] + m[c * 4 + 2] * m[c * 4 + 2]);
    if (det < 0) s[0] = -s[0];
    double f[9];
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) f[c * 3 + r] = m[c * 4 + r] / s[c];
    double q[4];  // x y z w, from the (not orthogonal) matrix f, as vector_math does
    const double trace = f[0] + f[4] + f[8];
    if (trace > 0) {
        double c = std::sqrt(trace + 1);
        q[3] = c * 0.5;
        c = 0.5 / c;
        q[0] = (f[5] - f[7]) * c, q[1] = (f[6] - f[2]) * c, q[2] = (f[1] - f[3]) * c;
    } else {
        int b = f[0] < f[4] ? (f[4] < f[8] ? 2 : 1) : (f[0] < f[8] ? 2 : 0);
        int a = (b + 1) % 3, a0 = (b + 2) % 3;
        double c = std::sqrt(f[b * 3 + b] - f[a * 3 + a] - f[a0 * 3 + a0] + 1);
        q[b] = c * 0.5;
        c = 0.5 / c;
        q[3] = (f[a * 3 + a0] - f[a0 * 3 + a]) * c;
        q[a] = (f[b * 3 + a] + f[a * 3 + b]) * c;
        q[a0] = (f[b * 3 + a0] + f[a0 * 3 + b]) * c;
    }
    double r[9];
    rotation_matrix(q, r);
    double back[16];
    for (int c = 0; c < 3; ++c) {
        for (int row = 0; row < 3; ++row) back[c * 4 + row] = r[c * 3 + row] * s[c];
        back[c * 4 + 3] = 0;
    }
    for (int row = 0; row < 4; ++row) back[12 + row] = m[12 + row];
    return std::fabs(max_column_sum(back) - max_column_sum(m)) < 2.5e-5;
}

// Sets the node's transform members for its kind.
void add_transform(json& node, Kind kind, Random& rng) {
    for (;;) {
        double t[3], q[4], s[3];
        for (double& v : t) v = tidy(rng.uniform(-10, 10));
        rng.quaternion(q);
        for (double& v : s) v = tidy(rng.uniform(0.5, 2.0));
        switch (kind) {
            case Kind::identity: return;
            case Kind::trs:
            case Kind::trs_partial: {
                // A partial TRS node leaves out one or two of the three members.
                bool has_t = true, has_r = true, has_s = true;
                if (kind == Kind::trs_partial) {
                    size_t drop = rng.index(3);
                    (drop == 0 ? has_t : drop == 1 ? has_r : has_s) = false;
                    if (rng.chance(0.5)) (drop == 0 ? has_r : has_t) = false;
                }
                if (has_t) node["translation"] = {t[0], t[1], t[2]};
                if (has_r) node["rotation"] = {q[0], q[1], q[2], q[3]};  // full precision: unit length
                if (has_s) node["scale"] = {s[0], s[1], s[2]};
                return;
            }
            case Kind::matrix:
            case Kind::sheared:
            case Kind::mirrored: {
                double r[9];
                rotation_matrix(q, r);
                if (kind == Kind::mirrored) s[rng.index(3)] *= -1;
                // Linear part L = R · K · S, K the identity or an upper unit-triangular shear.
                double k[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
                if (kind == Kind::sheared) {
                    k[3] = tidy(rng.uniform(0.1, 0.6));                         // column 1, row 0
                    if (rng.chance(0.5)) k[6] = tidy(rng.uniform(-0.5, 0.5));  // column 2, row 0
                    if (rng.chance(0.5)) k[7] = tidy(rng.uniform(-0.5, 0.5));  // column 2, row 1
                }
                double m[16] = {};
                for (int col = 0; col < 3; ++col)
                    for (int row = 0; row < 3; ++row) {
                        double v = 0;
                        for (int i = 0; i < 3; ++i) v += r[i * 3 + row] * k[col * 3 + i];
                        m[col * 4 + row] = v * s[col];
                    }
                m[12] = t[0], m[13] = t[1], m[14] = t[2], m[15] = 1;
                if (!validator_accepts(m)) continue;  // draw this node again
                node["matrix"] = std::vector<double>(m, m + 16);
                return;
            }
        }
    }
}

struct Options {
    long long nodes = 10000;
    double bin_mb = 0;
    int depth = 8;
    uint64_t seed = 20240611;
    std::string format = "glb";
    long long meshes = 1;
    long long vertices = 0;  // 0: the one triangle
    bool morph = false;
    bool quantized = false;
    bool nan_normal = false;
    long long anim_channels = 0;  // 0: no animation
    long long anim_keys = 10000;
    std::string out;
};

[[noreturn]] void usage(const std::string& message) {
    if (!message.empty()) std::cerr << "make_big_scene: " << message << "\n";
    std::cerr << "usage: make_big_scene --nodes N --bin-mb M [--depth D] [--seed S] [--format glb|gltf]\n"
                 "                      [--meshes K --vertices V [--morph] [--quantized] [--nan-normal]]\n"
                 "                      [--anim-channels C [--anim-keys K]] OUT\n";
    std::exit(2);
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage(a + " needs a value");
            return argv[++i];
        };
        try {
            if (a == "--nodes") o.nodes = std::stoll(value());
            else if (a == "--bin-mb") o.bin_mb = std::stod(value());
            else if (a == "--depth") o.depth = std::stoi(value());
            else if (a == "--seed") o.seed = std::stoull(value());
            else if (a == "--format") o.format = value();
            else if (a == "--meshes") o.meshes = std::stoll(value());
            else if (a == "--vertices") o.vertices = std::stoll(value());
            else if (a == "--morph") o.morph = true;
            else if (a == "--quantized") o.quantized = true;
            else if (a == "--nan-normal") o.nan_normal = true;
            else if (a == "--anim-channels") o.anim_channels = std::stoll(value());
            else if (a == "--anim-keys") o.anim_keys = std::stoll(value());
            else if (a == "-h" || a == "--help") usage("");
            else if (!a.empty() && a[0] == '-') usage("unknown option " + a);
            else if (o.out.empty()) o.out = a;
            else usage("one OUT only");
        } catch (const std::logic_error&) {
            usage("bad value for " + a);
        }
    }
    if (o.out.empty()) usage("OUT is required");
    if (o.nodes < 1 || o.nodes > 10'000'000) usage("--nodes must be 1..10000000");
    if (!(o.bin_mb >= 0) || o.bin_mb > 3000) usage("--bin-mb must be 0..3000");
    if (o.depth < 1) usage("--depth must be at least 1");
    if (o.format != "glb" && o.format != "gltf") usage("--format is glb or gltf");
    if (o.meshes < 1 || o.meshes > 1'000'000) usage("--meshes must be 1..1000000");
    if (o.vertices != 0 && (o.vertices < 4 || o.vertices > 100'000'000)) usage("--vertices must be 4..100000000");
    if ((o.morph || o.quantized || o.nan_normal || o.meshes > 1) && o.vertices == 0)
        usage("--meshes, --morph, --quantized, --nan-normal need --vertices");
    if (o.nan_normal && o.quantized) usage("--nan-normal needs float normals (not --quantized)");
    if (o.anim_channels < 0 || o.anim_channels > 1'000'000) usage("--anim-channels must be 0..1000000");
    if (o.anim_keys < 2 || o.anim_keys > 1'000'000) usage("--anim-keys must be 2..1000000");
    return o;
}

void put_f32(std::string& out, float v) {
    char b[4];
    std::memcpy(b, &v, 4);  // little-endian hosts only (as GLB itself)
    out.append(b, 4);
}

bool write_file(const std::string& path, const std::string& bytes) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.close();
    if (!f) {
        std::cerr << "make_big_scene: cannot write " << path << "\n";
        return false;
    }
    return true;
}

void put_i8(std::string& out, double v) { out.push_back(static_cast<char>(static_cast<int8_t>(std::lround(v * 127)))); }

// Appends `bytes` as a 4-byte aligned bufferView and an accessor over it.
struct Blob {
    std::string& bin;
    json& views;
    json& accessors;
    size_t add(const std::string& bytes, json accessor, std::optional<int> target, size_t stride = 0) {
        while (bin.size() % 4) bin.push_back('\0');
        json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}};
        if (stride) view["byteStride"] = stride;
        if (target) view["target"] = *target;
        bin += bytes;
        views.push_back(std::move(view));
        accessor["bufferView"] = views.size() - 1;
        accessors.push_back(std::move(accessor));
        return accessors.size() - 1;
    }
};

// A wavy grid of `v` vertices, 100 wide (small meshes, as in node-heavy scenes, are about
// square): positions, unit normals, unit tangents with w ±1,
// texture coordinates and triangle indices; the optional morph target lifts it.
json make_grid_mesh(size_t index, size_t v, const Options& o, Random& rng, Blob& blob) {
    const size_t width = v >= 200 ? 100 : static_cast<size_t>(std::sqrt(static_cast<double>(v))), rows = v / width;
    std::string pos, nrm, tan, uv, idx, dpos, dnrm;
    float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    float dlo[3] = {INFINITY, INFINITY, INFINITY}, dhi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t k = 0; k < v; ++k) {
        const float p[3] = {static_cast<float>(k % width) * 0.01f, static_cast<float>(k / width) * 0.01f,
                            static_cast<float>(tidy(rng.uniform(-0.05, 0.05)))};
        for (int c = 0; c < 3; ++c) put_f32(pos, p[c]), lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
        double q[4];
        rng.quaternion(q);  // its first three components, normalised, give a unit direction
        const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        const double nv[3] = {q[0] / n, q[1] / n, q[2] / n};
        // A unit tangent perpendicular to the normal: normalize(cross(normal, axis)).
        double t[3] = {nv[1] * 0 - nv[2] * 1, nv[2] * 0 - nv[0] * 0, nv[0] * 1 - nv[1] * 0};
        const double tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
        for (double& c : t) c = tl > 1e-6 ? c / tl : 1.0 / std::sqrt(3.0);
        const double w = rng.chance(0.5) ? 1.0 : -1.0;
        if (o.quantized) {
            for (double c : nv) put_i8(nrm, c);
            nrm.push_back('\0');
            for (double c : t) put_i8(tan, c);
            put_i8(tan, w);
        } else if (o.nan_normal && index + 1 == static_cast<size_t>(o.meshes) && k == v / 2) {
            for (int c = 0; c < 3; ++c) put_f32(nrm, std::nanf(""));
            for (double c : t) put_f32(tan, static_cast<float>(c));
            put_f32(tan, static_cast<float>(w));
        } else {
            for (double c : nv) put_f32(nrm, static_cast<float>(c));
            for (double c : t) put_f32(tan, static_cast<float>(c));
            put_f32(tan, static_cast<float>(w));
        }
        put_f32(uv, p[0]), put_f32(uv, p[1]);
        if (o.morph) {
            const float d[3] = {0, 0, static_cast<float>(tidy(rng.uniform(0, 0.1)))};
            for (int c = 0; c < 3; ++c) put_f32(dpos, d[c]), dlo[c] = std::min(dlo[c], d[c]), dhi[c] = std::max(dhi[c], d[c]);
            for (double c : {0.0, 0.0, 0.0}) put_f32(dnrm, static_cast<float>(c + tidy(rng.uniform(-0.1, 0.1))));
        }
    }
    const bool wide = v > 65535;
    for (size_t r = 0; r + 1 < rows; ++r)
        for (size_t c = 0; c + 1 < width; ++c) {
            const uint32_t a = static_cast<uint32_t>(r * width + c), b = a + 1, d = a + static_cast<uint32_t>(width), e = d + 1;
            for (uint32_t i : {a, b, e, a, e, d}) {
                if (wide) idx.append(reinterpret_cast<const char*>(&i), 4);
                else idx.push_back(static_cast<char>(i & 0xFF)), idx.push_back(static_cast<char>(i >> 8));
            }
        }
    auto vec = [&](const char* type, int comp, size_t count) {
        return json{{"componentType", comp}, {"count", count}, {"type", type}};
    };
    json attributes;
    json a = vec("VEC3", 5126, v);
    a["min"] = {lo[0], lo[1], lo[2]}, a["max"] = {hi[0], hi[1], hi[2]};
    attributes["POSITION"] = blob.add(pos, a, 34962);
    json na = vec("VEC3", o.quantized ? 5120 : 5126, v), ta = vec("VEC4", o.quantized ? 5120 : 5126, v);
    if (o.quantized) na["normalized"] = true, ta["normalized"] = true;
    attributes["NORMAL"] = blob.add(nrm, na, 34962, o.quantized ? 4 : 0);
    attributes["TANGENT"] = blob.add(tan, ta, 34962);
    attributes["TEXCOORD_0"] = blob.add(uv, vec("VEC2", 5126, v), 34962);
    const size_t indices = blob.add(idx, vec("SCALAR", wide ? 5125 : 5123, 6 * (rows - 1) * (width - 1)), 34963);
    json primitive = {{"attributes", attributes}, {"indices", indices}};
    if (o.morph) {
        json d = vec("VEC3", 5126, v);
        d["min"] = {dlo[0], dlo[1], dlo[2]}, d["max"] = {dhi[0], dhi[1], dhi[2]};
        primitive["targets"] = {{{"POSITION", blob.add(dpos, d, 34962)}, {"NORMAL", blob.add(dnrm, vec("VEC3", 5126, v), 34962)}}};
    }
    json mesh = {{"name", "Grid_" + std::to_string(index)}, {"primitives", {primitive}}};
    if (o.morph) mesh["weights"] = {0.5};
    return mesh;
}


// ---- --anim-channels: one large animation ------------------------------------------------

struct Quat {
    double x = 0, y = 0, z = 0, w = 1;
};

Quat mul(const Quat& a, const Quat& b) {  // a · b: b first, then a
    return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
double dot(const Quat& a, const Quat& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
Quat normalized(const Quat& q) {
    const double n = std::sqrt(dot(q, q));
    return {q.x / n, q.y / n, q.z / n, q.w / n};
}
// The rotation by 2·atan(t) about the unit axis (ax, ay, az), from the tangent of its half
// angle with no libm trigonometry: normalize(t·axis, 1).
Quat half_tan(double ax, double ay, double az, double t) { return normalized({ax * t, ay * t, az * t, 1}); }
// A random rotation near the identity: each half-angle tangent component within ±r.
Quat small_rotation(Random& rng, double r) {
    return normalized({rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r), 1});
}
// The spin by h · 45° of half angle (h · 90° of rotation) about axis 0 (x) or 2 (z).
Quat spin(int axis, long long h) {
    const double r = std::sqrt(0.5);
    const double c[8] = {1, r, 0, -r, -1, -r, 0, r}, s[8] = {0, r, 1, r, 0, -r, -1, -r};
    const int i = static_cast<int>(((h % 8) + 8) % 8);
    Quat q{0, 0, 0, c[i]};
    (axis == 0 ? q.x : q.z) = s[i];
    return q;
}

enum class Motion { wander, spin, gimbal, translation, scale };

struct AnimationStats {
    size_t rotations = 0, translations = 0, scales = 0, linear = 0, step = 0, cubic = 0;
};

// The keys of one channel, `width` doubles a key, made segment by segment between controls.
std::vector<double> channel_values(Motion motion, size_t keys, Random& rng) {
    const int width = motion == Motion::translation || motion == Motion::scale ? 3 : 4;
    std::vector<double> v(keys * width);
    const int axis = rng.chance(0.5) ? 0 : 2, turn = rng.chance(0.5) ? 1 : -1;
    const Quat tilt = small_rotation(rng, 0.2);
    double gz = rng.uniform(-0.5, 0.5), gx = rng.uniform(-0.5, 0.5);  // the gimbal's wandering tangents
    long long segment = 0;
    auto control = [&](const Quat& previous) -> Quat {
        switch (motion) {
            case Motion::wander: return normalized(mul(previous, small_rotation(rng, 0.35)));
            case Motion::spin: return axis == 2 ? mul(spin(2, turn * segment), tilt) : mul(tilt, spin(0, turn * segment));
            case Motion::gimbal: {
                gz = std::clamp(gz + rng.uniform(-0.3, 0.3), -1.0, 1.0);
                gx = std::clamp(gx + rng.uniform(-0.3, 0.3), -1.0, 1.0);
                Quat q = mul(half_tan(0, 0, 1, gz), mul(half_tan(0, 1, 0, rng.uniform(0.93, 1.07)), half_tan(1, 0, 0, gx)));
                if (dot(q, previous) < 0) q = {-q.x, -q.y, -q.z, -q.w};
                return q;
            }
            default: {
                const double lo = motion == Motion::scale ? 0.5 : -10, hi = motion == Motion::scale ? 2.0 : 10;
                return {tidy(rng.uniform(lo, hi)), tidy(rng.uniform(lo, hi)), tidy(rng.uniform(lo, hi)), 0};
            }
        }
    };
    Quat a = motion == Motion::wander ? small_rotation(rng, 1.0) : control(Quat{});
    for (size_t k0 = 0; k0 < keys;) {
        const size_t length = 20 + rng.index(100);
        ++segment;
        const Quat b = control(a);
        for (size_t k = k0; k < std::min(keys, k0 + length); ++k) {
            const double t = static_cast<double>(k - k0) / static_cast<double>(length);
            Quat q{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t, a.w + (b.w - a.w) * t};
            if (width == 4) q = normalized(q);
            double* out = &v[k * width];
            out[0] = q.x, out[1] = q.y, out[2] = q.z;
            if (width == 4) out[3] = q.w;
        }
        a = b, k0 += length;
    }
    return v;
}

// The animation, with its keys added to `blob` and its nodes to `nodes`, the nodes to be
// numbered from `first`.
json make_animation(const Options& o, Blob& blob, size_t first, json& nodes, AnimationStats& stats) {
    Random rng(o.seed ^ 0xA1313A7Eull);  // its own stream: the scene does not depend on it
    const size_t channels = static_cast<size_t>(o.anim_channels), keys = static_cast<size_t>(o.anim_keys);
    std::string times;
    for (size_t k = 0; k < keys; ++k) put_f32(times, static_cast<float>(static_cast<double>(k) / 30.0));
    const double last = static_cast<float>(static_cast<double>(keys - 1) / 30.0);
    const size_t input = blob.add(times, {{"componentType", 5126}, {"count", keys}, {"type", "SCALAR"},
                                          {"min", {0.0}}, {"max", {last}}}, std::nullopt);
    const size_t anim_nodes = 7 * (channels / 10) + std::min<size_t>(channels % 10, 7);
    std::vector<std::vector<size_t>> children(anim_nodes);
    for (size_t j = 1; j < anim_nodes; ++j) children[(j - 1) / 4].push_back(first + j);
    for (size_t j = 0; j < anim_nodes; ++j) {
        json node = {{"name", "Anim_" + std::to_string(j)}, {"mesh", 0}};
        if (!children[j].empty()) node["children"] = children[j];
        nodes.push_back(std::move(node));
    }
    json samplers = json::array(), list = json::array();
    std::string bytes;
    for (size_t c = 0; c < channels; ++c) {
        const size_t in_block = c % 10;
        const size_t node = first + 7 * (c / 10) + (in_block < 7 ? in_block : in_block - 7);
        const Motion motion = in_block == 3 ? Motion::spin
                              : in_block == 5 ? Motion::gimbal
                              : in_block < 7  ? Motion::wander
                              : in_block < 9  ? Motion::translation
                                              : Motion::scale;
        const char* path = motion == Motion::translation ? "translation" : motion == Motion::scale ? "scale" : "rotation";
        ++(motion == Motion::translation ? stats.translations : motion == Motion::scale ? stats.scales : stats.rotations);
        const bool cubic = c % 32 == 13, step = !cubic && c % 8 == 5;
        ++(cubic ? stats.cubic : step ? stats.step : stats.linear);
        const int width = motion == Motion::translation || motion == Motion::scale ? 3 : 4;
        const std::vector<double> v = channel_values(motion, keys, rng);
        bytes.clear();
        for (size_t k = 0; k < keys; ++k) {
            const double* value = &v[k * width];
            if (!cubic) {
                for (int i = 0; i < width; ++i) put_f32(bytes, static_cast<float>(value[i]));
                continue;
            }
            // In- and out-tangents (per second) from the neighbours, one-sided at the ends.
            const size_t lo = k ? k - 1 : k, hi = k + 1 < keys ? k + 1 : k;
            const double dt = static_cast<double>(hi - lo) / 30.0;
            float tangent[4];
            for (int i = 0; i < width; ++i) tangent[i] = static_cast<float>((v[hi * width + i] - v[lo * width + i]) / dt);
            for (int i = 0; i < width; ++i) put_f32(bytes, tangent[i]);
            for (int i = 0; i < width; ++i) put_f32(bytes, static_cast<float>(value[i]));
            for (int i = 0; i < width; ++i) put_f32(bytes, tangent[i]);
        }
        const size_t output = blob.add(bytes, {{"componentType", 5126}, {"count", cubic ? 3 * keys : keys},
                                               {"type", width == 4 ? "VEC4" : "VEC3"}}, std::nullopt);
        samplers.push_back({{"input", input}, {"output", output},
                            {"interpolation", cubic ? "CUBICSPLINE" : step ? "STEP" : "LINEAR"}});
        list.push_back({{"sampler", c}, {"target", {{"node", node}, {"path", path}}}});
    }
    return {{"name", "Big"}, {"channels", std::move(list)}, {"samplers", std::move(samplers)}};
}

}  // namespace

int main(int argc, char** argv) {
    const Options o = parse(argc, argv);
    Random rng(o.seed);
    const size_t n = static_cast<size_t>(o.nodes);

    // Binary data: the meshes, then the filler.
    std::string bin;
    json views = json::array(), accessors = json::array(), meshes = json::array();
    Blob blob{bin, views, accessors};
    if (o.vertices == 0) {
        std::string pos, idx;
        const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        for (float v : p) put_f32(pos, v);
        for (uint16_t i : {0, 1, 2}) idx.push_back(static_cast<char>(i)), idx.push_back('\0');
        json position = {{"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}};
        const size_t pa = blob.add(pos, position, 34962);
        const size_t ia = blob.add(idx, {{"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}, 34963);
        meshes.push_back({{"name", "Triangle"}, {"primitives", {{{"attributes", {{"POSITION", pa}}}, {"indices", ia}}}}});
    } else {
        Random mesh_rng(o.seed ^ 0x3E5Bull);  // its own stream: the nodes do not depend on the meshes
        for (long long k = 0; k < o.meshes; ++k)
            meshes.push_back(make_grid_mesh(static_cast<size_t>(k), static_cast<size_t>(o.vertices), o, mesh_rng, blob));
    }
    json animation, anim_nodes = json::array();
    AnimationStats anim;
    if (o.anim_channels > 0) animation = make_animation(o, blob, n, anim_nodes, anim);
    while (bin.size() % 4) bin.push_back('\0');  // align the filler to 4
    const size_t filler_at = bin.size();
    const auto wanted = static_cast<size_t>(std::llround(o.bin_mb * 1e6));
    const size_t filler = wanted > filler_at ? wanted - filler_at : 0;
    bin.reserve(filler_at + filler);
    Random filler_rng(o.seed ^ 0xF111E4ull);  // its own stream: the nodes do not depend on M
    for (size_t i = 0; i < filler; i += 8) {
        uint64_t r = filler_rng.next();
        bin.append(reinterpret_cast<const char*>(&r), std::min<size_t>(8, filler - i));
    }

    // Hierarchy: the first few nodes are roots; every later node picks a random parent among
    // the earlier nodes that are less than depth-1 levels deep.
    const size_t roots = std::min<size_t>(n, 8);
    std::vector<int> level(n, 0);
    std::vector<std::vector<size_t>> children(n);
    std::vector<size_t> can_parent;
    for (size_t i = 0; i < n; ++i) {
        if (i >= roots) {
            size_t p = can_parent[rng.index(can_parent.size())];
            children[p].push_back(i);
            level[i] = level[p] + 1;
        }
        if (level[i] + 1 < o.depth) can_parent.push_back(i);
    }

    json doc;
    doc["asset"] = {{"version", "2.0"}, {"generator", "shrt bench/make_big_scene"}};
    doc["scene"] = 0;
    json root_list = json::array();
    for (size_t i = 0; i < roots; ++i) root_list.push_back(i);
    doc["scenes"] = {{{"name", "Big"}, {"nodes", root_list}}};

    json nodes = json::array();
    size_t counts[6] = {};
    size_t mesh_users = 0;
    for (size_t i = 0; i < n; ++i) {
        json node;
        const Kind kind = pick_kind(rng);
        ++counts[static_cast<int>(kind)];
        node["name"] = std::string(kind_name(kind)) + "_" + std::to_string(i);
        if (!children[i].empty()) node["children"] = children[i];
        if (rng.chance(0.5)) node["mesh"] = mesh_users++ % meshes.size();
        add_transform(node, kind, rng);
        nodes.push_back(std::move(node));
    }
    if (!anim_nodes.empty()) {  // below the last root
        nodes[roots - 1]["children"].push_back(n);
        for (json& node : anim_nodes) nodes.push_back(std::move(node));
    }
    doc["nodes"] = std::move(nodes);
    doc["meshes"] = std::move(meshes);
    if (!animation.is_null()) doc["animations"] = json::array({std::move(animation)});
    if (o.quantized) doc["extensionsUsed"] = doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    if (filler > 0) {
        views.push_back({{"buffer", 0}, {"byteOffset", filler_at}, {"byteLength", filler}, {"name", "filler"}});
        accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", 5121}, {"count", filler},
                             {"type", "SCALAR"}, {"name", "filler"}});
    }
    doc["accessors"] = std::move(accessors);
    doc["bufferViews"] = std::move(views);

    std::filesystem::path out(o.out);
    std::filesystem::path bin_path = out;
    bin_path.replace_extension(".bin");
    json buffer = {{"byteLength", bin.size()}};
    if (o.format == "gltf") buffer = {{"uri", bin_path.filename().string()}, {"byteLength", bin.size()}};
    doc["buffers"] = json::array({buffer});

    const std::string text = shrt::dump_json(doc, -1);
    bool ok = o.format == "glb" ? write_file(o.out, shrt::write_glb(text, &bin))
                                : write_file(o.out, text + "\n") && write_file(bin_path.string(), bin);
    if (!ok) return 1;
    std::cerr << "make_big_scene: " << o.out << ": " << n << " nodes (";
    for (int k = 0; k < 6; ++k)
        std::cerr << (k ? ", " : "") << counts[k] << " " << kind_name(static_cast<Kind>(k));
    int max_level = 0;
    for (int l : level) max_level = std::max(max_level, l);
    std::cerr << "), " << max_level + 1 << " levels, JSON " << text.size() << " bytes, BIN " << bin.size()
              << " bytes";
    if (o.anim_channels > 0)
        std::cerr << "; animation of " << o.anim_channels << " channels of " << o.anim_keys << " keys ("
                  << anim.rotations << " rotation, " << anim.translations << " translation, " << anim.scales
                  << " scale; " << anim.linear << " LINEAR, " << anim.step << " STEP, " << anim.cubic
                  << " CUBICSPLINE) on " << anim_nodes.size() << " nodes more";
    std::cerr << "\n";
    return 0;
}
