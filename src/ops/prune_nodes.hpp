// --prune: nodes that carry nothing removed, and every reference to the nodes after them
// renumbered (scenes, children, skins' joints and skeleton, animation targets).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shrt {

// Removes each node i with candidates[i] (nodes past the vector are not candidates) that
// draws and carries nothing (no mesh, camera, skin or extension), whose children are all
// removed, and that nothing names (skins, animations). Returns how many were removed. A
// document using an extension not known to name no node is left as it is (nodes could be
// named where this does not look), `why_not` saying which.
size_t prune_empty_nodes(nlohmann::ordered_json& doc, const std::vector<bool>& candidates, std::string& why_not);

}  // namespace shrt
