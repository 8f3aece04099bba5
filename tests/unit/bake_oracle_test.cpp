// shrt bake against an independent world-space oracle: every drawn vertex's world
// position, normal and tangent, and every triangle's front face, computed from the input
// with the node graph and the math core (not the bake code), then compared with what the
// baked file draws.
#include <gtest/gtest.h>

#include <cstring>

#include <array>
#include <cmath>
#include <numeric>

#include "gltf/accessor.hpp"
#include "gltf/data_references.hpp"
#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "gltf/uri.hpp"
#include "math/decompose.hpp"
#include "math/normal_matrix.hpp"
#include "ops/bake_transforms.hpp"
#include "tools/bake_scene.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// `doc` as a Document read from a file named `name` (non-negative integers unsigned).
Document as_read(const json& doc, const char* name) {
    Document d;
    d.name = name;
    d.base_dir = ".";
    d.json = json::parse(doc.dump());
    d.source = memory_source("");
    return d;
}

Document bake_scene_document() {
    test::BuiltScene s = test::build_bake_scene();
    s.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(s.bin);
    return as_read(s.json, "bake.gltf");
}

struct Vertex {
    vec3 p{0.0};
    std::optional<vec3> n;
    std::optional<vec4> t;
    std::vector<vec3> morphed_p, morphed_n, morphed_t;  // base + each target's delta, in world space
};

// What one primitive draws, in world space: triangles with their front face
// counter-clockwise, or the vertices of points and lines in order.
struct Drawn {
    int mode = 4;
    int normal_type = 5126, tangent_type = 5126;
    std::vector<std::array<Vertex, 3>> triangles;
    std::vector<Vertex> vertices;
};

std::vector<double> values(const Document& doc, BufferCache& cache, const json& index) {
    std::string error;
    std::optional<AccessorData> a = read_accessor(doc, cache, index.get<size_t>(), error);
    EXPECT_TRUE(a) << error;
    return a ? a->values : std::vector<double>{};
}

int component_type_of(const Document& doc, const json& attributes, const char* key) {
    if (!attributes.contains(key)) return 5126;
    return doc.json["accessors"][attributes[key].get<size_t>()]["componentType"].get<int>();
}

vec3 v3(const std::vector<double>& v, size_t i, size_t stride) { return {v[i * stride], v[i * stride + 1], v[i * stride + 2]}; }

Vertex world_vertex(const mat4& w, const json& prim, const Document& doc, BufferCache& cache, size_t i) {
    const json& attr = prim["attributes"];
    const mat3 a(w);
    const mat3 n = normal_matrix(a);
    const double det = determinant3(a);
    Vertex out;
    const vec3 p = v3(values(doc, cache, attr["POSITION"]), i, 3);
    out.p = vec3(w * vec4(p, 1.0));
    std::optional<vec3> base_n;
    std::optional<vec4> base_t;
    if (attr.contains("NORMAL")) {
        base_n = v3(values(doc, cache, attr["NORMAL"]), i, 3);
        vec3 x = *base_n;
        transform_normal(n, x);  // a normal mapping to zero length stays as it was
        out.n = x;
    }
    if (attr.contains("TANGENT")) {
        std::vector<double> t = values(doc, cache, attr["TANGENT"]);
        base_t = vec4(t[4 * i], t[4 * i + 1], t[4 * i + 2], t[4 * i + 3]);
        vec3 x = glm::normalize(a * vec3(*base_t));
        out.t = vec4(x, det < 0 ? -base_t->w : base_t->w);
    }
    for (const json& target : prim.value("targets", json::array())) {
        if (target.contains("POSITION")) out.morphed_p.push_back(vec3(w * vec4(p + v3(values(doc, cache, target["POSITION"]), i, 3), 1.0)));
        if (target.contains("NORMAL") && base_n)
            out.morphed_n.push_back(glm::normalize(n * (*base_n + v3(values(doc, cache, target["NORMAL"]), i, 3))));
        if (target.contains("TANGENT") && base_t)
            out.morphed_t.push_back(glm::normalize(a * (vec3(*base_t) + v3(values(doc, cache, target["TANGENT"]), i, 3))));
    }
    return out;
}

