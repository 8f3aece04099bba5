// Compressed geometry read through read_accessor: EXT_meshopt_compression views and
// KHR_draco_mesh_compression primitives, made here with the libraries' own encoders (so
// that the decoding is checked against what was encoded, not against itself), accessors
// without a bufferView (zeros), and corrupt streams refused with the view or primitive
// named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <meshoptimizer.h>

#include "codec/draco_mesh.hpp"
#include "codec/meshopt_stream.hpp"
#include "gltf/accessor.hpp"
#include "gltf/uri.hpp"
#include "ops/bake_transforms.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

std::string data_uri(const std::string& bytes) { return "data:application/octet-stream;base64," + encode_base64(bytes); }

std::optional<AccessorData> read(const json& doc, size_t index, std::string& error) {
    std::optional<Document> d = load_document_from(memory_source(doc.dump()), "mem", ".", LoadOptions{}, error);
    if (!d) return std::nullopt;
    BufferCache cache(*d);
    return read_accessor(*d, cache, index, error);
}

template <typename T>
std::string bytes_of(const std::vector<T>& values) {
    std::string out(values.size() * sizeof(T), '\0');
    std::memcpy(out.data(), values.data(), out.size());
    return out;
}

std::string encode_vertices(const std::string& raw, size_t count, size_t stride) {
    std::vector<unsigned char> out(meshopt_encodeVertexBufferBound(count, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), raw.data(), count, stride));
    return {out.begin(), out.end()};
}

// A document whose buffer 0 holds `stream` and whose buffer 1 is a fallback without data,
// as gltfpack -cc writes it; accessor 0 reads view 0.
json meshopt_document(const std::string& stream, const json& extension, uint64_t view_length, const json& accessor) {
    json ext = extension;
    ext["buffer"] = 0u;
    ext["byteLength"] = stream.size();
    json view = {{"buffer", 1u}, {"byteLength", view_length}, {"extensions", {{"EXT_meshopt_compression", ext}}}};
    if (ext.contains("byteStride") && ext["mode"] == "ATTRIBUTES") view["byteStride"] = ext["byteStride"];
    return {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"EXT_meshopt_compression"}},
            {"extensionsRequired", {"EXT_meshopt_compression"}},
            {"buffers", json::array({{{"byteLength", stream.size()}, {"uri", data_uri(stream)}},
                                     {{"byteLength", view_length},
                                      {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}})},
            {"bufferViews", json::array({view})},
            {"accessors", json::array({accessor})}};
}

TEST(MeshoptView, AttributesReadAsTheyWereEncoded) {
    // 7 float VEC3 positions, stride 12.
    std::vector<float> positions;
    for (int i = 0; i < 21; ++i) positions.push_back(static_cast<float>(i * 0.37 - 3.0));
    const std::string stream = encode_vertices(bytes_of(positions), 7, 12);
    const json doc = meshopt_document(stream, {{"byteStride", 12u}, {"count", 7u}, {"mode", "ATTRIBUTES"}}, 84,
                                      {{"bufferView", 0u}, {"componentType", 5126u}, {"count", 7u}, {"type", "VEC3"}});
    std::string error;
    std::optional<AccessorData> a = read(doc, 0, error);
    ASSERT_TRUE(a) << error;
    ASSERT_EQ(a->values.size(), 21u);
    for (size_t i = 0; i < 21; ++i) EXPECT_EQ(a->values[i], static_cast<double>(positions[i])) << i;
}

