// `shrt flatten --report json` and the notes on the nodes that stay where they are.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ops/flatten_nodes.hpp"

namespace shrt {

// One entry of the report's "files" array.
nlohmann::ordered_json flatten_file_json(const std::string& file, const std::string& output, const FlattenResult& r);

// "nodes[7] \"Joint\" stays where it is: animated", one a staying node, then r.notes.
std::vector<std::string> flatten_notes(const FlattenResult& r);

}  // namespace shrt