// Triangles in draw order per glTF §3.7.2.1, degenerate ones left out.
std::vector<std::array<size_t, 3>> triangles_of(int mode, const std::vector<size_t>& v) {
    std::vector<std::array<size_t, 3>> out;
    auto push = [&](size_t a, size_t b, size_t c) {
        if (v[a] != v[b] && v[b] != v[c] && v[a] != v[c]) out.push_back({v[a], v[b], v[c]});
    };
    for (size_t i = 0; mode == 4 && i + 2 < v.size(); i += 3) push(i, i + 1, i + 2);
    for (size_t i = 0; mode == 5 && i + 2 < v.size(); ++i) {
        if (i % 2)
            push(i, i + 2, i + 1);
        else
            push(i, i + 1, i + 2);
    }
    for (size_t i = 0; mode == 6 && i + 2 < v.size(); ++i) push(i + 1, i + 2, 0);
    return out;
}

// Per node index, what each of its mesh's primitives draws in world space.
std::map<int, std::vector<Drawn>> draw(const Document& doc) {
    std::map<int, std::vector<Drawn>> out;
    BufferCache cache(doc);
    NodeGraph graph = build_node_graph(doc.json);
    std::vector<std::optional<mat4>> local;
    for (const json& node : doc.json["nodes"]) {
        std::string error;
        std::optional<NodeTransform> t = read_node_transform(node, error);
        local.push_back(t ? std::optional<mat4>(t->matrix) : std::nullopt);
    }
    std::vector<std::optional<mat4>> world = world_matrices(graph, local);
    for (size_t i = 0; i < local.size(); ++i) {
        const json& node = doc.json["nodes"][i];
        if (!node.contains("mesh")) continue;
        const mat4 w = *world[i];
        const bool mirrored = determinant3(mat3(w)) < 0;
        for (const json& prim : doc.json["meshes"][node["mesh"].get<size_t>()]["primitives"]) {
            Drawn d;
            d.mode = prim.value("mode", 4);
            d.normal_type = component_type_of(doc, prim["attributes"], "NORMAL");
            d.tangent_type = component_type_of(doc, prim["attributes"], "TANGENT");
            const size_t count = doc.json["accessors"][prim["attributes"]["POSITION"].get<size_t>()]["count"].get<size_t>();
            std::vector<size_t> order(count);
            std::iota(order.begin(), order.end(), 0);
            if (prim.contains("indices")) {
                std::vector<double> idx = values(doc, cache, prim["indices"]);
                order.assign(idx.begin(), idx.end());
            }
            if (d.mode >= 4) {
                for (auto tri : triangles_of(d.mode, order)) {
                    if (mirrored) std::swap(tri[1], tri[2]);  // drawn clockwise-front under a mirror
                    d.triangles.push_back({world_vertex(w, prim, doc, cache, tri[0]), world_vertex(w, prim, doc, cache, tri[1]),
                                           world_vertex(w, prim, doc, cache, tri[2])});
                }
            } else {
                for (size_t k : order) d.vertices.push_back(world_vertex(w, prim, doc, cache, k));
            }
            out[static_cast<int>(i)].push_back(std::move(d));
        }
    }
    return out;
}

