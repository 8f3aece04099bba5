// --nodes SELECTOR, for the commands that change only some nodes' transforms.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "gltf/node_selector.hpp"

namespace shrt {

// The selector is checked as it is read (gltf/node_selector parse_node_selector): a
// malformed one is a usage error.
void add_nodes_option(CLI::App& app, std::string& nodes);

// The selector the option read (checked then); nullopt when it was not given.
std::optional<NodeSelector> node_selector_of(const std::string& nodes);

}  // namespace shrt
