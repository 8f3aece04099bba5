#include "bake_scene.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace shrt::test {
namespace {

using json = nlohmann::ordered_json;

class Builder {
public:
    // An accessor over `values` stored as `type`; normalized integers are given already
    // as codes. Vertex attributes are padded to 4-byte elements.
    int add(const std::vector<double>& values, const char* kind, int comps, int type, bool normalized, bool vertex,
            bool bounds = false) {
        const int size = type == 5120 || type == 5121 ? 1 : type == 5122 || type == 5123 ? 2 : 4;
        const size_t element = static_cast<size_t>(size * comps);
        const size_t stride = vertex ? (element + 3) / 4 * 4 : element;
        while (bin.size() % 4) bin.push_back('\0');
        const size_t offset = bin.size();
        const size_t count = values.size() / comps;
        for (size_t i = 0; i < count; ++i) {
            for (int c = 0; c < comps; ++c) put(values[i * comps + c], type);
            bin.append(stride - element, '\0');
        }
        json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bin.size() - offset}};
        if (stride != element) view["byteStride"] = stride;
        if (vertex) view["target"] = 34962;
        views.push_back(view);
        json a = {{"bufferView", views.size() - 1}, {"componentType", type}, {"count", count}, {"type", kind}};
        if (normalized) a["normalized"] = true;
        if (bounds) {
            json lo = json::array(), hi = json::array();
            for (int c = 0; c < comps; ++c) {
                double mn = INFINITY, mx = -INFINITY;
                for (size_t i = 0; i < count; ++i) {
                    double v = type == 5126 ? static_cast<float>(values[i * comps + c]) : values[i * comps + c];
                    mn = std::min(mn, v), mx = std::max(mx, v);
                }
                lo.push_back(mn), hi.push_back(mx);
            }
            a["min"] = lo, a["max"] = hi;
        }
        accessors.push_back(a);
        return static_cast<int>(accessors.size() - 1);
    }
    int indices(const std::vector<double>& values, int type) {
        int a = add(values, "SCALAR", 1, type, false, false);
        views.back()["target"] = 34963;
        return a;
    }

    std::string bin;
    json views = json::array();
    json accessors = json::array();

private:
    void put(double v, int type) {
        char b[4];
        switch (type) {
            case 5120: b[0] = static_cast<char>(static_cast<int8_t>(v)); bin.append(b, 1); break;
            case 5121: b[0] = static_cast<char>(static_cast<uint8_t>(v)); bin.append(b, 1); break;
            case 5122: { int16_t x = static_cast<int16_t>(v); std::memcpy(b, &x, 2); bin.append(b, 2); break; }
            case 5123: { uint16_t x = static_cast<uint16_t>(v); std::memcpy(b, &x, 2); bin.append(b, 2); break; }
            case 5125: { uint32_t x = static_cast<uint32_t>(v); std::memcpy(b, &x, 4); bin.append(b, 4); break; }
            default: { float x = static_cast<float>(v); std::memcpy(b, &x, 4); bin.append(b, 4); break; }
        }
    }
};

json prim(json attributes, int mode = 4) {
    json p = {{"attributes", std::move(attributes)}};
    if (mode != 4) p["mode"] = mode;
    return p;
}

}  // namespace

