// A text stream rewritten chunk by chunk on several threads, in bounded memory, with the
// output in input order: chunks of whole lines are read on the calling thread, handed
// to worker threads, and written back in sequence. Used by the OBJ rewriter, whose
// number parsing and printing is too slow for one core on large files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "io/byte_stream.hpp"

namespace shrt {

struct LineChunkOptions {
    size_t chunk_bytes = 512 << 10;  // input per chunk, extended to the end of its last line
    size_t max_line = 1 << 20;     // longer lines (bytes before the '\n') are an error
    unsigned threads = 2;          // worker threads, at least 1
};

// What a chunk's transform says: ok, or the first bad line (1-based within the chunk).
struct ChunkOutcome {
    bool ok = true;
    uint64_t line = 0;  // 0: the input as a whole, which only the chunk opening it can say
    std::string error;
};

// Rewrites `lines` (whole lines, each ending in '\n' except perhaps the input's last)
// by appending to `out` (empty on entry); `input_start` says they open the input (where a
// byte-order mark would be). Runs on worker thread `worker` (0 to threads-1); chunks of
// one worker never overlap in time, so per-worker state needs no lock.
using ChunkTransform =
    std::function<ChunkOutcome(std::string_view lines, bool input_start, std::string& out, unsigned worker)>;

struct LinePipelineResult {
    enum class Failure { none, read, write, line };
    Failure failure = Failure::none;
    uint64_t line = 0;  // 1-based line of the input, for Failure::line; 0: the input as a whole
    std::string error;
    bool ok() const { return failure == Failure::none; }
};

// Stops at the first failure in input order: nothing after a bad line is written, but
// what came before it may have been.
LinePipelineResult rewrite_lines(ByteStream& in, ByteSink& out, const LineChunkOptions& options,
                                 const ChunkTransform& transform);

}  // namespace shrt