double angle(const vec3& a, const vec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Allowed direction error: float rounding, or the quantization step of the stored type.
double direction_tolerance(int type) { return type == 5120 ? 0.02 : type == 5122 ? 1e-4 : 1e-6; }

void expect_same_vertex(const Vertex& want, const Vertex& got, const Drawn& drawn, const std::string& where) {
    const double scale = std::max(1.0, glm::length(want.p));
    EXPECT_LE(glm::length(want.p - got.p), 4 * 0x1p-24 * scale) << where << " position";
    ASSERT_EQ(want.n.has_value(), got.n.has_value()) << where;
    if (want.n) {
        EXPECT_LE(angle(*want.n, *got.n), direction_tolerance(drawn.normal_type)) << where << " normal";
    }
    ASSERT_EQ(want.t.has_value(), got.t.has_value()) << where;
    if (want.t) {
        EXPECT_LE(angle(vec3(*want.t), vec3(*got.t)), direction_tolerance(drawn.tangent_type)) << where << " tangent";
        EXPECT_EQ(want.t->w, got.t->w) << where << " tangent handedness";
    }
    ASSERT_EQ(want.morphed_p.size(), got.morphed_p.size()) << where;
    for (size_t k = 0; k < want.morphed_p.size(); ++k)
        EXPECT_LE(glm::length(want.morphed_p[k] - got.morphed_p[k]), 4 * 0x1p-24 * scale) << where << " morphed position";
    ASSERT_EQ(want.morphed_n.size(), got.morphed_n.size()) << where;
    for (size_t k = 0; k < want.morphed_n.size(); ++k)
        EXPECT_LE(angle(want.morphed_n[k], got.morphed_n[k]), 1e-6) << where << " morphed normal";
    ASSERT_EQ(want.morphed_t.size(), got.morphed_t.size()) << where;
    for (size_t k = 0; k < want.morphed_t.size(); ++k)
        EXPECT_LE(angle(want.morphed_t[k], got.morphed_t[k]), 1e-6) << where << " morphed tangent";
}

vec3 face_normal(const std::array<Vertex, 3>& t) { return glm::cross(t[1].p - t[0].p, t[2].p - t[0].p); }

// Compares what every node draws in `input` and `baked`; returns the number of vertex
// normals whose face direction was compared.
size_t expect_draws_the_same(const Document& input, const Document& baked) {
    std::map<int, std::vector<Drawn>> want = draw(input), got = draw(baked);
    EXPECT_EQ(want.size(), got.size());
    size_t triangles = 0;
    for (const auto& [index, prims] : want) {
        EXPECT_EQ(prims.size(), got[index].size());
        if (prims.size() != got[index].size()) continue;
        for (size_t p = 0; p < prims.size(); ++p) {
            const Drawn &w = prims[p], &g = got[index][p];
            const std::string where = "nodes[" + std::to_string(index) + "] primitive " + std::to_string(p);
            EXPECT_EQ(w.triangles.size(), g.triangles.size()) << where;
            EXPECT_EQ(w.vertices.size(), g.vertices.size()) << where;
            if (w.triangles.size() != g.triangles.size() || w.vertices.size() != g.vertices.size()) continue;
            for (size_t k = 0; k < w.vertices.size(); ++k) expect_same_vertex(w.vertices[k], g.vertices[k], w, where);
            for (size_t k = 0; k < w.triangles.size(); ++k) {
                const std::string tw = where + " triangle " + std::to_string(k);
                for (int c = 0; c < 3; ++c) expect_same_vertex(w.triangles[k][c], g.triangles[k][c], w, tw);
                // The front face agrees with the vertex normals in the output wherever it
                // did in the input (the cofactor identity, with the winding restored).
                const vec3 fw = face_normal(w.triangles[k]), fg = face_normal(g.triangles[k]);
                for (int c = 0; c < 3; ++c) {
                    if (!w.triangles[k][c].n || glm::length(fw) == 0) {
                        continue;
                    }
                    const double before = glm::dot(fw, *w.triangles[k][c].n), after = glm::dot(fg, *g.triangles[k][c].n);
                    if (before == 0) {
                        continue;
                    }
                    ++triangles;
                    EXPECT_EQ(before > 0, after > 0) << tw << " vertex " << c << " front face against its normal";
                }
            }
        }
    }
    return triangles;
}

class BakeOracle : public ::testing::Test {
protected:
    void SetUp() override {
        input = bake_scene_document();
        baked = bake_scene_document();
        result = bake_transforms(baked, BakeOptions{});
        ASSERT_TRUE(result.ok) << (result.errors.empty() ? "" : result.errors[0]);
    }
    const json& node(int i) const { return baked.json["nodes"][i]; }
    const json& accessor_of(int node_index, const char* semantic) const {
        const json& mesh = baked.json["meshes"][node(node_index)["mesh"].get<size_t>()];
        return baked.json["accessors"][mesh["primitives"][0]["attributes"][semantic].get<size_t>()];
    }
    Document input, baked;
    BakeResult result;
};

TEST_F(BakeOracle, EveryDrawnVertexAndFaceIsWhereItWas) {
    // Vertices of faces with a defined normal and face direction: Quad under Leaf, MirrorX,
    // UnderSpin and Elsewhere (4 × 6; Zero flattens its faces), Strip (9), Quantized under two
    // nodes (2 × 2: one normal lies in the face's plane), Morph (3).
    EXPECT_EQ(expect_draws_the_same(input, baked), 40u);
}

TEST_F(BakeOracle, NodesBecomeIdentityExceptThoseThatMustKeepTheirTransform) {
    for (int i : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13}) {
        EXPECT_FALSE(node(i).contains("matrix") || node(i).contains("translation") || node(i).contains("rotation") ||
                     node(i).contains("scale"))
            << "nodes[" << i << "] " << node(i).dump();
    }
    EXPECT_EQ(node(12), input.json["nodes"][12]);  // animated: kept exactly
    EXPECT_EQ(node(14), input.json["nodes"][14]);  // outside the default scene
    ASSERT_EQ(result.kept.size(), 1u);
    EXPECT_EQ(result.kept[0].node, 12);
    EXPECT_EQ(result.kept[0].reasons, std::vector<std::string>{"animated"});
    EXPECT_EQ(result.nodes_cleared, 13u);
}

