// One glTF file read by two independent loaders: tinygltf (its bytes decoded by
// tools/tinygltf_accessors.hpp) and shrt's own (gltf/document.hpp, gltf/accessor.hpp). Both
// decode the same bytes to doubles, so every value must agree exactly.
#pragma once

#include <string>
#include <vector>

namespace shrt::tinygltf_check {

struct FileAgreement {
    size_t agreed = 0;                  // accessors compared and found equal
    std::vector<std::string> problems;  // one line each, naming the file and the accessor
};

FileAgreement check_file(const std::string& path);

// The first place where `from_tinygltf` and `from_shrt` (count × components values of
// accessors[index] of `file`) differ, as a problem line; empty when they agree bit for bit
// (NaN agrees with NaN).
std::string first_difference(const std::string& file, size_t index, int components,
                             const std::vector<double>& from_tinygltf, const std::vector<double>& from_shrt);

}  // namespace shrt::tinygltf_check
