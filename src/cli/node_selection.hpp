// --nodes SELECTOR, for the commands that change only some nodes' transforms.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace shrt {

// The selector is checked as it is read (gltf/node_selector parse_node_selector): a
// malformed one is a usage error.
void add_nodes_option(CLI::App& app, std::string& nodes);

}  // namespace shrt