TEST_F(BakeOracle, SharedMeshesAreCopiedPerTransformAndTheOriginalStaysWithItsUntouchedUser) {
    // Quad is drawn under five transforms, one of them (Elsewhere, outside the scene)
    // untouched; Quantized under two.
    EXPECT_EQ(result.meshes_added, 4u + 1u);
    EXPECT_EQ(node(14)["mesh"], 0);
    EXPECT_EQ(baked.json["meshes"][0], input.json["meshes"][0]);
    std::set<size_t> quads;
    for (int i : {2, 3, 9, 13}) quads.insert(node(i)["mesh"].get<size_t>());
    EXPECT_EQ(quads.size(), 4u);
    EXPECT_EQ(node(6)["mesh"], 3);  // the first user keeps the original index
}

TEST_F(BakeOracle, MirrorsFlipTangentHandednessAndReverseFaces) {
    const json& t = accessor_of(3, "TANGENT");  // MirrorX: scale -1, 1, 1
    BufferCache cache(baked);
    std::vector<double> v = values(baked, cache, baked.json["meshes"][node(3)["mesh"].get<size_t>()]["primitives"][0]["attributes"]["TANGENT"]);
    EXPECT_EQ(t["componentType"], 5126);
    EXPECT_EQ(std::vector<double>(v.begin(), v.begin() + 4), (std::vector<double>{-1, 0, 0, -1}));
    EXPECT_EQ(std::vector<double>(v.begin() + 8, v.begin() + 12), (std::vector<double>{-1, 0, 0, 1}));
    const json& indices = baked.json["accessors"][baked.json["meshes"][node(3)["mesh"].get<size_t>()]["primitives"][0]["indices"].get<size_t>()];
    std::vector<double> idx = values(baked, cache, baked.json["meshes"][node(3)["mesh"].get<size_t>()]["primitives"][0]["indices"]);
    EXPECT_EQ(idx, (std::vector<double>{0, 2, 1, 0, 3, 2}));
    EXPECT_EQ(indices["componentType"], 5123);
    // Strips and fans become indexed triangle lists; lines keep their mode.
    for (int i : {4, 5}) {
        const json& prim = baked.json["meshes"][node(i)["mesh"].get<size_t>()]["primitives"][0];
        EXPECT_EQ(prim["mode"], 4) << i;
        EXPECT_TRUE(prim.contains("indices")) << i;
    }
    const json& strip = baked.json["meshes"][node(4)["mesh"].get<size_t>()]["primitives"][0];
    EXPECT_EQ(values(baked, cache, strip["indices"]), (std::vector<double>{0, 2, 1, 1, 2, 3, 2, 4, 3}));
    EXPECT_EQ(baked.json["accessors"][strip["indices"].get<size_t>()]["componentType"], 5123);
    const json& fan = baked.json["meshes"][node(5)["mesh"].get<size_t>()]["primitives"][0];
    EXPECT_EQ(values(baked, cache, fan["indices"]), (std::vector<double>{1, 0, 2, 2, 0, 3, 3, 0, 4}));
    EXPECT_EQ(baked.json["accessors"][fan["indices"].get<size_t>()]["componentType"], 5121);
    const json& lines = baked.json["meshes"][node(10)["mesh"].get<size_t>()]["primitives"][0];
    EXPECT_EQ(lines["mode"], 1);
    EXPECT_FALSE(lines.contains("indices"));
    EXPECT_EQ(result.primitives_reversed, 4u);  // MirrorX, MirrorY, MirrorZ, QuantMirror; Root·Mid·Leaf has det > 0
}

