// What `shrt inspect` reports of a Wavefront OBJ file, which has no node transforms: each
// object (o) and group (g) with what the file lists while it is the current one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/byte_source.hpp"
#include "math/types.hpp"

namespace shrt {

// OBJ numbers vertices across the whole file, so an entry counts the statements that
// appear while it is current: its own `v`, `vn` and `f` lines, and the bounds of its own
// `v` positions, not of the vertices its faces use (those may belong to an entry before,
// and would need every position kept in memory). A name met again (`g wheel` twice)
// continues its entry, as OBJ's groups do.
struct ObjEntry {
    std::string statement;  // "o" or "g"; empty for what comes before the first of them
    std::string name;       // the rest of that line
    uint64_t vertices = 0, normals = 0, faces = 0;
    uint64_t non_unit_normals = 0;  // length off 1 by more than kNormalTolerance
    bool has_bounds = false;        // any v line with finite x y z
    vec3 min{0.0}, max{0.0};
};

struct ObjInspection {
    std::vector<ObjEntry> entries;  // in order of first appearance
    // "line 12: v: 'x' is not a number", ...: the first 20, then how many more.
    std::vector<std::string> errors;
};

// Streams the file: memory holds one line and the entries. Nullopt, with `error`, when
// the file cannot be read.
std::optional<ObjInspection> inspect_obj(const ByteSource& source, std::string& error);

}  // namespace shrt
