#include "cli/node_selection.hpp"

namespace shrt {

void add_nodes_option(CLI::App& app, std::string& nodes) {
    app.add_option("--nodes", nodes,
                   "only these nodes and their subtrees: comma-separated node indices and name globs (* and ?)")
        ->check(CLI::Validator(
            [](std::string& text) {
                std::string error;
                return parse_node_selector(text, error) ? std::string() : error;
            },
            "SELECTOR"))
        ->type_name("SELECTOR");
}

std::optional<NodeSelector> node_selector_of(const std::string& nodes) {
    if (nodes.empty()) return std::nullopt;
    std::string error;
    return parse_node_selector(nodes, error);
}

}  // namespace shrt