TEST_F(BakeOracle, QuantizedDataKeepsItsTypeWhereItStillFitsElseBecomesFloat) {
    EXPECT_EQ(accessor_of(6, "POSITION")["componentType"], 5122);  // mirrored integers stay integers
    EXPECT_EQ(accessor_of(6, "POSITION")["min"], json({-100, 0, 0}));
    EXPECT_EQ(accessor_of(6, "POSITION")["max"], json({0, 100, 0}));
    EXPECT_EQ(accessor_of(6, "NORMAL")["componentType"], 5120);
    EXPECT_EQ(accessor_of(6, "NORMAL")["normalized"], true);
    EXPECT_EQ(accessor_of(6, "TANGENT")["componentType"], 5122);
    EXPECT_EQ(accessor_of(7, "POSITION")["componentType"], 5126);  // turned by 40°: promoted
    EXPECT_FALSE(accessor_of(7, "POSITION").contains("normalized"));
    EXPECT_EQ(accessor_of(7, "NORMAL")["componentType"], 5120);  // unit vectors still fit int8
    EXPECT_EQ(result.accessors_promoted, 1u);
    BufferCache cache(baked);
    const json& attrs = baked.json["meshes"][node(6)["mesh"].get<size_t>()]["primitives"][0]["attributes"];
    // int8 normal (0, 0, 127) mirrored in x stays (0, 0, 127); (127, 0, 0) becomes (-127, 0, 0).
    std::vector<double> n = values(baked, cache, attrs["NORMAL"]);
    EXPECT_EQ(n[2], 1.0);
    EXPECT_EQ(n[6], -1.0);
}

TEST_F(BakeOracle, MorphDeltasTakeTheLinearPartOnly) {
    BufferCache cache(baked);
    const json& target = baked.json["meshes"][node(8)["mesh"].get<size_t>()]["primitives"][0]["targets"][0];
    // translation (5, 0, 0) and scale (1, 3, 0.5): (0, 0, 1) → (0, 0, 0.5), (0.5, 0.5, 0) → (0.5, 1.5, 0)
    std::vector<double> d = values(baked, cache, target["POSITION"]);
    EXPECT_EQ(d, (std::vector<double>{0, 0, 0.5, 0, 0, 0.5, 0.5, 1.5, 0}));
    EXPECT_EQ(baked.json["accessors"][target["POSITION"].get<size_t>()]["min"], json({0.0, 0.0, 0.0}));
    EXPECT_EQ(baked.json["accessors"][target["POSITION"].get<size_t>()]["max"], json({0.5, 1.5, 0.5}));
}

TEST_F(BakeOracle, ZeroScaleLeavesNormalsThatVanishAndSaysSo) {
    bool said = false;
    for (const std::string& w : result.warnings) said = said || w.find("map to zero length") != std::string::npos;
    EXPECT_TRUE(said);
}

TEST_F(BakeOracle, SparseDataIsDensifiedAndNothingReplacedIsLeftBehind) {
    EXPECT_FALSE(accessor_of(11, "POSITION").contains("sparse"));
    EXPECT_EQ(accessor_of(11, "POSITION")["max"], json({1.0, 1.0, -1.5}));
    DataReferences before = count_data_references(input.json), after = count_data_references(baked.json);
    auto unreferenced = [](const std::vector<size_t>& counts) { return std::count(counts.begin(), counts.end(), 0u); };
    // Unused in the input, and kept: the dense base of the sparse accessor and the two
    // accessors the scene builder made for the sparse indices and values.
    EXPECT_EQ(unreferenced(before.accessors), 3);
    EXPECT_EQ(unreferenced(after.accessors), 3);
    EXPECT_EQ(unreferenced(after.buffer_views), 0);
    EXPECT_EQ(baked.json["buffers"].size(), 1u);
    EXPECT_EQ(baked.held_buffers.size(), 0u);  // data URIs in, a data URI out
}