BuiltScene build_bake_scene() {
    Builder b;
    // Quad: two triangles in z = 0, a slight tilt of the normals so they are not all equal.
    const int qp = b.add({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", 3, 5126, false, true, true);
    const double s = 1 / std::sqrt(1.04);
    const int qn = b.add({0, 0, 1, 0.2 * s, 0, s, 0, 0.2 * s, s, 0, 0, 1}, "VEC3", 3, 5126, false, true);
    const int qt = b.add({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, -1, 1, 0, 0, 1}, "VEC4", 4, 5126, false, true);
    const int quv = b.add({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2", 2, 5126, false, true);
    const int qi = b.indices({0, 1, 2, 0, 2, 3}, 5123);
    json quad = {{"name", "Quad"},
                 {"primitives", {prim({{"POSITION", qp}, {"NORMAL", qn}, {"TANGENT", qt}, {"TEXCOORD_0", quv}})}}};
    quad["primitives"][0]["indices"] = qi;

    // Strip: five vertices zig-zagging along x, no indices.
    const int sp = b.add({0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0}, "VEC3", 3, 5126, false, true, true);
    const int sn = b.add({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3, 5126, false, true);
    json strip = {{"name", "Strip"}, {"primitives", {prim({{"POSITION", sp}, {"NORMAL", sn}}, 5)}}};
    // Fan: a centre and four rim vertices, uint8 indices.
    const int fp = b.add({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0}, "VEC3", 3, 5126, false, true, true);
    const int fi = b.indices({0, 1, 2, 3, 4}, 5121);
    json fan = {{"name", "Fan"}, {"primitives", {prim({{"POSITION", fp}}, 6)}}};
    fan["primitives"][0]["indices"] = fi;

    // Quantized: int16 positions, int8 normalized normals, int16 normalized tangents.
    const int zp = b.add({0, 0, 0, 100, 0, 0, 0, 100, 0}, "VEC3", 3, 5122, false, true, true);
    const int zn = b.add({0, 0, 127, 0, 90, 90, 127, 0, 0}, "VEC3", 3, 5120, true, true);
    const int zt = b.add({32767, 0, 0, 32767, 0, 0, -32767, -32767, 0, 32767, 0, 32767}, "VEC4", 4, 5122, true, true);
    json quantized = {{"name", "Quantized"}, {"primitives", {prim({{"POSITION", zp}, {"NORMAL", zn}, {"TANGENT", zt}})}}};

    // Morph: one triangle and a target with every kind of delta.
    const int mp = b.add({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3, 5126, false, true, true);
    const int mn = b.add({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3", 3, 5126, false, true);
    const int mt = b.add({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4", 4, 5126, false, true);
    const int dp = b.add({0, 0, 1, 0, 0, 1, 0.5, 0.5, 0}, "VEC3", 3, 5126, false, true, true);
    const int dn = b.add({0.6, 0, -0.2, 0, 0.6, -0.2, 0, 0, 0}, "VEC3", 3, 5126, false, true);
    const int dt = b.add({0, 0.6, 0, 0, 0, 0.6, 0, 0, 0}, "VEC3", 3, 5126, false, true);
    json morph = {{"name", "Morph"},
                  {"primitives", {prim({{"POSITION", mp}, {"NORMAL", mn}, {"TANGENT", mt}})}},
                  {"weights", {0.5}}};
    morph["primitives"][0]["targets"] = {{{"POSITION", dp}, {"NORMAL", dn}, {"TANGENT", dt}}};

    const int lp = b.add({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", 3, 5126, false, true, true);
    json lines = {{"name", "Lines"}, {"primitives", {prim({{"POSITION", lp}}, 1)}}};

    // SparseQuad: the quad's positions with vertex 2 lifted to z = 0.5 by a sparse entry.
    const int base = b.add({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", 3, 5126, false, true);
    const int sparse_index = b.indices({2}, 5123);
    const int sparse_value = b.add({1, 1, 0.5}, "VEC3", 3, 5126, false, false);
    json sparse_accessor = b.accessors[base];
    sparse_accessor["min"] = {0.0, 0.0, 0.0};
    sparse_accessor["max"] = {1.0, 1.0, 0.5};
    sparse_accessor["sparse"] = {{"count", 1},
                                 {"indices", {{"bufferView", b.accessors[sparse_index]["bufferView"]}, {"componentType", 5123}}},
                                 {"values", {{"bufferView", b.accessors[sparse_value]["bufferView"]}}}};
    b.views[b.accessors[sparse_index]["bufferView"].get<size_t>()].erase("target");
    b.accessors.push_back(sparse_accessor);
    const int spp = static_cast<int>(b.accessors.size() - 1);
    json sparse_quad = {{"name", "SparseQuad"}, {"primitives", {prim({{"POSITION", spp}})}}};
    sparse_quad["primitives"][0]["indices"] = qi;

    // Animation of Spin's rotation.
    const int times = b.add({0, 1}, "SCALAR", 1, 5126, false, false, true);
    const int turns = b.add({0, 0, 0, 1, 0, 0.70710678118654757, 0, 0.70710678118654757}, "VEC4", 4, 5126, false, false);

    const double c30 = std::cos(M_PI / 12), s30 = std::sin(M_PI / 12);  // half of 30°
    const double c20 = std::cos(M_PI / 9), s20 = std::sin(M_PI / 9);    // half of 40°
    json nodes = json::array({
        {{"name", "Root"}, {"children", {1}}, {"translation", {1.0, 2.0, 3.0}}, {"rotation", {0.0, s30, 0.0, c30}},
         {"scale", {1.0, 2.0, 1.0}}},
        {{"name", "Mid"}, {"children", {2}}, {"matrix", {1, 0, 0, 0, 0.5, 1, 0, 0, 0.25, 0, 1, 0, 0, 1, 0, 1}}},
        {{"name", "Leaf"}, {"mesh", 0}, {"rotation", {0.0, 0.0, 0.70710678118654757, 0.70710678118654757}}},
        {{"name", "MirrorX"}, {"mesh", 0}, {"scale", {-1.0, 1.0, 1.0}}},
        {{"name", "MirrorY"}, {"mesh", 1}, {"scale", {1.0, -1.0, 1.0}}},
        {{"name", "MirrorZ"}, {"mesh", 2}, {"scale", {1.0, 1.0, -1.0}}},
        {{"name", "QuantMirror"}, {"mesh", 3}, {"scale", {-1.0, 1.0, 1.0}}},
        {{"name", "QuantTurn"}, {"mesh", 3}, {"rotation", {s20, 0.0, 0.0, c20}}},
        {{"name", "Morph"}, {"mesh", 4}, {"translation", {5.0, 0.0, 0.0}}, {"scale", {1.0, 3.0, 0.5}}},
        {{"name", "Zero"}, {"mesh", 0}, {"scale", {1.0, 0.0, 1.0}}},
        {{"name", "Lines"}, {"mesh", 5}, {"scale", {-1.0, 1.0, 1.0}}},
        {{"name", "Sparse"}, {"mesh", 6}, {"translation", {0.0, 0.0, -2.0}}},
        {{"name", "Spin"}, {"children", {13}}, {"translation", {0.0, 4.0, 0.0}}},
        {{"name", "UnderSpin"}, {"mesh", 0}, {"scale", {2.0, 2.0, 2.0}}},
        {{"name", "Elsewhere"}, {"mesh", 0}, {"translation", {9.0, 0.0, 0.0}}},
    });

    BuiltScene out;
    json& d = out.json;
    d["asset"] = {{"version", "2.0"}, {"generator", "shrt make_test_scenes"}};
    d["extensionsUsed"] = {"KHR_mesh_quantization"};
    d["extensionsRequired"] = {"KHR_mesh_quantization"};
    d["scene"] = 0;
    d["scenes"] = {{{"name", "Main"}, {"nodes", {0, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}}},
                   {{"name", "Other"}, {"nodes", {14}}}};
    d["nodes"] = nodes;
    d["meshes"] = {quad, strip, fan, quantized, morph, lines, sparse_quad};
    d["animations"] = {{{"samplers", {{{"input", times}, {"output", turns}}}},
                        {"channels", {{{"sampler", 0}, {"target", {{"node", 12}, {"path", "rotation"}}}}}}}};
    d["accessors"] = b.accessors;
    d["bufferViews"] = b.views;
    d["buffers"] = {{{"byteLength", b.bin.size()}}};
    out.bin = b.bin;
    return out;
}

}  // namespace shrt::test
