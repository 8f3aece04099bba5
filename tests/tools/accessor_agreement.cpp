#include "tools/accessor_agreement.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>

#include "gltf/accessor.hpp"
#include "gltf/document.hpp"
#include "tools/tinygltf_accessors.hpp"

namespace shrt::tinygltf_check {
namespace {

std::string shortest(double v) {
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}

// Images are not what is compared: tinygltf is told every one loads, so that a file whose
// images its decoder does not know (or that are not there) is still checked.
bool accept_any_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                      void*) {
    return true;
}

bool starts_with_glb_magic(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    return in.gcount() == 4 && std::string_view(magic, 4) == "glTF";
}

bool load_with_tinygltf(const std::string& path, tinygltf::Model& model, std::string& error) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(accept_any_image, nullptr);
    std::string warning;
    const bool ok = starts_with_glb_magic(path) ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                                                : loader.LoadASCIIFromFile(&model, &error, &warning, path);
    if (!ok && error.empty()) error = "failed without a message";
    // Its messages end in a newline, some have several lines: one line each here.
    while (!error.empty() && error.back() == '\n') error.pop_back();
    for (char& c : error)
        if (c == '\n') c = ' ';
    return ok;
}

}  // namespace

std::string first_difference(const std::string& file, size_t index, int components,
                             const std::vector<double>& from_tinygltf, const std::vector<double>& from_shrt) {
    const std::string where = file + ": accessors[" + std::to_string(index) + "]";
    if (from_tinygltf.size() != from_shrt.size())
        return where + ": tinygltf gives " + std::to_string(from_tinygltf.size()) + " values, shrt " +
               std::to_string(from_shrt.size());
    for (size_t i = 0; i < from_tinygltf.size(); ++i) {
        const double a = from_tinygltf[i], b = from_shrt[i];
        if (std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b) || (std::isnan(a) && std::isnan(b))) continue;
        const size_t n = components > 0 ? static_cast<size_t>(components) : 1;
        return where + " element " + std::to_string(i / n) + " component " + std::to_string(i % n) +
               ": tinygltf gives " + shortest(a) + ", shrt " + shortest(b);
    }
    return "";
}

FileAgreement check_file(const std::string& path) {
    FileAgreement out;
    tinygltf::Model model;
    std::string error;
    if (!load_with_tinygltf(path, model, error)) {
        out.problems.push_back(path + ": tinygltf cannot load it: " + error);
        return out;
    }
    std::optional<Document> doc = load_document(path, LoadOptions{}, error);
    if (!doc) {
        out.problems.push_back(path + ": shrt cannot load it: " + error);
        return out;
    }
    BufferCache buffers(*doc);
    for (size_t i = 0; i < model.accessors.size(); ++i) {
        if (!compressed_reason(model, i).empty()) continue;
        const std::string where = path + ": accessors[" + std::to_string(i) + "]";
        std::optional<std::vector<double>> ours = decode_accessor(model, i, error);
        if (!ours) {
            out.problems.push_back(where + ": from tinygltf's bytes: " + error);
            continue;
        }
        std::optional<AccessorData> theirs = read_accessor(*doc, buffers, i, error);
        if (!theirs) {
            out.problems.push_back(where + ": shrt: " + error);
            continue;
        }
        std::string difference = first_difference(path, i, theirs->components, *ours, theirs->values);
        if (difference.empty())
            ++out.agreed;
        else
            out.problems.push_back(std::move(difference));
    }
    return out;
}

}  // namespace shrt::tinygltf_check