// tests/data/scene.gltf: a skin, an animated joint, a camera, a node extension, a shared
// mesh under a sheared parent chain.
TEST(Bake, SkinsCamerasAndExtensionsKeepTheirPlace) {
    std::string error;
    std::optional<Document> input = load_document(SHRT_TEST_DATA_DIR "/scene.gltf", LoadOptions{}, error);
    std::optional<Document> baked = load_document(SHRT_TEST_DATA_DIR "/scene.gltf", LoadOptions{}, error);
    ASSERT_TRUE(input && baked) << error;
    BakeResult r = bake_transforms(*baked, BakeOptions{});
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    EXPECT_EQ(expect_draws_the_same(*input, *baked), 6u);  // the triangle of Hand (baked) and of Mirror (kept)
    const json& in = input->json["nodes"];
    const json& out = baked->json["nodes"];
    EXPECT_EQ(out[0], in[0]);  // Root: a joint, and the parent of the animated Joint
    EXPECT_EQ(out[7], in[7]);  // Joint: animated
    EXPECT_EQ(out[8], in[8]);  // Camera, under Root
    EXPECT_EQ(out[9], in[9]);  // Skinned: never baked
    EXPECT_EQ(baked->json["meshes"][1], input->json["meshes"][1]);
    // Mirror (an extension) takes what its cleared parent Body handed down: Body × Mirror.
    std::string e;
    const mat4 body = read_node_transform(in[1], e)->matrix, mirror = read_node_transform(in[4], e)->matrix;
    EXPECT_EQ(out[4]["matrix"], matrix_json(body * mirror));
    EXPECT_FALSE(out[1].contains("matrix"));
    EXPECT_FALSE(out[3].contains("rotation") || out[3].contains("scale"));
    std::vector<int> kept;
    for (const KeptTransform& k : r.kept) kept.push_back(k.node);
    EXPECT_EQ(kept, (std::vector<int>{0, 4, 7, 8}));
}

// The new accessors are made on several threads and written in plan order: the document,
// its bytes and the messages are the same for every thread count.
TEST(Bake, EveryThreadCountGivesTheSameDocument) {
    Document one = bake_scene_document();
    BakeOptions options;
    options.jobs = 1;
    const BakeResult r1 = bake_transforms(one, options);
    ASSERT_TRUE(r1.ok);
    // The scene's buffer is a data URI, and so is the baked one: the dump holds the bytes.
    ASSERT_TRUE(one.held_buffers.empty());
    ASSERT_EQ(one.json["buffers"][0]["uri"].get<std::string>().rfind("data:", 0), 0u);
    for (unsigned jobs : {2u, 3u, 8u}) {
        Document many = bake_scene_document();
        options.jobs = jobs;
        const BakeResult r = bake_transforms(many, options);
        ASSERT_TRUE(r.ok) << jobs;
        EXPECT_EQ(many.json.dump(), one.json.dump()) << jobs;
        EXPECT_EQ(r.warnings, r1.warnings) << jobs;
        EXPECT_EQ(r.accessors_promoted, r1.accessors_promoted) << jobs;
    }
    EXPECT_FALSE(r1.warnings.empty());  // the scene has data that warns (zero scale, promotion)
}

