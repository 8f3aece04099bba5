#include "obj/apply_obj.hpp"

#include <optional>
#include <vector>

#include "io/obj_text_check.hpp"

namespace shrt {

ObjApplyResult apply_obj(ByteStream& in, ByteSink& out, const ObjApplyOptions& options) {
    const ObjLineTransform lines(options.transform, options.precision);
    std::vector<ObjCounts> per_worker(std::max(1u, options.chunks.threads));
    ChunkTransform transform = [&](std::string_view chunk, bool input_start, std::string& rewritten,
                                   unsigned worker) -> ChunkOutcome {
        // Copied through, UTF-16 or binary data would come out untransformed.
        if (std::optional<ObjTextRefusal> refusal = refuse_non_obj_text(chunk, input_start))
            return ChunkOutcome{false, refusal->line, std::move(refusal->message)};
        const size_t mark = input_start ? utf8_byte_order_mark_length(chunk) : 0;
        rewritten.append(chunk.substr(0, mark));
        return lines.rewrite(chunk.substr(mark), rewritten, per_worker[worker]);
    };
    ObjApplyResult result;
    result.run = rewrite_lines(in, out, options.chunks, transform);
    for (const ObjCounts& c : per_worker) result.counts += c;
    return result;
}

}  // namespace shrt
