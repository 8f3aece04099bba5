// Who refers to which accessor and bufferView, so that an operation that replaces vertex
// data can drop what it left unreferenced, and renumber everything that points past it.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shrt {

struct DataReferences {
    std::vector<size_t> accessors;     // references to each accessor
    std::vector<size_t> buffer_views;  // references to each bufferView
};

// Counts the references glTF 2.0 defines (mesh attributes, indices and targets, skins,
// animation samplers, accessors and sparse accessors, images) and those of
// EXT_mesh_gpu_instancing.
DataReferences count_data_references(const nlohmann::ordered_json& doc);

// Removes the accessors and bufferViews that `before` counted and the document no longer
// refers to, then renumbers every reference. Data that was unreferenced before is kept.
// Refused (false, `why_not`) when the document uses an extension that might refer to
// accessors or bufferViews in ways not known here; the document is then unchanged.
bool remove_orphaned_data(nlohmann::ordered_json& doc, const DataReferences& before, std::string& why_not);

}  // namespace shrt
