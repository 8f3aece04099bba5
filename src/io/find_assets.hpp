// Expands command-line paths: files stay as given, directories are searched recursively
// for .gltf, .glb and .obj files (any case), sorted so output order is stable.
#pragma once

#include <string>
#include <vector>

namespace shrt {

struct FoundAssets {
    std::vector<std::string> files;
    std::vector<std::string> errors;  // "DIR: cannot read: ..." for unreadable directories
};

FoundAssets find_assets(const std::vector<std::string>& paths);

}  // namespace shrt
