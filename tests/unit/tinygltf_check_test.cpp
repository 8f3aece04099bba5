// tinygltf_check's own decoding, against values worked out by hand from the bytes, and
// proof that it reports what it is there to report: a disagreement, a file one loader refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "gltf/accessor.hpp"
#include "gltf/document.hpp"
#include "gltf/uri.hpp"
#include "tools/accessor_agreement.hpp"
#include "tools/tinygltf_accessors.hpp"

namespace shrt::tinygltf_check {
namespace {

// 36 bytes: int16 pairs, three floats, a normalized-ubyte MAT2 whose columns are padded to
// 4 bytes (the pad bytes 0xEE must not be read), and a sparse accessor's index and value.
std::string buffer_bytes() {
    std::string b;
    auto put16 = [&](int16_t v) { b.append(reinterpret_cast<const char*>(&v), 2); };
    auto put_float = [&](float v) { b.append(reinterpret_cast<const char*>(&v), 4); };
    for (int16_t v : {int16_t{32767}, int16_t{-32768}, int16_t{16384}, int16_t{-1}}) put16(v);  // 0: SHORT VEC2 ×2
    for (float v : {1.5f, -2.25f, 0.1f}) put_float(v);                                            // 8: FLOAT VEC3
    b += std::string("\xFF\x00\xEE\xEE\x33\x66\xEE\xEE", 8);                                     // 20: UBYTE MAT2
    b += std::string("\x02\x00\x00\x00", 4);                                                     // 28: sparse index 2
    put_float(7.5f);                                                                              // 32: its value
    return b;
}

std::string gltf_text(const std::string& extra_top_level = "") {
    return R"({"asset":{"version":"2.0"},)" + extra_top_level + R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
           encode_base64(buffer_bytes()) + R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":8},{"buffer":0,"byteOffset":8,"byteLength":12},
 {"buffer":0,"byteOffset":20,"byteLength":8},{"buffer":0,"byteOffset":28,"byteLength":1},
 {"buffer":0,"byteOffset":32,"byteLength":4}],
"accessors":[
 {"bufferView":0,"componentType":5122,"normalized":true,"count":2,"type":"VEC2"},
 {"bufferView":1,"componentType":5126,"count":1,"type":"VEC3"},
 {"bufferView":2,"componentType":5121,"normalized":true,"count":1,"type":"MAT2"},
 {"componentType":5126,"count":3,"type":"SCALAR","sparse":{"count":1,
   "indices":{"bufferView":3,"componentType":5121},"values":{"bufferView":4}}}]})";
}

tinygltf::Model load(const std::string& text) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string error, warning;
    EXPECT_TRUE(loader.LoadASCIIFromString(&model, &error, &warning, text.data(), static_cast<unsigned>(text.size()), "."))
        << error;
    return model;
}

std::vector<double> decoded(const tinygltf::Model& model, size_t index) {
    std::string error;
    std::optional<std::vector<double>> v = decode_accessor(model, index, error);
    EXPECT_TRUE(v) << error;
    return v.value_or(std::vector<double>{});
}

// A folder for the files one test writes, removed with it (ctest runs each test in a process
// of its own, so the process id keeps them apart).
class ScratchFolder {
public:
    ScratchFolder()
        : path_(std::filesystem::temp_directory_path() / ("tinygltf_check_test." + std::to_string(::getpid()))) {
        std::filesystem::create_directories(path_);
    }
    ~ScratchFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path_ / name, std::ios::binary) << text;
        return (path_ / name).string();
    }

private:
    std::filesystem::path path_;
};

TEST(TinygltfCheck, DecodesComponentsAsWorkedOutByHand) {
    const tinygltf::Model model = load(gltf_text());
    // §3.11: max(c / 32767, −1); −32768 clamps to −1.
    EXPECT_EQ(decoded(model, 0), (std::vector<double>{1.0, -1.0, 16384.0 / 32767.0, -1.0 / 32767.0}));
    EXPECT_EQ(decoded(model, 1), (std::vector<double>{1.5, -2.25, static_cast<double>(0.1f)}));
    // Columns (255, 0) and (51, 102) over 255, the pad bytes between them skipped.
    EXPECT_EQ(decoded(model, 2), (std::vector<double>{1.0, 0.0, 0.2, 0.4}));
    // No bufferView: zeros, then element 2 replaced by the sparse value.
    EXPECT_EQ(decoded(model, 3), (std::vector<double>{0.0, 0.0, 7.5}));
}