// One small mesh drawn by many nodes, each under its own transform (a mirror every third
// node): thousands of accessors made at once from the same two, while the bufferViews
// grow from one to thousands. While they are made, nothing may be written into the
// document they are read from: a write that moves the bufferViews under a reader is a
// use of freed memory that the sanitizer builds report, and in a release build such a
// race made the bake fail with "bufferView 0 does not exist".
Document one_mesh_many_nodes(size_t n) {
    std::string bin(72, '\0');
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, normals[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    std::memcpy(bin.data(), positions, sizeof positions);
    std::memcpy(bin.data() + 36, normals, sizeof normals);
    json doc = {{"asset", {{"version", "2.0"}}},
                {"scene", 0u},
                {"scenes", json::array({{{"nodes", json::array()}}})},
                {"buffers", json::array({{{"byteLength", 72u},
                                          {"uri", "data:application/octet-stream;base64," + encode_base64(bin)}}})},
                {"bufferViews", json::array({{{"buffer", 0u}, {"byteLength", 72u}}})},
                {"accessors", json::array({{{"bufferView", 0u}, {"componentType", 5126u}, {"count", 3u}, {"type", "VEC3"},
                                            {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
                                           {{"bufferView", 0u}, {"byteOffset", 36u}, {"componentType", 5126u},
                                            {"count", 3u}, {"type", "VEC3"}}})},
                {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0u}, {"NORMAL", 1u}}}}})}}})}};
    for (size_t i = 0; i < n; ++i) {
        const double x = static_cast<double>(i);
        doc["nodes"].push_back({{"mesh", 0u}, {"translation", {x, 0.5, -x}}, {"scale", {i % 3 ? 1.0 : -1.0, 2.0, 1.0}}});
        doc["scenes"][0]["nodes"].push_back(i);
    }
    return as_read(doc, "many.gltf");
}

TEST(Bake, OneMeshUnderManyTransformsOnManyThreadsGivesTheSameDocument) {
    Document one = one_mesh_many_nodes(5000);
    BakeOptions options;
    options.jobs = 1;
    ASSERT_TRUE(bake_transforms(one, options).ok);
    // The originals are gone; the mirrored triangles share one reversed index list.
    EXPECT_EQ(one.json["accessors"].size(), 2 * 5000u + 1);
    EXPECT_EQ(one.json["meshes"].size(), 5000u);
    for (int run = 0; run < 3; ++run) {
        Document many = one_mesh_many_nodes(5000);
        options.jobs = 8;
        const BakeResult r = bake_transforms(many, options);
        ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
        EXPECT_EQ(r.primitives_reversed, 1667u);
        EXPECT_EQ(many.json.dump(), one.json.dump());
    }
}

TEST(Bake, SceneOptionBakesOnlyThatScene) {
    Document doc = bake_scene_document();
    BakeOptions options;
    options.scene = 1;
    BakeResult r = bake_transforms(doc, options);
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(doc.json["nodes"][14].contains("translation"));
    EXPECT_EQ(doc.json["nodes"][3]["scale"], json({-1.0, 1.0, 1.0}));
    EXPECT_EQ(r.nodes_cleared, 1u);
    EXPECT_EQ(r.meshes_added, 1u);  // Quad stays for the nodes of scene 0
    options.scene = 2;
    Document again = bake_scene_document();
    r = bake_transforms(again, options);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors, std::vector<std::string>{"--scene 2: the file has 2 scenes"});
}

// A document of one triangle (float positions at 0, 1 and 1 on the axes) drawn by the
// nodes given, as read from a file.
Document triangle_document(const json& nodes, const json& roots) {
    std::string bin;
    for (float v : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) bin.append(reinterpret_cast<const char*>(&v), 4);
    const json doc = {{"asset", {{"version", "2.0"}}},
                      {"scenes", {{{"nodes", roots}}}},
                      {"nodes", nodes},
                      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
                      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                                      {"min", {0, 0, 0}}, {"max", {1, 1, 0}}}}},
                      {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}}},
                      {"buffers", {{{"byteLength", 36}, {"uri", "data:application/octet-stream;base64," + encode_base64(bin)}}}}};
    return as_read(doc, "t.gltf");
}

