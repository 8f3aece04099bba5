// `shrt bake --report json`: what was baked and which transforms stayed, and why.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ops/bake_transforms.hpp"

namespace shrt {

// One entry of the report's "files" array.
nlohmann::ordered_json bake_file_json(const std::string& file, const std::string& output, const BakeResult& result);

// "nodes[3] \"Camera\" keeps its transform: camera, skin joint"
std::string kept_transform_text(const KeptTransform& kept);
// The same for each, as notes to print.
std::vector<std::string> kept_transform_notes(const std::vector<KeptTransform>& kept);

}  // namespace shrt