TEST(MeshoptView, TrianglesAndIndexSequencesReadAsTheyWereEncoded) {
    const std::vector<uint32_t> indices = {0, 1, 2, 2, 1, 3, 3, 4, 2, 5, 4, 3};
    std::vector<unsigned char> tri(meshopt_encodeIndexBufferBound(indices.size(), 6));
    tri.resize(meshopt_encodeIndexBuffer(tri.data(), tri.size(), indices.data(), indices.size()));
    std::vector<unsigned char> seq(meshopt_encodeIndexSequenceBound(indices.size(), 6));
    seq.resize(meshopt_encodeIndexSequence(seq.data(), seq.size(), indices.data(), indices.size()));
    for (const auto& [mode, stream] : {std::pair{"TRIANGLES", std::string(tri.begin(), tri.end())},
                                       std::pair{"INDICES", std::string(seq.begin(), seq.end())}})
        for (uint64_t size : {2u, 4u}) {
            const json doc = meshopt_document(
                stream, {{"byteStride", size}, {"count", indices.size()}, {"mode", mode}}, size * indices.size(),
                {{"bufferView", 0u}, {"componentType", size == 2 ? 5123u : 5125u}, {"count", indices.size()}, {"type", "SCALAR"}});
            std::string error;
            std::optional<AccessorData> a = read(doc, 0, error);
            ASSERT_TRUE(a) << mode << " " << size << ": " << error;
            ASSERT_EQ(a->values.size(), indices.size());
            // The triangle codec may start a triangle at another corner, keeping its winding.
            const bool rotates = std::string_view(mode) == "TRIANGLES";
            for (size_t f = 0; f < indices.size(); f += 3) {
                bool same = false;
                for (size_t r = 0; r < (rotates ? 3u : 1u); ++r)
                    same = same || (a->values[f] == indices[f + r] && a->values[f + 1] == indices[f + (r + 1) % 3] &&
                                    a->values[f + 2] == indices[f + (r + 2) % 3]);
                EXPECT_TRUE(same) << mode << " " << size << " triangle " << f / 3;
            }
        }
}

TEST(MeshoptView, OctahedralNormalsComeBackUnit) {
    // Unit vectors, encoded by the library's filter into 8-bit octahedral codes: decoded,
    // they are unit to the filter's precision and point where they did.
    std::vector<float> normals;
    for (int i = 0; i < 8; ++i) {
        const double a = i * 0.7, b = i * 0.3 - 1.0;
        normals.insert(normals.end(), {static_cast<float>(std::cos(a) * std::cos(b)),
                                       static_cast<float>(std::sin(a) * std::cos(b)), static_cast<float>(std::sin(b)), 0.f});
    }
    std::string codes(8 * 4, '\0');
    meshopt_encodeFilterOct(codes.data(), 8, 4, 8, normals.data());
    const std::string stream = encode_vertices(codes, 8, 4);
    const json doc = meshopt_document(stream, {{"byteStride", 4u}, {"count", 8u}, {"mode", "ATTRIBUTES"}, {"filter", "OCTAHEDRAL"}},
                                      32, {{"bufferView", 0u}, {"componentType", 5120u}, {"normalized", true},
                                           {"count", 8u}, {"type", "VEC3"}});
    std::string error;
    std::optional<AccessorData> a = read(doc, 0, error);
    ASSERT_TRUE(a) << error;
    for (size_t i = 0; i < 8; ++i) {
        const double* v = &a->values[i * 3];
        EXPECT_NEAR(std::hypot(v[0], v[1], v[2]), 1.0, 0.02) << i;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[c], normals[i * 4 + static_cast<size_t>(c)], 0.03) << i << " " << c;
    }
}

