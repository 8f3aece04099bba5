// --input-format and --allow-external-uris, for commands that read glTF (and OBJ) files.
#pragma once

#include <string>
#include <vector>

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

// Standard input can be read once: a second '-' among `files` is a usage error (printed;
// exit_usage returned), else exit_ok.
int check_stdin_once(const std::vector<std::string>& files, const std::string& command);

// Why `command`, which reads glTF only (rewrite, bake), refuses an input named .obj without
// --input-format (empty: it does not). Other bytes that are not glTF the loader refuses.
std::string obj_input_refusal(const std::string& file, const InputArgs& args, const std::string& command);

}  // namespace shrt
