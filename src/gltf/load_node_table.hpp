// Loading for the commands that need only where the nodes are (inspect): the container
// is read as for a Document, the JSON goes through scan_node_table, and only what that
// scanner leaves to the full parser is parsed into a tree, so that every error message
// is the one load_document gives.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "gltf/document.hpp"
#include "gltf/node_table.hpp"
#include "gltf/scan_node_table.hpp"

namespace shrt {

struct LoadedNodes {
    ContainerFormat format = ContainerFormat::gltf;
    NodeTable table;
    // True when the scan's visitor took the nodes, and the table has none: their spans are
    // of `text`, which `text_owner` (the source, or the bytes read from it) keeps. False
    // when the text went to the full parser: the visitor saw nothing, the table has them.
    bool visited = false;
    std::string_view text;
    std::shared_ptr<const void> text_owner;
};

std::optional<LoadedNodes> load_node_table(const std::shared_ptr<const ByteSource>& source, std::string_view name,
                                           const LoadOptions& options, std::string& error, const ScanOptions& scan = {});

}  // namespace shrt