TEST(MeshoptView, ACorruptOrTruncatedStreamNamesItsView) {
    std::vector<float> positions(300);
    for (size_t i = 0; i < positions.size(); ++i) positions[i] = static_cast<float>(std::sin(static_cast<double>(i)));
    const std::string stream = encode_vertices(bytes_of(positions), 100, 12);
    const json accessor = {{"bufferView", 0u}, {"componentType", 5126u}, {"count", 100u}, {"type", "VEC3"}};
    const json ext = {{"byteStride", 12u}, {"count", 100u}, {"mode", "ATTRIBUTES"}};
    std::string error;
    EXPECT_FALSE(read(meshopt_document(stream.substr(0, stream.size() / 2), ext, 1200, accessor), 0, error));
    EXPECT_EQ(error, "bufferViews[0].extensions.EXT_meshopt_compression: the meshopt stream is corrupt, truncated, "
                     "or of a codec version this decoder does not know");
    std::string wrong_header = stream;
    wrong_header[0] = '\x7f';
    EXPECT_FALSE(read(meshopt_document(wrong_header, ext, 1200, accessor), 0, error));
    EXPECT_NE(error.find("corrupt"), std::string::npos) << error;
    // The extension's rules, before the decoder sees the bytes.
    EXPECT_FALSE(read(meshopt_document(stream, {{"byteStride", 6u}, {"count", 200u}, {"mode", "ATTRIBUTES"}}, 1200, accessor),
                      0, error));
    EXPECT_EQ(error, "bufferViews[0].extensions.EXT_meshopt_compression: ATTRIBUTES needs a byteStride of 4 to 256, a "
                     "multiple of 4");
    // A count no stream of its size could decode to is refused before anything is made.
    const json huge = {{"byteStride", 12u}, {"count", 100000000u}, {"mode", "ATTRIBUTES"}};
    EXPECT_FALSE(read(meshopt_document(stream, huge, 1200000000, accessor), 0, error));
    EXPECT_EQ(error, "bufferViews[0].extensions.EXT_meshopt_compression: count 100000000 × byteStride 12 is more than "
                     "a meshopt stream of " + std::to_string(stream.size()) + " bytes decodes to");
    EXPECT_FALSE(read(meshopt_document(stream, ext, 1196, accessor), 0, error));
    EXPECT_EQ(error, "bufferViews[0].extensions.EXT_meshopt_compression: count 100 × byteStride 12 is not the "
                     "bufferView's byteLength 1196");
}

TEST(MeshoptStream, TheExtensionsCombinationsOfModeStrideAndFilter) {
    std::string error;
    EXPECT_FALSE(decode_meshopt("", 4, 2, MeshoptMode::triangles, MeshoptFilter::none, error));
    EXPECT_EQ(error, "TRIANGLES needs a count that is a multiple of 3");
    EXPECT_FALSE(decode_meshopt("", 3, 8, MeshoptMode::indices, MeshoptFilter::none, error));
    EXPECT_EQ(error, "index modes need a byteStride of 2 or 4");
    EXPECT_FALSE(decode_meshopt("", 3, 4, MeshoptMode::indices, MeshoptFilter::octahedral, error));
    EXPECT_EQ(error, "index modes take no filter");
    EXPECT_FALSE(decode_meshopt("", 3, 12, MeshoptMode::attributes, MeshoptFilter::octahedral, error));
    EXPECT_EQ(error, "OCTAHEDRAL needs a byteStride of 4 or 8");
    EXPECT_FALSE(decode_meshopt("", 3, 4, MeshoptMode::attributes, MeshoptFilter::quaternion, error));
    EXPECT_EQ(error, "QUATERNION needs a byteStride of 8");
}

TEST(ZeroFilledAccessor, WithoutABufferViewItIsZeros) {
    const json doc = {{"asset", {{"version", "2.0"}}},
                      {"accessors", json::array({{{"componentType", 5126u}, {"count", 4u}, {"type", "VEC3"}}})}};
    std::string error;
    std::optional<AccessorData> a = read(doc, 0, error);
    ASSERT_TRUE(a) << error;
    EXPECT_EQ(a->values, std::vector<double>(12, 0.0));
}

// A Draco mesh of `faces` triangles with float positions (given per corner) and, when
// `uv`, float texture coordinates; encoded without quantization, so that it is lossless.
std::string draco_bytes(const std::vector<float>& corners, const std::vector<float>* uv, int& position_id, int& uv_id) {
    const int faces = static_cast<int>(corners.size() / 9);
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(faces);
    position_id = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    uv_id = uv ? builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32) : -1;
    for (int f = 0; f < faces; ++f) {
        const float* p = &corners[static_cast<size_t>(f) * 9];
        builder.SetAttributeValuesForFace(position_id, draco::FaceIndex(f), p, p + 3, p + 6);
        if (uv) {
            const float* t = &(*uv)[static_cast<size_t>(f) * 6];
            builder.SetAttributeValuesForFace(uv_id, draco::FaceIndex(f), t, t + 2, t + 4);
        }
    }
    std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    draco::Encoder encoder;
    encoder.SetSpeedOptions(5, 5);
    draco::EncoderBuffer buffer;
    EXPECT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &buffer).ok());
    return {buffer.data(), buffer.size()};
}

