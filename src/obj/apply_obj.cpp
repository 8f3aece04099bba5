#include "obj/apply_obj.hpp"

#include <vector>

namespace shrt {

ObjApplyResult apply_obj(ByteStream& in, ByteSink& out, const ObjApplyOptions& options) {
    const ObjLineTransform lines(options.transform, options.precision);
    std::vector<ObjCounts> per_worker(std::max(1u, options.chunks.threads));
    ChunkTransform transform = [&](std::string_view chunk, std::string& rewritten, unsigned worker) {
        return lines.rewrite(chunk, rewritten, per_worker[worker]);
    };
    ObjApplyResult result;
    result.run = rewrite_lines(in, out, options.chunks, transform);
    for (const ObjCounts& c : per_worker) result.counts += c;
    return result;
}

}  // namespace shrt
