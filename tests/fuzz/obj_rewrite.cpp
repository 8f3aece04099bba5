// Fuzz target: the streamed OBJ rewriter of `shrt apply` (obj/apply_obj.hpp) over bytes in
// memory, under a mirror with shear (faces reversed, normals by the cofactor matrix), with
// small chunks and two threads so that chunk boundaries fall inside lines. The same input
// in one chunk on one thread must give the same bytes.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "obj/apply_obj.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace shrt;
    const std::string text = fuzz::bytes_of(data, size);
    ObjApplyOptions options;
    options.transform = mat4(-1, 0, 0, 0, 0.5, 2, 0, 0, 0, 0, 1, 0, 3, -1, 0.25, 1);
    options.chunks.max_line = 4096;
    auto run = [&](size_t chunk, unsigned threads, std::string& out) {
        options.chunks.chunk_bytes = chunk;
        options.chunks.threads = threads;
        StringStream in(text);
        StringSink sink;
        ObjApplyResult r = apply_obj(in, sink, options);
        out = sink.bytes();
        return r.run.failure;
    };
    std::string small, whole;
    auto a = run(64, 2, small);
    auto b = run(1 << 20, 1, whole);
    if (a != b) fuzz::invariant_failed("chunked and whole runs disagree on failure");
    if (a == LinePipelineResult::Failure::none && small != whole)
        fuzz::invariant_failed("chunked and whole runs give different bytes");
    return 0;
}