json draco_document(const std::string& bytes, size_t points, size_t corners, int position_id, int uv_id) {
    json attributes = {{"POSITION", 1u}};
    json ids = {{"POSITION", position_id}};
    json accessors = json::array({{{"componentType", 5125u}, {"count", corners}, {"type", "SCALAR"}},
                                  {{"componentType", 5126u}, {"count", points}, {"type", "VEC3"}}});
    if (uv_id >= 0) {
        attributes["TEXCOORD_0"] = 2u;
        ids["TEXCOORD_0"] = uv_id;
        accessors.push_back({{"componentType", 5126u}, {"count", points}, {"type", "VEC2"}});
    }
    return {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"KHR_draco_mesh_compression"}},
            {"extensionsRequired", {"KHR_draco_mesh_compression"}},
            {"buffers", json::array({{{"byteLength", bytes.size()}, {"uri", data_uri(bytes)}}})},
            {"bufferViews", json::array({{{"buffer", 0u}, {"byteLength", bytes.size()}}})},
            {"accessors", accessors},
            {"meshes", json::array({{{"primitives",
                                      json::array({{{"attributes", attributes},
                                                    {"indices", 0u},
                                                    {"extensions", {{"KHR_draco_mesh_compression",
                                                                     {{"bufferView", 0u}, {"attributes", ids}}}}}}})}}})}};
}

TEST(DracoPrimitive, EveryCornerIsWhereTheEncoderWasToldItIs) {
    // Three triangles, two sharing an edge; each corner's position and uv, as given.
    const std::vector<float> corners = {0, 0, 0, 1, 0, 0, 0, 1, 0,  1, 0, 0, 1, 1, 0, 0, 1, 0,  5, 5, 5, 6, 5, 5, 5, 7, 5.5f};
    const std::vector<float> uv = {0, 0, 1, 0, 0, 1,  1, 0, 1, 1, 0, 1,  .25f, .5f, .75f, .5f, .5f, 1};
    int position_id = 0, uv_id = 0;
    const std::string bytes = draco_bytes(corners, &uv, position_id, uv_id);
    std::string error;
    std::optional<DracoMesh> mesh = DracoMesh::decode(bytes, error);
    ASSERT_TRUE(mesh) << error;
    ASSERT_EQ(mesh->corner_count(), 9u);
    const json doc = draco_document(bytes, mesh->point_count(), 9, position_id, uv_id);
    std::optional<AccessorData> indices = read(doc, 0, error);
    ASSERT_TRUE(indices) << error;
    std::optional<AccessorData> positions = read(doc, 1, error);
    ASSERT_TRUE(positions) << error;
    std::optional<AccessorData> texcoords = read(doc, 2, error);
    ASSERT_TRUE(texcoords) << error;
    ASSERT_EQ(indices->values.size(), 9u);
    // Draco may reorder faces and rotate their corners; each triangle is found again, its
    // corners in the same cyclic order (the winding kept).
    std::vector<bool> found(3, false);
    for (size_t f = 0; f < 3; ++f) {
        auto corner = [&](size_t k, int c) { return positions->values[static_cast<size_t>(indices->values[f * 3 + k]) * 3 + static_cast<size_t>(c)]; };
        auto corner_uv = [&](size_t k, int c) { return texcoords->values[static_cast<size_t>(indices->values[f * 3 + k]) * 2 + static_cast<size_t>(c)]; };
        bool matched = false;
        for (size_t g = 0; g < 3 && !matched; ++g)
            for (size_t rot = 0; rot < 3 && !matched; ++rot) {
                bool same = true;
                for (size_t k = 0; k < 3; ++k) {
                    for (int c = 0; c < 3; ++c) same = same && corner((k + rot) % 3, c) == corners[g * 9 + k * 3 + static_cast<size_t>(c)];
                    for (int c = 0; c < 2; ++c) same = same && corner_uv((k + rot) % 3, c) == uv[g * 6 + k * 2 + static_cast<size_t>(c)];
                }
                if (same && !found[g]) found[g] = matched = true;
            }
        EXPECT_TRUE(matched) << "face " << f;
    }
}