// Transforms whose product, or whose effect on the data, a float cannot hold are refused:
// written, they would be null in the matrix or the bounds and infinite in the data.
TEST(Bake, RefusesWhatOverflowsInsteadOfWritingInfinity) {
    const json huge = {1e200, 1e200, 1e200};
    Document nested = triangle_document({{{"scale", huge}, {"children", {1}}}, {{"scale", huge}}}, {0});
    BakeResult r = bake_transforms(nested, BakeOptions{});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors, std::vector<std::string>{
                            "nodes[1]: its transform times those above it overflows (not finite), which cannot be baked"});

    for (bool whole : {false, true}) {
        Document drawn = triangle_document({{{"scale", huge}, {"mesh", 0}}}, {0});
        BakeOptions options;
        options.whole_accessors = whole;
        r = bake_transforms(drawn, options);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.errors, std::vector<std::string>{"node 0: meshes[0].primitives[0].attributes.POSITION: accessors[0] "
                                                     "element 1 does not fit a float once transformed, which cannot be baked"})
            << whole;
    }
    // Large, and still a float: baked.
    Document large = triangle_document({{{"scale", {1e30, 1, 1}}, {"mesh", 0}}}, {0});
    r = bake_transforms(large, BakeOptions{});
    ASSERT_TRUE(r.ok) << r.errors[0];
    EXPECT_EQ(large.json["accessors"][0]["max"], json({1e30f, 1.0, 0.0}));
}

// A child index written -0 is node 0, for the node graph and for what its parent pushes
// down (before, the graph took it and the parent's transform was dropped on the way).
TEST(Bake, AChildWrittenMinusZeroTakesItsParentsTransform) {
    Document doc = triangle_document(json::array(), {1});
    doc.json["nodes"] = json::parse(R"([{"mesh": 0}, {"translation": [1, 2, 3], "children": [-0]}])");
    const BakeResult r = bake_transforms(doc, BakeOptions{});
    ASSERT_TRUE(r.ok) << r.errors[0];
    EXPECT_EQ(r.meshes_baked, 1u);
    EXPECT_EQ(doc.json["accessors"][0]["min"], json({1.0, 2.0, 3.0}));
    EXPECT_EQ(doc.json["nodes"][1], json::parse(R"({"children": [0]})"));
}

// Messages name the node that draws a primitive, the input's mesh and the member at
// fault, on the planning side and on the worker side alike.
TEST(Bake, MessagesNameThePlaceInTheInput) {
    auto errors_for = [](const json& primitive, const json& scale) {
        Document doc = triangle_document({{{"name", "Leg"}, {"scale", scale}, {"mesh", 1}}}, {0});
        doc.json["meshes"].push_back({{"primitives", {primitive}}});
        doc.json["accessors"].push_back({{"bufferView", 0u}, {"componentType", 5126u}, {"count", 4u}, {"type", "VEC2"}});
        return bake_transforms(doc, BakeOptions{}).errors;
    };
    const json plain = {2, 2, 2}, mirrored = {-1, 1, 1};
    const std::string at = "node 0 \"Leg\": meshes[1].primitives[0]";
    const std::vector<std::tuple<json, json, std::string>> cases = {
        {json::parse(R"({"attributes": 3})"), plain, ": attributes are required"},
        {json::parse(R"({"attributes": {"POSITION": 7}})"), plain, ".attributes.POSITION: not an accessor index"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "targets": 3})"), plain, ".targets: not an array"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "targets": [{"POSITION": 0}, 5]})"), plain,
         ".targets[1]: not an object"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "targets": [{"NORMAL": 9}]})"), plain,
         ".targets[0].NORMAL: not an accessor index"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "indices": 9})"), mirrored, ".indices: not an accessor index"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "mode": "x"})"), mirrored, ".mode: not an integer"},
        {json::parse(R"({"attributes": {"NORMAL": 0}})"), mirrored, ": a primitive without indices needs POSITION"},
        {json::parse(R"({"attributes": {"POSITION": 1}})"), plain,
         ".attributes.POSITION: accessors[1] has 2 components, POSITION needs 3"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "targets": [{"TANGENT": 1}]})"), plain,
         ".targets[0].TANGENT: accessors[1] has 2 components, target TANGENT needs 3"},
    };
    for (const auto& [primitive, scale, message] : cases)
        EXPECT_EQ(errors_for(primitive, scale), std::vector<std::string>{at + message}) << primitive.dump();
}

}  // namespace
}  // namespace shrt
