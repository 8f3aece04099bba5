// An OBJ file rewritten under one affine transform (see obj/transform_lines.hpp for what
// each statement becomes), streamed: memory stays bounded whatever the input's size, and
// large inputs are rewritten on several threads with the output in input order.
#pragma once

#include "io/byte_stream.hpp"
#include "io/parallel_lines.hpp"
#include "math/types.hpp"
#include "obj/transform_lines.hpp"

namespace shrt {

struct ObjApplyOptions {
    mat4 transform{1.0};  // affine
    int precision = 0;    // see ObjLineTransform
    LineChunkOptions chunks;
};

struct ObjApplyResult {
    LinePipelineResult run;  // the first failure: read, write, or a bad line (with its number)
    ObjCounts counts;
};

// Reads `in` to its end and writes the rewritten file to `out`; stops at the first
// failure, after which `out` holds an incomplete file for the caller to discard. Bytes that
// are not OBJ text (io/obj_text_check.hpp) are such a failure, as they are for inspect and
// lint; a UTF-8 byte-order mark is copied and the line after it rewritten.
ObjApplyResult apply_obj(ByteStream& in, ByteSink& out, const ObjApplyOptions& options);

}  // namespace shrt