TEST(DracoPrimitive, ACountOtherThanTheMeshsOrCorruptBytesNameThePrimitive) {
    const std::vector<float> corners = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    int position_id = 0, uv_id = 0;
    const std::string bytes = draco_bytes(corners, nullptr, position_id, uv_id);
    std::string error;
    EXPECT_FALSE(read(draco_document(bytes, 4, 3, position_id, -1), 1, error));
    EXPECT_EQ(error, "accessors[1]: count 4, but the Draco mesh of meshes[0].primitives[0] has 3 points");
    EXPECT_FALSE(read(draco_document(bytes.substr(0, bytes.size() - 6), 3, 3, position_id, -1), 1, error));
    EXPECT_EQ(error.rfind("meshes[0].primitives[0].extensions.KHR_draco_mesh_compression: Draco: ", 0), 0u) << error;
    // An accessor the extension does not name reads as it says: here without a view, zeros.
    json doc = draco_document(bytes, 3, 3, position_id, -1);
    doc["accessors"].push_back({{"componentType", 5126u}, {"count", 3u}, {"type", "VEC2"}});
    std::optional<AccessorData> other = read(doc, 2, error);
    ASSERT_TRUE(other) << error;
    EXPECT_EQ(other->values, std::vector<double>(6, 0.0));
}

std::optional<Document> loaded(const json& doc, std::string& error) {
    return load_document_from(memory_source(doc.dump()), "mem", ".", LoadOptions{}, error);
}

TEST(BakeCompressed, AMeshoptPrimitiveBakedWholeLeavesNoTraceOfTheExtension) {
    std::vector<float> positions;
    for (int i = 0; i < 21; ++i) positions.push_back(static_cast<float>(i * 0.25 - 2.0));
    json doc = meshopt_document(encode_vertices(bytes_of(positions), 7, 12),
                                {{"byteStride", 12u}, {"count", 7u}, {"mode", "ATTRIBUTES"}}, 84,
                                {{"bufferView", 0u}, {"componentType", 5126u}, {"count", 7u}, {"type", "VEC3"}});
    doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0u}}}, {"mode", 0u}}})}}});
    doc["nodes"] = json::array({{{"mesh", 0u}, {"translation", {1.0, 2.0, 3.0}}}});
    doc["scenes"] = json::array({{{"nodes", {0u}}}});
    std::string error;
    std::optional<Document> d = loaded(doc, error);
    ASSERT_TRUE(d) << error;
    const BakeResult r = bake_transforms(*d, BakeOptions{});
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    EXPECT_EQ(r.primitives_decompressed, 1u);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_EQ(r.notes[0], "meshes[0].primitives[0]: compressed data decoded; the baked data is written as plain accessors");
    EXPECT_FALSE(d->json.contains("extensionsUsed"));
    EXPECT_FALSE(d->json.contains("extensionsRequired"));
    ASSERT_EQ(d->json["buffers"].size(), 1u);  // the fallback is gone with the last view of it
    EXPECT_FALSE(d->json["bufferViews"][0].contains("extensions"));
    BufferCache cache(*d);
    const size_t position = d->json["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<size_t>();
    std::optional<AccessorData> a = read_accessor(*d, cache, position, error);
    ASSERT_TRUE(a) << error;
    for (size_t i = 0; i < 21; ++i)
        EXPECT_EQ(a->values[i], static_cast<double>(static_cast<float>(positions[i] + 1.0 + static_cast<double>(i % 3))))
            << i;
}

