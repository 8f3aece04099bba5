// Fuzz target: the GLB container and glTF JSON loader, then every accessor of the loaded
// document through read_accessor (sparse included), and every animation channel's keys. All in memory; URIs to files cannot be
// followed (fuzz_support.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "gltf/accessor.hpp"
#include "gltf/animation_channels.hpp"
#include "gltf/document.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace shrt;
    std::string error;
    std::optional<Document> doc =
        load_document_from(memory_source(fuzz::bytes_of(data, size)), "fuzz", fuzz::kNoSuchDir, LoadOptions{}, error);
    if (!doc) {
        if (error.empty()) fuzz::invariant_failed("a refused document without an error");
        return 0;
    }
    auto accessors = doc->json.find("accessors");
    if (accessors == doc->json.end() || !accessors->is_array()) return 0;
    BufferCache buffers(*doc);
    std::vector<std::string> errors;
    auto nodes = doc->json.find("nodes");
    const size_t node_count = nodes != doc->json.end() && nodes->is_array() ? nodes->size() : 0;
    for (const AnimationChannel& c : animation_channels(doc->json, node_count, errors)) {
        std::string why;
        std::optional<AnimationKeys> keys = read_animation_keys(*doc, buffers, c, why);
        if (keys && keys->values.size() != keys->times.size() * (c.cubic() ? 3u : 1u) * static_cast<size_t>(keys->width))
            fuzz::invariant_failed("animation values do not match keys x width");
        if (!keys && why.empty()) fuzz::invariant_failed("refused animation keys without an error");
    }
    for (size_t i = 0; i < accessors->size(); ++i) {
        std::string why;
        std::optional<AccessorData> a = read_accessor(*doc, buffers, i, why);
        if (a && a->values.size() != a->count * static_cast<size_t>(a->components))
            fuzz::invariant_failed("accessor values do not match count x components");
        if (!a && why.empty()) fuzz::invariant_failed("a refused accessor without an error");
    }
    return 0;
}
