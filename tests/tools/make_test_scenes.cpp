// Writes the glTF scenes the tests and the README demo use, byte for byte the same on
// every run: make_test_scenes OUTPUT_DIR. The files are committed (tests/data/, data/);
// a test regenerates them and compares, so a change here shows up as a reviewed diff.
//
// What the scenes hold: a four-deep hierarchy, a mesh shared by a mirrored and a plain
// node, sheared, singular and identity matrices, an animated TRS node, a skin, a camera,
// extensions and extras on many objects (null, [], {} and a 64-bit integer among them),
// an external buffer and image (scene.gltf), data URIs (embedded.gltf), and a GLB; small
// files for single cases (skin-traps.gltf for the skins, flatten-traps.gltf for flatten), an OBJ (groups.obj),
// animations.gltf (a channel for each animation check of lint and for inspect
// --animations), and bake.gltf, the cases of shrt bake (tools/bake_scene.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bake_scene.hpp"
#include "gltf/glb.hpp"
#include "gltf/uri.hpp"
#include "text/json_text.hpp"

namespace {

using json = nlohmann::ordered_json;

// Little-endian binary builder with 4-byte aligned views.
struct Bin {
    std::string bytes;
    void align() {
        while (bytes.size() % 4) bytes.push_back('\0');
    }
    void f32(float v) {
        char b[4];
        std::memcpy(b, &v, 4);
        bytes.append(b, 4);
    }
    void u16(uint16_t v) {
        bytes.push_back(static_cast<char>(v & 0xFF));
        bytes.push_back(static_cast<char>(v >> 8));
    }
    void u8(uint8_t v) { bytes.push_back(static_cast<char>(v)); }
};

uint32_t crc32(const std::string& data) {
    uint32_t c = 0xFFFFFFFFu;
    for (unsigned char byte : data) {
        c ^= byte;
        for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
}

void be32(std::string& out, uint32_t v) {
    for (int i = 3; i >= 0; --i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

// A 2×2 RGBA PNG with an uncompressed (stored) deflate stream: no zlib needed.
std::string tiny_png() {
    std::string raw;
    const unsigned char pixels[2][8] = {{255, 0, 0, 255, 0, 255, 0, 255}, {0, 0, 255, 255, 255, 255, 255, 255}};
    for (const auto& row : pixels) {
        raw.push_back('\0');  // filter: none
        raw.append(reinterpret_cast<const char*>(row), 8);
    }
    std::string z = "\x78\x01";
    z.push_back('\x01');  // final stored block
    uint16_t len = static_cast<uint16_t>(raw.size());
    z.push_back(static_cast<char>(len & 0xFF));
    z.push_back(static_cast<char>(len >> 8));
    z.push_back(static_cast<char>(~len & 0xFF));
    z.push_back(static_cast<char>((~len >> 8) & 0xFF));
    z += raw;
    uint32_t a = 1, b = 0;
    for (unsigned char ch : raw) a = (a + ch) % 65521, b = (b + a) % 65521;
    be32(z, b << 16 | a);

    auto chunk = [](const char* type, const std::string& data) {
        std::string c;
        be32(c, static_cast<uint32_t>(data.size()));
        std::string body = std::string(type, 4) + data;
        c += body;
        be32(c, crc32(body));
        return c;
    };
    std::string ihdr;
    be32(ihdr, 2);
    be32(ihdr, 2);
    ihdr += std::string("\x08\x06\x00\x00\x00", 5);  // 8-bit RGBA
    return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

struct Geometry {
    Bin bin;
    json buffer_views = json::array();
    json accessors = json::array();

    int view(size_t offset, size_t length, std::optional<int> target) {
        json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
        if (target) v["target"] = *target;
        buffer_views.push_back(v);
        return static_cast<int>(buffer_views.size() - 1);
    }
    int accessor(json a) {
        accessors.push_back(std::move(a));
        return static_cast<int>(accessors.size() - 1);
    }
};

// One triangle with normals, tangents and texture coordinates; a skinned copy of it;
// animation keyframes; inverse bind matrices.
Geometry build_geometry() {
    Geometry g;
    Bin& b = g.bin;
    // positions
    size_t at = b.bytes.size();
    const float pos[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (const auto& p : pos)
        for (float v : p) b.f32(v);
    int pv = g.view(at, 36, 34962);
    g.accessor({{"bufferView", pv}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                {"min", {0.0, 0.0, 0.0}}, {"max", {1.0, 1.0, 0.0}},
                {"extensions", {{"EXT_example_accessor", {{"kept", true}}}}}});
    // normals
    at = b.bytes.size();
    for (int i = 0; i < 3; ++i) b.f32(0), b.f32(0), b.f32(1);
    int nv = g.view(at, 36, 34962);
    g.accessor({{"bufferView", nv}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
    // tangents
    at = b.bytes.size();
    for (int i = 0; i < 3; ++i) b.f32(1), b.f32(0), b.f32(0), b.f32(1);
    int tv = g.view(at, 48, 34962);
    g.accessor({{"bufferView", tv}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}});
    // texture coordinates
    at = b.bytes.size();
    const float uv[3][2] = {{0, 1}, {1, 1}, {0, 0}};
    for (const auto& t : uv) b.f32(t[0]), b.f32(t[1]);
    int uvv = g.view(at, 24, 34962);
    g.accessor({{"bufferView", uvv}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
    // indices
    at = b.bytes.size();
    b.u16(0), b.u16(1), b.u16(2);
    b.align();
    int iv = g.view(at, 6, 34963);
    g.accessor({{"bufferView", iv}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
    // joints (u8 vec4) and weights (float vec4)
    at = b.bytes.size();
    for (int i = 0; i < 3; ++i) b.u8(0), b.u8(1), b.u8(0), b.u8(0);
    int jv = g.view(at, 12, 34962);
    g.accessor({{"bufferView", jv}, {"componentType", 5121}, {"count", 3}, {"type", "VEC4"}});
    at = b.bytes.size();
    for (int i = 0; i < 3; ++i) b.f32(0.5f), b.f32(0.5f), b.f32(0), b.f32(0);
    int wv = g.view(at, 48, 34962);
    g.accessor({{"bufferView", wv}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}});
    // inverse bind matrices: identity and a translation by -1 in y
    at = b.bytes.size();
    for (int m = 0; m < 2; ++m)
        for (int i = 0; i < 16; ++i) b.f32(i % 5 == 0 ? 1.0f : (m == 1 && i == 13 ? -1.0f : 0.0f));
    int ibm = g.view(at, 128, std::nullopt);
    g.accessor({{"bufferView", ibm}, {"componentType", 5126}, {"count", 2}, {"type", "MAT4"}});
    // animation: times and rotations
    at = b.bytes.size();
    b.f32(0), b.f32(1);
    int times = g.view(at, 8, std::nullopt);
    g.accessor({{"bufferView", times}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"},
                {"min", {0.0}}, {"max", {1.0}}});
    at = b.bytes.size();
    b.f32(0), b.f32(0), b.f32(0), b.f32(1);
    b.f32(0), b.f32(0), b.f32(0.70710677f), b.f32(0.70710677f);
    int rots = g.view(at, 32, std::nullopt);
    g.accessor({{"bufferView", rots}, {"componentType", 5126}, {"count", 2}, {"type", "VEC4"}});
    return g;
}

json column_major(std::initializer_list<double> values) { return json(std::vector<double>(values)); }

// The node tree, meshes, skin, camera and animation; buffer and image entries are added by
// the caller, which decides where the bytes live.
json build_scene(const Geometry& g) {
    json doc;
    doc["asset"] = {{"version", "2.0"}, {"generator", "shrt make_test_scenes"},
                    {"extras", {{"nothing", nullptr}, {"empty_list", json::array()}, {"empty_object", json::object()}}}};
    doc["extensionsUsed"] = {"EXT_example_accessor", "EXT_example_buffer", "EXT_example_node", "EXT_example_sampler",
                             "EXT_example_view"};
    doc["scene"] = 0;
    doc["scenes"] = {{{"name", "Main"}, {"nodes", {0, 9}}, {"extras", {{"id", 9007199254740993LL}}}}};
    json nodes = json::array();
    // 0 Root (TRS) → 1 Body (matrix, rotated+translated) → 2 Arm (sheared matrix) → 3 Hand (TRS, mesh)
    nodes.push_back({{"name", "Root"}, {"children", {1, 7, 8}}, {"translation", {0.0, 1.0, 0.0}},
                     {"extras", {{"weight_class", 18446744073709551615ULL}}}});
    nodes.push_back({{"name", "Body"}, {"children", {2, 4, 5, 6}},
                     {"matrix", column_major({0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1})}});
    nodes.push_back({{"name", "Arm.sheared"}, {"children", {3}},
                     {"matrix", column_major({1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 3, 0, 1})}});
    nodes.push_back({{"name", "Hand"}, {"mesh", 0}, {"rotation", {0.0, 0.0, 0.38268343236508978, 0.92387953251128674}},
                     {"scale", {2.0, 2.0, 2.0}}});
    // 4 mirrored matrix sharing mesh 0; 5 identity matrix; 6 a zero scale (as TRS: glTF-Validator
    // rejects a singular node matrix, which singular.gltf holds)
    nodes.push_back({{"name", "Mirror"}, {"mesh", 0},
                     {"matrix", column_major({0.8660254037844387, 0.49999999999999994, 0, 0, -0.49999999999999994,
                                              0.8660254037844387, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1})},
                     {"extensions", {{"EXT_example_node", {{"mirror", true}}}}}});
    nodes.push_back({{"name", "Identity"}, {"matrix", column_major({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})}});
    nodes.push_back({{"name", "Flat"}, {"scale", {1.0, 0.0, 1.0}}});
    // 7 animated joint, 8 camera; 9 skinned mesh (a second root)
    nodes.push_back({{"name", "Joint"}, {"translation", {0.0, 1.0, 0.0}}});
    nodes.push_back({{"name", "Camera"}, {"camera", 0}, {"translation", {0.0, 0.0, 5.0}}});
    nodes.push_back({{"name", "Skinned"}, {"mesh", 1}, {"skin", 0}});
    nodes.push_back(json::object());  // 10: an orphan, empty node (must stay {}, not null)
    doc["nodes"] = nodes;

    json attributes = {{"POSITION", 0}, {"NORMAL", 1}, {"TANGENT", 2}, {"TEXCOORD_0", 3}};
    doc["meshes"] = {
        {{"name", "Triangle"},
         {"primitives", {{{"attributes", attributes}, {"indices", 4}, {"material", 0}}}},
         {"extras", {{"note", "shared by Hand and Mirror"}}}},
        {{"name", "SkinnedTriangle"},
         {"primitives", {{{"attributes", {{"POSITION", 0}, {"JOINTS_0", 5}, {"WEIGHTS_0", 6}}}, {"indices", 4}}}}}};
    doc["materials"] = {{{"name", "Checker"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
    doc["samplers"] = {{{"magFilter", 9729}, {"extensions", {{"EXT_example_sampler", json::object()}}}}};
    doc["skins"] = {{{"joints", {0, 7}}, {"inverseBindMatrices", 7}}};
    doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
    doc["animations"] = {{{"name", "Turn"},
                          {"samplers", {{{"input", 8}, {"output", 9}, {"interpolation", "LINEAR"}}}},
                          {"channels", {{{"sampler", 0}, {"target", {{"node", 7}, {"path", "rotation"}}}}}}}};
    doc["bufferViews"] = g.buffer_views;
    doc["bufferViews"][0]["extensions"] = {{"EXT_example_view", {{"kept", 1}}}};
    doc["accessors"] = g.accessors;
    doc["x_unknown_top_level"] = {{"kept", "verbatim"}};
    return doc;
}

// For inspect --animations and lint's animation checks: a channel for each trap, and
// one without any (Spinner: a whole turn about z in 45° keys, whose Euler curve must run
// on to 360° rather than wrap). Self-contained, with a data URI.
json build_animation_scene() {
    Geometry g;
    Bin& b = g.bin;
    auto floats = [&](std::initializer_list<double> values, const char* type, int count, bool minmax) {
        const size_t at = b.bytes.size();
        for (double v : values) b.f32(static_cast<float>(v));
        json a = {{"bufferView", g.view(at, b.bytes.size() - at, std::nullopt)}, {"componentType", 5126},
                  {"count", count}, {"type", type}};
        if (minmax) {  // glTF requires them for key times and positions
            std::vector<double> all(values), lo, hi;
            const size_t width = all.size() / static_cast<size_t>(count);
            for (size_t k = 0; k < width; ++k) {
                double l = all[k], h = all[k];
                for (size_t i = k; i < all.size(); i += width) l = std::min(l, all[i]), h = std::max(h, all[i]);
                lo.push_back(static_cast<float>(l)), hi.push_back(static_cast<float>(h));
            }
            a["min"] = lo, a["max"] = hi;
        }
        return g.accessor(a);
    };
    auto times = [&](int n) {
        std::vector<double> t;
        for (int i = 0; i < n; ++i) t.push_back(i);
        const size_t at = b.bytes.size();
        for (double v : t) b.f32(static_cast<float>(v));
        return g.accessor({{"bufferView", g.view(at, 4 * t.size(), std::nullopt)}, {"componentType", 5126},
                           {"count", n}, {"type", "SCALAR"}, {"min", {0.0}}, {"max", {n - 1.0}}});
    };
    // A rotation of `degrees` (a multiple of 15 or 45, up to 360) about one axis as
    // (x, y, z, w), from square roots, which every platform rounds alike (std::sin and
    // std::cos need not): the file is the same bytes wherever it is made.
    auto turn = [](int axis, double degrees) {
        auto first_quadrant = [](double h) {  // (cos h, sin h) for h in [0, 90]
            const double r2 = std::sqrt(2.0), r3 = std::sqrt(3.0), r6 = std::sqrt(6.0);
            if (h == 0) return std::pair{1.0, 0.0};
            if (h == 15) return std::pair{(r6 + r2) / 4, (r6 - r2) / 4};
            if (h == 22.5) return std::pair{std::sqrt(2 + r2) / 2, std::sqrt(2 - r2) / 2};
            if (h == 30) return std::pair{r3 / 2, 0.5};
            if (h == 45) return std::pair{std::sqrt(0.5), std::sqrt(0.5)};
            if (h == 60) return std::pair{0.5, r3 / 2};
            if (h == 67.5) return std::pair{std::sqrt(2 - r2) / 2, std::sqrt(2 + r2) / 2};
            if (h == 75) return std::pair{(r6 - r2) / 4, (r6 + r2) / 4};
            return std::pair{0.0, 1.0};  // 90
        };
        const double h = degrees / 2;
        auto [c, s] = h <= 90 ? first_quadrant(h) : first_quadrant(180 - h);
        if (h > 90) c = -c;
        std::vector<double> q = {0, 0, 0, c};
        q[axis] = s;
        return q;
    };
    auto keys = [&](std::vector<std::vector<double>> values) {
        std::vector<double> flat;
        for (const auto& v : values) flat.insert(flat.end(), v.begin(), v.end());
        const size_t at = b.bytes.size();
        for (double v : flat) b.f32(static_cast<float>(v));
        const char* type = values[0].size() == 4 ? "VEC4" : values[0].size() == 3 ? "VEC3" : "SCALAR";
        return g.accessor({{"bufferView", g.view(at, 4 * flat.size(), std::nullopt)}, {"componentType", 5126},
                           {"count", flat.size() / (type[0] == 'S' ? 1 : values[0].size())}, {"type", type}});
    };
    json samplers = json::array(), channels = json::array();
    auto channel = [&](int node, const char* path, const char* interpolation, int input, int output) {
        samplers.push_back({{"input", input}, {"output", output}, {"interpolation", interpolation}});
        channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
    };
    std::vector<std::vector<double>> spin;
    for (int k = 0; k <= 8; ++k) spin.push_back(turn(2, 45.0 * k));
    channel(0, "rotation", "LINEAR", times(9), keys(spin));
    std::vector<double> back = turn(2, 135);
    for (double& v : back) v = -v;  // the same rotation, the other hemisphere
    channel(1, "rotation", "LINEAR", times(3), keys({turn(2, 0), turn(2, 90), back}));
    channel(2, "rotation", "LINEAR", times(2), keys({turn(0, 0), turn(0, 120)}));
    std::vector<std::vector<double>> nod;
    for (int k = 0; k <= 6; ++k) nod.push_back(turn(1, 30.0 * k));  // through 90°: gimbal lock of xyz
    channel(3, "rotation", "LINEAR", times(7), keys(nod));
    channel(4, "scale", "LINEAR", times(3), keys({{1, 1, 1}, {1, -1, 1}, {1, 1, 1}}));
    // in-tangent, value, out-tangent a key
    channel(5, "translation", "CUBICSPLINE", times(2),
            keys({{0, 0, 0}, {0, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 1, 0}, {0, 0, 0}}));
    {  // normalized shorts (glTF 2.0 §3.11): identity, then 90° about x
        const size_t at = b.bytes.size();
        for (int v : {0, 0, 0, 32767, 23170, 0, 0, 23170}) b.u16(static_cast<uint16_t>(static_cast<int16_t>(v)));
        int q = g.accessor({{"bufferView", g.view(at, 16, std::nullopt)}, {"componentType", 5122}, {"normalized", true},
                            {"count", 2}, {"type", "VEC4"}});
        channel(6, "rotation", "LINEAR", times(2), q);
    }
    // Two morph targets: a weight each a key.
    channel(7, "weights", "LINEAR", times(2), floats({0, 0, 1, 0.5}, "SCALAR", 4, false));
    const int position = floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3, true);
    const int up = floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3, true);
    const int out = floats({1, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC3", 3, true);

    json doc;
    doc["asset"] = {{"version", "2.0"}, {"generator", "shrt make_test_scenes"}};
    doc["scene"] = 0;
    doc["scenes"] = {{{"nodes", {0, 1, 2, 3, 4, 5, 6, 7}}}};
    json nodes = json::array();
    for (const char* name : {"Spinner", "Flipper", "Jumper", "Nodder", "Squash", "Bouncer", "Quantized"})
        nodes.push_back({{"name", name}});
    nodes.push_back({{"name", "Morph"}, {"mesh", 0}});
    doc["nodes"] = nodes;
    doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", position}}},
                                       {"targets", {{{"POSITION", up}}, {{"POSITION", out}}}}}}},
                      {"weights", {0.0, 0.0}}}};
    doc["animations"] = {{{"name", "Traps"}, {"channels", channels}, {"samplers", samplers}}};
    doc["buffers"] = {{{"byteLength", b.bytes.size()},
                       {"uri", "data:application/octet-stream;base64," + shrt::encode_base64(b.bytes)}}};
    doc["bufferViews"] = g.buffer_views;
    doc["accessors"] = g.accessors;
    return doc;
}

bool write(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return static_cast<bool>(out);
}

json with_uris(json doc, json buffer, json image) {
    buffer["extensions"] = {{"EXT_example_buffer", {{"kept", true}}}};
    doc["buffers"] = json::array({buffer});
    doc["images"] = json::array({image});
    return doc;
}

// Small invalid graphs for the node-graph checks.
json graph_doc(json nodes, json roots) {
    return {{"asset", {{"version", "2.0"}}}, {"scenes", {{{"nodes", roots}}}}, {"nodes", nodes}};
}

// For the skin checks and inspect --skins: skin 0 "Traps" has joints whose inverse bind
// matrices are, in turn, right (Root), sheared, mirrored, singular and not affine; skin 1
// "Leg" (skeleton Hip) is a chain whose last joint's inverse bind matrix is off by 0.25 in
// y; skin 2 has no inverse bind matrices (identities). Every number is exact in float.
json build_skin_traps() {
    Geometry g;
    // Column-major, as glTF stores them.
    auto matrix = [&](std::initializer_list<float> values) {
        for (float v : values) g.bin.f32(v);
    };
    auto translation = [&](float x, float y, float z) { matrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1}); };
    translation(0, -1, 0);                                             // Root: T(0,1,0)⁻¹
    matrix({1, 0, 0, 0, 0.5f, 1, 0, 0, 0, 0, 1, 0, -1.5f, -1, 0, 1});  // shear xy 0.5 · T(-1,-1,0)
    matrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, -2, -1, 0, 1});       // diag(1,1,-1) · T(-2,-1,0)
    matrix({1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, -3, 0, 0, 1});         // diag(1,0,1) · T(-3,-1,0)
    matrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.25f, -4, -1, 0, 1});    // T(-4,-1,0), bottom row 0 0 0.25 1
    g.accessor({{"bufferView", g.view(0, 5 * 64, std::nullopt)}, {"componentType", 5126}, {"count", 5}, {"type", "MAT4"}});
    const size_t leg = g.bin.bytes.size();
    translation(0, -3, 0), translation(0, -2, 0), translation(0, -1.25f, 0);  // Foot's should be -1
    g.accessor({{"bufferView", g.view(leg, 3 * 64, std::nullopt)}, {"componentType", 5126}, {"count", 3}, {"type", "MAT4"}});
    auto at = [](const char* name, double x, double y, double z) {
        return json{{"name", name}, {"translation", {x, y, z}}};
    };
    json nodes = json::array({at("Root", 0, 1, 0), at("Sheared", 1, 0, 0), at("Mirrored", 2, 0, 0), at("Flat", 3, 0, 0),
                              at("Projective", 4, 0, 0), at("Hip", 0, 2, 0), at("Knee", 0, -1, 0), at("Foot", 0, -1, 0)});
    nodes[0]["children"] = {1, 2, 3, 4, 5};
    nodes[5]["children"] = {6};
    nodes[6]["children"] = {7};
    json doc = graph_doc(nodes, {0});
    doc["skins"] = {{{"name", "Traps"}, {"joints", {0, 1, 2, 3, 4}}, {"inverseBindMatrices", 0}},
                    {{"name", "Leg"}, {"skeleton", 5}, {"joints", {5, 6, 7}}, {"inverseBindMatrices", 1}},
                    {{"joints", {0}}}};
    doc["buffers"] = {{{"uri", "data:application/octet-stream;base64," + shrt::encode_base64(g.bin.bytes)},
                       {"byteLength", g.bin.bytes.size()}}};
    doc["bufferViews"] = g.buffer_views;
    doc["accessors"] = g.accessors;
    return doc;
}

// The cases of shrt flatten (indices as the tests name them). Scene roots 0, 3, 9:
//   0 Stretch (30° about z, scale 2,1,1) → 1 Turned (translated, 45° about z; draws
//     Triangle) → 2 Tip (translated; draws Triangle) → 12 Hollow (empty): a non-uniformly
//     scaled, rotated parent over a rotated child, whose world transforms are sheared (the
//     case where a flatten by TRS changes the shape, glTF-Transform #1680).
//   3 Empty: carries nothing (--prune removes it, and every index after it moves).
//   4 Group (translated) → 5 Mirror (scale -1,1,1; draws Triangle), 6 Cam (a camera),
//     7 Spinner (animated rotation) → 8 Rider (draws Triangle: below an animated node).
//   9 Rig (scale 2, a joint) → 10 Bone (a joint), 11 Body (draws SkinnedTriangle, skin 0).
// Rotations come from square roots (half angles), the same bytes on every platform.
json build_flatten_traps() {
    Geometry g = build_geometry();
    g.accessors[0].erase("extensions");
    const double c30 = std::sqrt(3.0) / 2, r05 = std::sqrt(0.5);
    const json turn30 = {0.0, 0.0, std::sqrt((1 - c30) / 2), std::sqrt((1 + c30) / 2)};
    const json turn45 = {0.0, 0.0, std::sqrt((1 - r05) / 2), std::sqrt((1 + r05) / 2)};
    json nodes = json::array({
        {{"name", "Stretch"}, {"children", {1, 4}}, {"rotation", turn30}, {"scale", {2.0, 1.0, 1.0}}},
        {{"name", "Turned"}, {"children", {2}}, {"mesh", 0}, {"translation", {1.0, 0.0, 0.0}}, {"rotation", turn45}},
        {{"name", "Tip"}, {"children", {12}}, {"mesh", 0}, {"translation", {0.0, 1.0, 0.0}}},
        {{"name", "Empty"}, {"translation", {5.0, 0.0, 0.0}}},
        {{"name", "Group"}, {"children", {5, 6, 7}}, {"translation", {0.0, 0.0, 1.0}}},
        {{"name", "Mirror"}, {"mesh", 0}, {"scale", {-1.0, 1.0, 1.0}}},
        {{"name", "Cam"}, {"camera", 0}, {"translation", {0.0, 0.0, 3.0}}},
        {{"name", "Spinner"}, {"children", {8}}, {"translation", {0.0, 2.0, 0.0}}},
        {{"name", "Rider"}, {"mesh", 0}, {"translation", {1.0, 0.0, 0.0}}},
        {{"name", "Rig"}, {"children", {10, 11}}, {"scale", {2.0, 2.0, 2.0}}},
        {{"name", "Bone"}, {"translation", {0.0, 1.0, 0.0}}},
        {{"name", "Body"}, {"mesh", 1}, {"skin", 0}},
        {{"name", "Hollow"}},
    });
    json doc = graph_doc(nodes, {0, 3, 9});
    doc["asset"]["generator"] = "shrt make_test_scenes";
    json attributes = {{"POSITION", 0}, {"NORMAL", 1}, {"TANGENT", 2}};
    doc["meshes"] = {{{"name", "Triangle"}, {"primitives", {{{"attributes", attributes}, {"indices", 4}}}}},
                     {{"name", "SkinnedTriangle"},
                      {"primitives", {{{"attributes", {{"POSITION", 0}, {"JOINTS_0", 5}, {"WEIGHTS_0", 6}}}, {"indices", 4}}}}}};
    doc["skins"] = {{{"joints", {9, 10}}, {"inverseBindMatrices", 7}}};
    doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
    doc["animations"] = {{{"name", "Spin"},
                          {"samplers", {{{"input", 8}, {"output", 9}, {"interpolation", "LINEAR"}}}},
                          {"channels", {{{"sampler", 0}, {"target", {{"node", 7}, {"path", "rotation"}}}}}}}};
    doc["buffers"] = {{{"uri", "data:application/octet-stream;base64," + shrt::encode_base64(g.bin.bytes)},
                       {"byteLength", g.bin.bytes.size()}}};
    doc["bufferViews"] = g.buffer_views;
    doc["accessors"] = g.accessors;
    return doc;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: make_test_scenes OUTPUT_DIR\n";
        return 2;
    }
    std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    Geometry g = build_geometry();
    json scene = build_scene(g);
    std::string png = tiny_png();
    const size_t length = g.bin.bytes.size();

    json external = with_uris(scene, {{"uri", "scene.bin"}, {"byteLength", length}},
                              {{"uri", "checker%20tex.png"}, {"name", "checker"}});
    json embedded = with_uris(
        scene,
        {{"uri", "data:application/octet-stream;base64," + shrt::encode_base64(g.bin.bytes)}, {"byteLength", length}},
        {{"uri", "data:image/png;base64," + shrt::encode_base64(png)}});
    json glb = scene;
    glb["buffers"] = {{{"byteLength", length}, {"extensions", {{"EXT_example_buffer", {{"kept", true}}}}}}};
    glb["images"] = {{{"uri", "checker%20tex.png"}}};

    bool ok = write(dir / "scene.gltf", shrt::dump_json(external, 2) + "\n") && write(dir / "scene.bin", g.bin.bytes) &&
              write(dir / "checker tex.png", png) &&
              write(dir / "embedded.gltf", shrt::dump_json(embedded, 2) + "\n") &&
              write(dir / "scene.glb", shrt::write_glb(shrt::dump_json(glb), &g.bin.bytes));

    // Node-graph faults: a cycle 1 → 2 → 1 beside a root 0, and node 2 with two parents.
    ok = ok && write(dir / "cycle.gltf", shrt::dump_json(graph_doc({{{"name", "Root"}}, {{"children", {2}}},
                                                                      {{"children", {1}}, {"translation", {1.0, 0.0, 0.0}}}},
                                                                     {0}),
                                                         2) + "\n");
    ok = ok && write(dir / "two-parents.gltf",
                     shrt::dump_json(graph_doc({{{"children", {2}}}, {{"children", {2}}}, json::object()}, {0, 1}), 2) +
                         "\n");
    json singular = graph_doc({{{"name", "Flat"}, {"matrix", column_major({1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 5, 0, 1})}}},
                              {0});
    ok = ok && write(dir / "singular.gltf", shrt::dump_json(singular, 2) + "\n");
    // For lint's exit codes: nothing to report, and an info-level finding only.
    ok = ok && write(dir / "clean.gltf",
                     shrt::dump_json(graph_doc({{{"name", "Plain"}, {"translation", {1.0, 2.0, 3.0}}}}, {0}), 2) + "\n");
    ok = ok && write(dir / "info-only.gltf",
                     shrt::dump_json(graph_doc({{{"name", "Stretched"}, {"scale", {1.0, 2.0, 1.0}}}}, {0}), 2) + "\n");
    ok = ok && write(dir / "animations.gltf", shrt::dump_json(build_animation_scene(), 2) + "\n");
    ok = ok && write(dir / "skin-traps.gltf", shrt::dump_json(build_skin_traps(), 2) + "\n");
    ok = ok && write(dir / "flatten-traps.gltf", shrt::dump_json(build_flatten_traps(), 2) + "\n");
    // The bake cases (tools/bake_scene.hpp), self-contained with a data URI.
    shrt::test::BuiltScene bake = shrt::test::build_bake_scene();
    bake.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + shrt::encode_base64(bake.bin);
    ok = ok && write(dir / "bake.gltf", shrt::dump_json(bake.json, 2) + "\n");
    // For the report formats: names that need escaping or quoting, -0, the largest and
    // smallest doubles, a non-affine matrix, a name that is not a string.
    json odd = graph_doc(
        {{{"name", "comma, \"quote\"\nline\ttab \\ \u00e9 \u2603 \u0001"},
          {"translation", {-0.0, 1.7976931348623157e308, 5e-324}},
          {"rotation", {0.0, 0.0, -0.0, 1.0}},
          {"scale", {1e-300, -0.0, 2.5}}},
         {{"name", ""}, {"matrix", column_major({1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, -0.0, 0.1, 1e21, 1})}},
         {{"name", "non-affine"}, {"matrix", column_major({1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})}},
         {{"name", 5}, {"matrix", column_major({-0.0, 1, 0, 0, -1, -0.0, 0, 0, 0, 0, 1, 0, 1e-7, -2e-310, 0, 1})}}},
        {0, 1, 2, 3});
    ok = ok && write(dir / "odd-values.gltf", shrt::dump_json(odd, 2, shrt::JsonZero::keep_sign) + "\n");
    // For inspect's OBJ report: lines before any o or g, an object split into groups (one
    // of them met twice), an empty group, a name that needs quoting, vertices with w and
    // colours, a non-unit normal, CRLF, tabs and comments.
    ok = ok && write(dir / "groups.obj",
                     "# shrt test scene\n"
                     "v 0 0 0\n"
                     "v 1 0 0\n"
                     "vn 0 0 1\n"
                     "f 1 2 1\n"
                     "o Cube\n"
                     "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1 1\nv 1 -1 1 1 0.5 0.5 0.5\nv 1 1 1\nv -1 1 1\n"
                     "vt 0 0\nvt 1 0\nvt 1 1\n"
                     "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 2 0 0  # not unit length\n"
                     "g Cube_bottom\r\n"
                     "usemtl dark\n"
                     "f 3/1/1 4/2/1 5/3/1 6/1/1\n"
                     "g Cube_top\n"
                     "s off\n"
                     "f\t7//2\t8//2\t9//2\n"
                     "f 7//2 9//2 10//2\n"
                     "g empty\n"
                     "g Cube_bottom\n"
                     "f 3 4 8 7\n"
                     "l 3 4\n"
                     "o Weird, \"name\"\n"
                     "v 0.1 -2.5e-3 1e21\n"
                     "v 1.5 2 -0\n"
                     "vn 0.6 0.8 0\n"
                     "f -1 -2 -1\n");
    if (!ok) {
        std::cerr << "make_test_scenes: cannot write to " << dir << "\n";
        return 1;
    }
    return 0;
}
