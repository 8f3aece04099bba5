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

// JSON text kept readable: a view of a mapped file, or bytes read from the source.
struct HeldText {
    std::string_view text;
    std::shared_ptr<const void> owner;   // the source, or the bytes read
    const ByteSource* source = nullptr;  // when the text is a view of it (`owner`), at `offset`
    uint64_t offset = 0;
    // Text [begin, end) will not be read for a while: a mapped file gives back its pages.
    void release(size_t begin, size_t end) const {
        if (source && begin < end) source->release(offset + begin, end - begin);
    }
};

struct LoadedNodes {
    ContainerFormat format = ContainerFormat::gltf;
    NodeTable table;
    // True when the scan's visitor took the nodes, and the table has none: their spans are
    // of `text`. False when the text went to the full parser: the visitor saw nothing, the
    // table has them.
    bool visited = false;
    HeldText text;
};

std::optional<LoadedNodes> load_node_table(const std::shared_ptr<const ByteSource>& source, std::string_view name,
                                           const LoadOptions& options, std::string& error, const ScanOptions& scan = {});

}  // namespace shrt
