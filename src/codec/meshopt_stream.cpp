#include "codec/meshopt_stream.hpp"

#include <cstdint>

#include <meshoptimizer.h>

namespace shrt {
namespace {

// The extension's limits on each mode's stride, and on the filters (§ Mode and filter
// combinations), checked before the decoders see the bytes: they assume them.
const char* unfit(size_t count, size_t stride, MeshoptMode mode, MeshoptFilter filter) {
    switch (mode) {
        case MeshoptMode::attributes:
            if (stride == 0 || stride % 4 != 0 || stride > 256) return "ATTRIBUTES needs a byteStride of 4 to 256, a multiple of 4";
            break;
        case MeshoptMode::triangles:
            if (count % 3 != 0) return "TRIANGLES needs a count that is a multiple of 3";
            [[fallthrough]];
        case MeshoptMode::indices:
            if (stride != 2 && stride != 4) return "index modes need a byteStride of 2 or 4";
            if (filter != MeshoptFilter::none) return "index modes take no filter";
            break;
    }
    switch (filter) {
        case MeshoptFilter::none: break;
        case MeshoptFilter::octahedral:
            if (stride != 4 && stride != 8) return "OCTAHEDRAL needs a byteStride of 4 or 8";
            break;
        case MeshoptFilter::quaternion:
            if (stride != 8) return "QUATERNION needs a byteStride of 8";
            break;
        case MeshoptFilter::exponential:
            if (stride % 4 != 0) return "EXPONENTIAL needs a byteStride that is a multiple of 4";
            break;
    }
    return nullptr;
}

}  // namespace

std::optional<MeshoptMode> meshopt_mode(std::string_view name) {
    if (name == "ATTRIBUTES") return MeshoptMode::attributes;
    if (name == "TRIANGLES") return MeshoptMode::triangles;
    if (name == "INDICES") return MeshoptMode::indices;
    return std::nullopt;
}

std::optional<MeshoptFilter> meshopt_filter(std::string_view name) {
    if (name == "NONE") return MeshoptFilter::none;
    if (name == "OCTAHEDRAL") return MeshoptFilter::octahedral;
    if (name == "QUATERNION") return MeshoptFilter::quaternion;
    if (name == "EXPONENTIAL") return MeshoptFilter::exponential;
    return std::nullopt;
}

std::optional<std::string> decode_meshopt(std::string_view encoded, size_t count, size_t stride, MeshoptMode mode,
                                          MeshoptFilter filter, std::string& error) {
    if (const char* why = unfit(count, stride, mode, filter)) {
        error = why;
        return std::nullopt;
    }
    // The decoders write count × stride bytes, which the caller checks against the view's
    // byteLength: bounded by the document's own numbers.
    if (count > SIZE_MAX / stride) {
        error = "count × byteStride overflows";
        return std::nullopt;
    }
    std::string out(count * stride, '\0');
    const auto* in = reinterpret_cast<const unsigned char*>(encoded.data());
    int status = 0;
    switch (mode) {
        case MeshoptMode::attributes:
            status = meshopt_decodeVertexBuffer(out.data(), count, stride, in, encoded.size());
            break;
        case MeshoptMode::triangles:
            status = meshopt_decodeIndexBuffer(out.data(), count, stride, in, encoded.size());
            break;
        case MeshoptMode::indices:
            status = meshopt_decodeIndexSequence(out.data(), count, stride, in, encoded.size());
            break;
    }
    if (status != 0) {
        error = "the meshopt stream is corrupt, truncated, or of a codec version this decoder does not know";
        return std::nullopt;
    }
    switch (filter) {
        case MeshoptFilter::none: break;
        case MeshoptFilter::octahedral: meshopt_decodeFilterOct(out.data(), count, stride); break;
        case MeshoptFilter::quaternion: meshopt_decodeFilterQuat(out.data(), count, stride); break;
        case MeshoptFilter::exponential: meshopt_decodeFilterExp(out.data(), count, stride); break;
    }
    return out;
}

}  // namespace shrt
