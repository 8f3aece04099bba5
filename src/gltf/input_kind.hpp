// Whether an input is Wavefront OBJ rather than glTF, for the commands that read both.
#pragma once

#include <string_view>

#include "io/byte_source.hpp"

namespace shrt {

// By the extension (.obj; .gltf and .glb are not), else by the first bytes: neither the
// GLB magic nor a JSON object means OBJ (CLI.md, inputs).
bool is_obj_input(std::string_view path, const ByteSource& source);

}  // namespace shrt