TEST(TinygltfCheck, LeavesOutCompressedAccessors) {
    tinygltf::Model model = load(gltf_text());
    EXPECT_EQ(compressed_reason(model, 1), "");
    model.bufferViews[1].extensions["EXT_meshopt_compression"] = tinygltf::Value();
    EXPECT_EQ(compressed_reason(model, 1), "EXT_meshopt_compression");
    tinygltf::Primitive p;
    p.attributes["POSITION"] = 0;
    p.extensions["KHR_draco_mesh_compression"] = tinygltf::Value();
    model.meshes.emplace_back().primitives.push_back(p);
    EXPECT_EQ(compressed_reason(model, 0), "KHR_draco_mesh_compression");
    EXPECT_EQ(compressed_reason(model, 3), "");
}

TEST(TinygltfCheck, ReportsTheFirstDifference) {
    EXPECT_EQ(first_difference("a.gltf", 4, 3, {1, 2, 3, 4, 5, 6}, {1, 2, 3, 4, 5, 6}), "");
    EXPECT_EQ(first_difference("a.gltf", 4, 3, {1, 2, 3, 4, 0.5, 6}, {1, 2, 3, 4, 0.25, 7}),
              "a.gltf: accessors[4] element 1 component 1: tinygltf gives 0.5, shrt 0.25");
    // Bit for bit: −0 is not 0; NaN agrees with NaN.
    EXPECT_EQ(first_difference("a.gltf", 0, 1, {-0.0}, {0.0}), "a.gltf: accessors[0] element 0 component 0: tinygltf gives -0, shrt 0");
    EXPECT_EQ(first_difference("a.gltf", 0, 1, {std::nan("")}, {std::nan("")}), "");
    EXPECT_EQ(first_difference("a.gltf", 2, 1, {1, 2}, {1}), "a.gltf: accessors[2]: tinygltf gives 2 values, shrt 1");
}

TEST(TinygltfCheck, FileWhoseReadersAgree) {
    // Without the padded MAT2, which shrt's reader does not lay out by §3.6.2.4.
    nlohmann::json j = nlohmann::json::parse(gltf_text());
    j["accessors"].erase(2);
    const ScratchFolder folder;
    const std::string path = folder.write("agree.gltf", j.dump());
    const FileAgreement result = check_file(path);
    EXPECT_EQ(result.problems, std::vector<std::string>{});
    EXPECT_EQ(result.agreed, 3u);
}

// A data URI longer than its buffer's byteLength: tinygltf refuses the file, shrt reads the
// byteLength bytes it needs. The check fails, naming the file and who refused it.
TEST(TinygltfCheck, FileOneReaderRefusesIsAProblem) {
    const std::string floats = std::string("\x00\x00\x80\x3F", 4) + std::string("\x00\x00\x00\x40", 4) +
                               std::string("\x00\x00\x40\x40", 4) + std::string("\x00\x00\x80\x40", 4);  // 1 2 3 4
    const std::string text = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":"data:application/octet-stream;base64,)" +
                             encode_base64(floats) + R"("}],"bufferViews":[{"buffer":0,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":1,"type":"VEC3"}]})";
    const ScratchFolder folder;
    const std::string path = folder.write("long-uri.gltf", text);

    std::string error;
    std::optional<Document> doc = load_document(path, LoadOptions{}, error);
    ASSERT_TRUE(doc) << error;
    BufferCache buffers(*doc);
    std::optional<AccessorData> data = read_accessor(*doc, buffers, 0, error);
    ASSERT_TRUE(data) << error;
    EXPECT_EQ(data->values, (std::vector<double>{1, 2, 3}));

    const FileAgreement result = check_file(path);
    EXPECT_EQ(result.agreed, 0u);
    ASSERT_EQ(result.problems.size(), 1u);
    const std::string expected_start = path + ": tinygltf cannot load it: ";
    EXPECT_EQ(result.problems[0].substr(0, expected_start.size()), expected_start) << result.problems[0];
    EXPECT_EQ(result.problems[0].find('\n'), std::string::npos);
}

}  // namespace
}  // namespace shrt::tinygltf_check