TEST(BakeCompressed, ADracoPrimitiveBakedGetsPlainAccessorsForAllItsData) {
    const std::vector<float> corners = {0, 0, 0, 1, 0, 0, 0, 1, 0,  1, 0, 0, 1, 1, 0, 0, 1, 0};
    const std::vector<float> uv = {0, 0, 1, 0, 0, 1,  1, 0, 1, 1, 0, 1};
    int position_id = 0, uv_id = 0;
    const std::string bytes = draco_bytes(corners, &uv, position_id, uv_id);
    std::string error;
    std::optional<DracoMesh> mesh = DracoMesh::decode(bytes, error);
    ASSERT_TRUE(mesh) << error;
    json doc = draco_document(bytes, mesh->point_count(), 6, position_id, uv_id);
    // Two nodes: one baked (scale 2), one that keeps its transform (animated), so that the
    // Draco data stays for it.
    doc["meshes"].push_back(doc["meshes"][0]);
    doc["nodes"] = json::array({{{"mesh", 0u}, {"scale", {2.0, 2.0, 2.0}}}, {{"mesh", 1u}, {"translation", {0.0, 0.0, 1.0}}}});
    doc["scenes"] = json::array({{{"nodes", {0u, 1u}}}});
    doc["animations"] = json::array({{{"channels", json::array({{{"sampler", 0u}, {"target", {{"node", 1u}, {"path", "translation"}}}}})},
                                      {"samplers", json::array({{{"input", 3u}, {"output", 4u}}})}}});
    const std::string times = bytes_of(std::vector<float>{0.f}), moves = bytes_of(std::vector<float>{0.f, 0.f, 1.f});
    doc["buffers"].push_back({{"byteLength", 16u}, {"uri", data_uri(times + moves)}});
    doc["bufferViews"].push_back({{"buffer", 1u}, {"byteLength", 16u}});
    doc["accessors"].push_back({{"bufferView", 1u}, {"componentType", 5126u}, {"count", 1u}, {"type", "SCALAR"}, {"min", {0.0}}, {"max", {0.0}}});
    doc["accessors"].push_back({{"bufferView", 1u}, {"byteOffset", 4u}, {"componentType", 5126u}, {"count", 1u}, {"type", "VEC3"}});
    std::optional<Document> d = loaded(doc, error);
    ASSERT_TRUE(d) << error;
    const BakeResult r = bake_transforms(*d, BakeOptions{});
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    EXPECT_EQ(r.primitives_decompressed, 1u);
    const json& baked = d->json["meshes"][0]["primitives"][0];
    const json& kept = d->json["meshes"][1]["primitives"][0];
    EXPECT_FALSE(baked.contains("extensions"));
    EXPECT_TRUE(kept["extensions"].contains("KHR_draco_mesh_compression"));
    EXPECT_EQ(d->json["extensionsUsed"], json::array({"KHR_draco_mesh_compression"}));
    BufferCache cache(*d);
    for (const char* member : {"POSITION", "TEXCOORD_0"})
        EXPECT_TRUE(d->json["accessors"][baked["attributes"][member].get<size_t>()].contains("bufferView")) << member;
    EXPECT_TRUE(d->json["accessors"][baked["indices"].get<size_t>()].contains("bufferView"));
    // What the baked primitive draws: the Draco mesh's corners, scaled by 2, uv as they were.
    std::optional<AccessorData> i_in = read_accessor(*d, cache, kept["indices"].get<size_t>(), error);
    std::optional<AccessorData> p_in = read_accessor(*d, cache, kept["attributes"]["POSITION"].get<size_t>(), error);
    std::optional<AccessorData> t_in = read_accessor(*d, cache, kept["attributes"]["TEXCOORD_0"].get<size_t>(), error);
    std::optional<AccessorData> i_out = read_accessor(*d, cache, baked["indices"].get<size_t>(), error);
    std::optional<AccessorData> p_out = read_accessor(*d, cache, baked["attributes"]["POSITION"].get<size_t>(), error);
    std::optional<AccessorData> t_out = read_accessor(*d, cache, baked["attributes"]["TEXCOORD_0"].get<size_t>(), error);
    ASSERT_TRUE(i_in && p_in && t_in && i_out && p_out && t_out) << error;
    ASSERT_EQ(i_out->values, i_in->values);
    for (size_t k = 0; k < p_in->values.size(); ++k) EXPECT_EQ(p_out->values[k], 2 * p_in->values[k]) << k;
    EXPECT_EQ(t_out->values, t_in->values);
}

}  // namespace
}  // namespace shrt
