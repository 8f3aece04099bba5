// A .glb written is self-contained (CLI.md): every image with a uri goes into its BIN chunk
// behind a bufferView of its own, with the mimeType its source tells; nothing is written
// beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gltf/document.hpp"
#include "gltf/embed_images.hpp"
#include "gltf/resources.hpp"
#include "gltf/save_document.hpp"
#include "gltf/uri.hpp"
#include "unit/document_files.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

using test::kData;
using test::read_bytes;

size_t entries(const fs::path& dir) {
    return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

class EmbedImages : public test::DocumentFiles {
protected:
    void SetUp() override {
        DocumentFiles::SetUp();
        fs::create_directories(dir / "out");
    }
    // The GLB written to out/x.glb, read back, with its BIN chunk.
    Document saved_glb(const Document& doc, std::string& bin) {
        SaveResult r = save_document(doc, (dir / "out" / "x.glb").string(), ContainerFormat::glb);
        EXPECT_TRUE(r.ok) << r.error;
        Document glb = test::load(dir / "out" / "x.glb");
        std::string error;
        std::optional<std::string> bytes = load_buffer(glb, 0, error);
        EXPECT_TRUE(bytes) << error;
        bin = bytes.value_or("");
        return glb;
    }
};

TEST(ImageType, FromTheBytesMagic) {
    using namespace std::literals;
    EXPECT_EQ(image_type_from_bytes("\x89PNG\r\n\x1a\n\0\0\0\rIHDR"sv), "image/png");
    EXPECT_EQ(image_type_from_bytes("\xFF\xD8\xFF\xE0\0\x10JFIF"sv), "image/jpeg");
    EXPECT_EQ(image_type_from_bytes("RIFF\x24\0\0\0WEBPVP8 "sv), "image/webp");
    EXPECT_EQ(image_type_from_bytes("\xABKTX 20\xBB\r\n\x1a\n\0\0"sv), "image/ktx2");
    EXPECT_EQ(image_type_from_bytes("RIFF\x24\0\0\0WAVEfmt "sv), "");
    EXPECT_EQ(image_type_from_bytes("\xABKTX 11\xBB\r\n\x1a\n"sv), "");  // KTX 1 is not a glTF image
    EXPECT_EQ(image_type_from_bytes("\x89PNG"), "");  // cut short
    EXPECT_EQ(image_type_from_bytes(""), "");
}

TEST(ImageType, FromTheFileNameExtension) {
    EXPECT_EQ(image_type_from_name("a/b.png"), "image/png");
    EXPECT_EQ(image_type_from_name("B.JPG"), "image/jpeg");
    EXPECT_EQ(image_type_from_name("c.jpeg"), "image/jpeg");
    EXPECT_EQ(image_type_from_name("d.WebP"), "image/webp");
    EXPECT_EQ(image_type_from_name("e.ktx2"), "image/ktx2");
    EXPECT_EQ(image_type_from_name("f.bin"), "");
    EXPECT_EQ(image_type_from_name("png"), "");
}

TEST_F(EmbedImages, ExternalImageGoesAfterTheBuffersAndNothingBesideTheGlb) {
    std::string error;
    std::optional<Document> doc = load_document((kData / "scene.gltf").string(), LoadOptions{}, error);
    ASSERT_TRUE(doc) << error;
    std::string bin;
    Document glb = saved_glb(*doc, bin);
    EXPECT_EQ(entries(dir / "out"), 1u);  // x.glb alone: no image copied beside it
    const std::string png = read_bytes(kData / "checker tex.png");
    // scene.bin's 380 bytes, then the image at the next multiple of 4 (380).
    ASSERT_EQ(glb.json["buffers"].size(), 1u);
    EXPECT_EQ(glb.json["buffers"][0]["byteLength"], 380 + png.size());
    EXPECT_EQ(bin.substr(0, 380), read_bytes(kData / "scene.bin"));
    EXPECT_EQ(glb.json["bufferViews"].size(), 11u);
    EXPECT_EQ(glb.json["bufferViews"][10].dump(),
              R"({"buffer":0,"byteOffset":380,"byteLength":)" + std::to_string(png.size()) + "}");
    // The uri's place taken by the view and the type; the name kept after them.
    EXPECT_EQ(glb.json["images"].dump(), R"([{"bufferView":10,"mimeType":"image/png","name":"checker"}])");
    EXPECT_EQ(bin.substr(380, png.size()), png);
}

TEST_F(EmbedImages, DataUriImageIsDecodedIntoTheBinChunk) {
    std::string error;
    std::optional<Document> doc = load_document((kData / "embedded.gltf").string(), LoadOptions{}, error);
    ASSERT_TRUE(doc) << error;
    std::optional<DataUri> image = decode_data_uri(doc->json["images"][0]["uri"].get<std::string>(), error);
    ASSERT_TRUE(image) << error;
    std::string bin;
    Document glb = saved_glb(*doc, bin);
    EXPECT_EQ(glb.json["images"].dump(), R"([{"bufferView":10,"mimeType":"image/png"}])");
    EXPECT_EQ(glb.json["bufferViews"][10]["byteOffset"], 380);
    EXPECT_EQ(glb.json["bufferViews"][10]["byteLength"], image->bytes.size());
    EXPECT_EQ(bin.substr(380), image->bytes);
}

TEST_F(EmbedImages, TypeFromDataUriThenBytesThenNameAndAStatedOneKept) {
    std::ofstream(dir / "plain.jpg", std::ios::binary) << "not really a JPEG";
    std::ofstream(dir / "named.bin", std::ios::binary) << "\x89PNG\r\n\x1a\nrest";
    const std::string text = R"({"asset": {"version": "2.0"},
        "buffers": [{"uri": "data:application/octet-stream;base64,AAECAw==", "byteLength": 3}],
        "images": [{"uri": "data:image/webp;base64,AAEC"},
                   {"uri": "data:application/octet-stream;base64,/9j/4A=="},
                   {"uri": "plain.jpg", "extras": {"k": 1}},
                   {"name": "first", "uri": "named.bin", "extensions": {"EXT_x": {}}},
                   {"uri": "data:;base64,AAAA", "mimeType": "image/ktx2"},
                   {"bufferView": 0, "mimeType": "image/png"}],
        "bufferViews": [{"buffer": 0, "byteLength": 2}]})";
    std::string bin;
    Document glb = saved_glb(from_json(text), bin);
    EXPECT_EQ(glb.json["images"].dump(),
              R"([{"bufferView":1,"mimeType":"image/webp"},)"
              R"({"bufferView":2,"mimeType":"image/jpeg"},)"
              R"({"bufferView":3,"mimeType":"image/jpeg","extras":{"k":1}},)"
              R"({"name":"first","bufferView":4,"mimeType":"image/png","extensions":{"EXT_x":{}}},)"
              R"({"bufferView":5,"mimeType":"image/ktx2"},)"
              R"({"bufferView":0,"mimeType":"image/png"}])");
    // Each at a multiple of 4 after the buffer's 3 bytes.
    std::vector<std::pair<uint64_t, uint64_t>> placed;
    for (size_t v = 1; v <= 5; ++v)
        placed.push_back({glb.json["bufferViews"][v]["byteOffset"].get<uint64_t>(),
                          glb.json["bufferViews"][v]["byteLength"].get<uint64_t>()});
    EXPECT_EQ(placed, (std::vector<std::pair<uint64_t, uint64_t>>{{4, 3}, {8, 4}, {12, 17}, {32, 12}, {44, 3}}));
    EXPECT_EQ(bin.substr(12, 17), "not really a JPEG");
    EXPECT_EQ(bin.substr(44), std::string(3, '\0'));
    EXPECT_EQ(glb.json["buffers"][0]["byteLength"], 47);
}

