// --input-format and --allow-external-uris, for commands that read glTF (and OBJ) files.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "gltf/document.hpp"

namespace shrt {

struct InputArgs {
    std::string input_format;  // empty: by the bytes (and for OBJ, the extension)
    bool allow_external_uris = false;
};

// --input-format takes gltf and glb, and obj too with `reads_obj`.
void add_input_options(CLI::App& app, InputArgs& args, bool reads_uris, bool reads_obj = false);
LoadOptions resolve_input(const InputArgs& args);

}  // namespace shrt
