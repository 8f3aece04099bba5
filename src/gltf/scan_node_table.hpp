// The node table and asset version straight from glTF JSON text, in one pass that keeps
// only `asset.version`, `scenes[].nodes` and the nodes' name, children, matrix,
// translation, rotation and scale, and checks but skips everything else.
#pragma once

#include <optional>
#include <string_view>

#include "gltf/document.hpp"
#include "gltf/node_table.hpp"

namespace shrt {

struct ScannedNodes {
    AssetVersion asset;
    NodeTable table;
};

// The same table as node_table_from_json of the parsed text, or nullopt when the text
// must go to the full parser: it is not valid JSON or not an object (the parser says
// what is wrong), or it holds a form this scanner leaves to the parser (an index that is
// not a 64-bit integer, a number out of double range, nesting deeper than 512).
std::optional<ScannedNodes> scan_node_table(std::string_view text);

}  // namespace shrt