TEST_F(EmbedImages, AnImageOfNoKnownTypeIsRefusedByName) {
    std::ofstream(dir / "texture.dat", std::ios::binary) << "????";
    for (const auto& [uri, message] :
         std::vector<std::pair<std::string, std::string>>{
             {"data:application/octet-stream;base64,AAAA",
              "images[1]: its data URI: neither its bytes nor its name say PNG, JPEG, WebP or KTX2; give the image a "
              "mimeType"},
             {"texture.dat",
              "images[1]: 'texture.dat': neither its bytes nor its name say PNG, JPEG, WebP or KTX2; give the image a "
              "mimeType"},
             {"../outside.png",
              "images[1]: URI '../outside.png' leaves the asset's folder (use --allow-external-uris to follow it)"},
             {"missing.png", "images[1]: 'missing.png': cannot open: No such file or directory"}}) {
        const std::string text = R"({"asset": {"version": "2.0"}, "images": [{"uri": "data:image/png;base64,AAAA"},
            {"uri": ")" + uri + R"("}]})";
        SaveResult r = save_document(from_json(text), (dir / "out" / "x.glb").string(), ContainerFormat::glb);
        EXPECT_FALSE(r.ok) << uri;
        EXPECT_FALSE(r.write_failed) << uri;
        EXPECT_EQ(r.error, message);
        EXPECT_EQ(entries(dir / "out"), 0u) << uri;
    }
}

TEST_F(EmbedImages, ImagesAloneMakeTheBinChunk) {
    std::string bin;
    Document glb = saved_glb(from_json(R"({"asset": {"version": "2.0"},
        "images": [{"uri": "data:image/png;base64,AAECAwQ="}]})"),
                             bin);
    EXPECT_EQ(glb.json["buffers"].dump(), R"([{"byteLength":5}])");
    EXPECT_EQ(glb.json["bufferViews"].dump(), R"([{"buffer":0,"byteOffset":0,"byteLength":5}])");
    EXPECT_EQ(bin, std::string("\0\1\2\3\4", 5));
}

TEST_F(EmbedImages, GltfOutputKeepsImageUris) {
    std::string error;
    std::optional<Document> doc = load_document((kData / "scene.gltf").string(), LoadOptions{}, error);
    ASSERT_TRUE(doc) << error;
    ASSERT_TRUE(save_document(*doc, (dir / "out" / "x.gltf").string(), ContainerFormat::gltf).ok);
    json out = json::parse(read_bytes(dir / "out" / "x.gltf"));
    EXPECT_EQ(out["images"], doc->json["images"]);
    EXPECT_EQ(read_bytes(dir / "out" / "checker tex.png"), read_bytes(kData / "checker tex.png"));
}

TEST_F(EmbedImages, AGlbWithImagesInViewsKeepsItsJsonAndOneWithAUriDoesNot) {
    std::string error;
    std::optional<Document> glb = load_document((kData / "scene.glb").string(), LoadOptions{}, error);
    ASSERT_TRUE(glb) << error;
    EXPECT_FALSE(container_keeps_json(*glb, ContainerFormat::glb));  // its image has a uri
    glb->json["images"][0] = json::parse(R"({"bufferView": 9, "mimeType": "image/png"})");
    EXPECT_TRUE(container_keeps_json(*glb, ContainerFormat::glb));
}

}  // namespace
}  // namespace shrt
