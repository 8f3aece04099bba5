#include "gltf/accessor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "codec/draco_mesh.hpp"
#include "gltf/resources.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// doc[key] without copying it (json::value() would, on every accessor read): an empty
// array when absent.
const json& member_array(const json& doc, const char* key) {
    static const json empty = json::array();
    auto it = doc.find(key);
    return it == doc.end() ? empty : *it;
}

// A JSON path for messages ("accessors[3]", "bufferViews[1]", "accessors[3].sparse"),
// spelled out only when a message is written: a bake checks tens of thousands of
// accessors that are fine.
class Where {
public:
    Where(const char* array, uint64_t index) : array_(array), index_(index) {}
    Where(std::string text) : text_(std::move(text)) {}  // NOLINT: a path spelled out
    std::string text() const { return array_ ? std::string(array_) + "[" + std::to_string(index_) + "]" : text_; }

private:
    const char* array_ = nullptr;
    uint64_t index_ = 0;
    std::string text_;
};

// Reads a non-negative integer member; `fallback` when absent.
bool member_uint(const json& obj, const char* key, uint64_t fallback, uint64_t& out, const Where& where,
                 std::string& error) {
    auto it = obj.find(key);
    if (it == obj.end()) {
        out = fallback;
        return true;
    }
    if (!it->is_number_unsigned()) {
        error = where.text() + "." + key + ": not a non-negative integer";
        return false;
    }
    out = it->get<uint64_t>();
    return true;
}

// One component as a double (§3.11 for normalized integers: max(c / (2^(n-1) - 1), -1);
// there is no normalized 32-bit integer).
template <typename T>
double decode(const unsigned char* p, bool normalized) {
    T v;
    std::memcpy(&v, p, sizeof v);
    if constexpr (std::is_floating_point_v<T> || sizeof(T) == 4) {
        return v;
    } else {
        if (!normalized) return v;
        constexpr double scale = static_cast<double>(std::numeric_limits<T>::max());
        return std::is_signed_v<T> ? std::max(v / scale, -1.0) : v / scale;
    }
}

// Decodes `count` elements `stride` bytes apart into rows of `out` (the switch on the
// component type is outside the loop: this is the inner loop of every bake).
// N > 0: that many components, known to the compiler (vertex attributes); 0: `components`.
// `first`: where in each row of `out` the components go (a matrix column's place).
template <typename T, int N>
void decode_elements(const unsigned char* base, uint64_t count, uint64_t stride, int components, bool normalized,
                     std::vector<double>& out, size_t out_stride, size_t first, const std::vector<uint64_t>* targets) {
    const int n = N > 0 ? N : components;
    for (uint64_t i = 0; i < count; ++i) {
        const unsigned char* p = base + i * stride;
        double* row = out.data() + static_cast<size_t>(targets ? (*targets)[i] : i) * out_stride + first;
        for (int c = 0; c < n; ++c) row[c] = decode<T>(p + c * sizeof(T), normalized);
    }
}

template <typename T>
void decode_elements(const unsigned char* base, uint64_t count, uint64_t stride, int components, bool normalized,
                     std::vector<double>& out, size_t out_stride, size_t first, const std::vector<uint64_t>* targets) {
    switch (components) {
        case 1: return decode_elements<T, 1>(base, count, stride, 1, normalized, out, out_stride, first, targets);
        case 2: return decode_elements<T, 2>(base, count, stride, 2, normalized, out, out_stride, first, targets);
        case 3: return decode_elements<T, 3>(base, count, stride, 3, normalized, out, out_stride, first, targets);
        case 4: return decode_elements<T, 4>(base, count, stride, 4, normalized, out, out_stride, first, targets);
        default: return decode_elements<T, 0>(base, count, stride, components, normalized, out, out_stride, first, targets);
    }
}

// glTF 2.0 §3.6.2.4: each column of a matrix element starts on a 4-byte boundary, which
// pads the columns of MAT2 with 1-byte components and of MAT3 with 1- or 2-byte ones.
// The bytes from one column to the next; 0 when the columns are packed.
uint64_t padded_column_bytes(int matrix_rows, int component_type) {
    const auto packed = static_cast<uint64_t>(matrix_rows * component_size(component_type));
    return packed % 4 == 0 ? 0 : (packed + 3) / 4 * 4;
}

// The bytes of one element, its matrix columns padded.
uint64_t element_bytes(int components, int matrix_rows, int component_type) {
    if (const uint64_t column = padded_column_bytes(matrix_rows, component_type))
        return column * static_cast<uint64_t>(components / matrix_rows);
    return static_cast<uint64_t>(component_size(component_type)) * static_cast<uint64_t>(components);
}

// Where bufferView `view` lies, checked against its buffer's size; or, for a compressed
// view, its bytes decoded.
struct ViewExtent {
    size_t buffer = 0;
    uint64_t offset = 0, length = 0, stride = 0;
    std::shared_ptr<const std::string> decoded;
};

bool view_extent(const Document& doc, BufferCache& buffers, uint64_t view, ViewExtent& out, const Where& where,
                 std::string& error) {
    const json& views = member_array(doc.json, "bufferViews");
    if (!views.is_array() || view >= views.size() || !views[view].is_object()) {
        error = where.text() + ": bufferView " + std::to_string(view) + " does not exist";
        return false;
    }
    const json& v = views[view];
    const Where vwhere("bufferViews", view);
    uint64_t buffer = 0;
    if (!member_uint(v, "buffer", UINT64_MAX, buffer, vwhere, error) ||
        !member_uint(v, "byteOffset", 0, out.offset, vwhere, error) ||
        !member_uint(v, "byteLength", UINT64_MAX, out.length, vwhere, error) ||
        !member_uint(v, "byteStride", 0, out.stride, vwhere, error))
        return false;
    if (buffer == UINT64_MAX || out.length == UINT64_MAX) {
        error = vwhere.text() + ": buffer and byteLength are required";
        return false;
    }
    auto list = doc.json.find("buffers");
    const size_t buffer_count = list != doc.json.end() && list->is_array() ? list->size() : 0;
    if (buffer >= buffer_count) {
        error = vwhere.text() + ".buffer: " + std::to_string(buffer) + " is not a buffer index (the document has " +
                std::to_string(buffer_count) + ")";
        return false;
    }
    out.buffer = static_cast<size_t>(buffer);
    // A compressed view's own buffer may be a fallback without data: its bytes are the
    // stream's, decoded.
    if (const json* extension = meshopt_extension(v)) {
        const std::string ewhere = vwhere.text() + ".extensions.EXT_meshopt_compression";
        const std::optional<MeshoptView> stream = read_meshopt_view(v, *extension, ewhere, error);
        if (!stream) return false;
        if (stream->buffer >= buffer_count) {
            error = ewhere + ".buffer: " + std::to_string(stream->buffer) + " is not a buffer index";
            return false;
        }
        out.decoded = buffers.meshopt_view(static_cast<size_t>(view), *stream, error);
        if (!out.decoded) return false;
        out.offset = 0;
        return true;
    }
    const std::optional<uint64_t> size = buffers.size(out.buffer, error);
    if (!size) return false;
    if (out.offset > *size || out.length > *size - out.offset) {
        error = vwhere.text() + ": bytes " + std::to_string(out.offset) + " + " + std::to_string(out.length) +
                " exceed buffer " + std::to_string(buffer) + " (" + std::to_string(*size) + " bytes)";
        return false;
    }
    return true;
}

// "count 4 × stride 12", after "byteOffset 8 + " when there is an offset.
std::string extent_text(uint64_t offset, uint64_t count, uint64_t stride) {
    std::string text = offset ? "byteOffset " + std::to_string(offset) + " + " : std::string();
    return text + "count " + std::to_string(count) + " × stride " + std::to_string(stride);
}

// Where `count` elements of `element` bytes lie in bufferView `view` from `offset`:
// checked, overflow-safe, to fit in it, with the stride they are read at.
bool element_extent(const Document& doc, BufferCache& buffers, uint64_t view, uint64_t offset, uint64_t count,
                    uint64_t element, ViewExtent& extent, const Where& where, std::string& error) {
    if (!view_extent(doc, buffers, view, extent, where, error)) return false;
    if (extent.stride == 0) extent.stride = element;
    const uint64_t length = extent.length;
    // offset + (count − 1) × stride + element <= length.
    if (count > 0 && (offset > length || element > length - offset ||
                      (count - 1) > (length - offset - element) / extent.stride)) {
        error = where.text() + ": " + extent_text(offset, count, extent.stride) + " exceeds bufferView " +
                std::to_string(view) + " (" + std::to_string(length) + " bytes)";
        return false;
    }
    return true;
}

// Reads `count` elements of `components` × `type` (matrices of `matrix_rows` rows, or 0) at
// `offset` of a view whose extent element_extent checked.
bool read_elements(BufferCache& buffers, const ViewExtent& extent, uint64_t offset, uint64_t count, int components,
                   int matrix_rows, int type, bool normalized, std::vector<double>& out, size_t out_stride,
                   const std::vector<uint64_t>* targets, std::string& error) {
    if (count == 0) return true;
    const uint64_t element = element_bytes(components, matrix_rows, type);
    const uint64_t stride = extent.stride;
    std::string scratch;
    const uint64_t length = (count - 1) * stride + element;
    const std::optional<std::string_view> bytes =
        extent.decoded ? std::string_view(*extent.decoded).substr(extent.offset + offset, length)
                       : buffers.range(extent.buffer, extent.offset + offset, length, scratch, error);
    if (!bytes) return false;
    const auto* base = reinterpret_cast<const unsigned char*>(bytes->data());
    const uint64_t column = padded_column_bytes(matrix_rows, type);
    auto decode_all = [&](auto zero) {
        if (column == 0)
            return decode_elements<decltype(zero)>(base, count, stride, components, normalized, out, out_stride, 0, targets);
        for (int c = 0; c < components / matrix_rows; ++c)
            decode_elements<decltype(zero)>(base + c * column, count, stride, matrix_rows, normalized, out, out_stride,
                                            static_cast<size_t>(c * matrix_rows), targets);
    };
    switch (type) {
        case 5120: decode_all(int8_t{}); break;
        case 5121: decode_all(uint8_t{}); break;
        case 5122: decode_all(int16_t{}); break;
        case 5123: decode_all(uint16_t{}); break;
        case 5125: decode_all(uint32_t{}); break;
        default: decode_all(float{}); break;
    }
    return true;
}

constexpr uint64_t kViewAtLeast = 1 << 20;

}  // namespace

const BufferCache::Entry* BufferCache::entry(size_t index, std::string& error) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (index >= entries_.size()) entries_.resize(index + 1);
    if (!entries_[index]) entries_[index] = std::make_unique<Entry>();
    Entry& e = *entries_[index];
    if (!e.located) {
        std::optional<BufferLocation> at = locate_buffer(doc_, index, error);
        if (!at) return nullptr;
        e.file = std::move(at->file);
        e.offset = at->offset;
        e.length = at->length;
        if (!e.file) e.bytes = std::make_shared<const std::string>(std::move(at->bytes));
        e.located = true;
    }
    return &e;
}

std::optional<uint64_t> BufferCache::size(size_t index, std::string& error) {
    // Bytes an operation holds are used where they are; checked like any other buffer.
    if (held_ == Held::used && doc_.held_buffers.count(index)) {
        const HeldBuffer* held = held_buffer(doc_, index, error);
        if (!held) return std::nullopt;
        return held->size();
    }
    const Entry* e = entry(index, error);
    if (!e) return std::nullopt;
    return e->length;
}

std::optional<std::string_view> BufferCache::range(size_t index, uint64_t offset, uint64_t length,
                                                   std::string& scratch, std::string& error) {
    if (held_ == Held::used)
        if (auto held = doc_.held_buffers.find(index); held != doc_.held_buffers.end())
            return held_bytes(held->second, offset, length);
    const Entry* e = entry(index, error);
    if (!e) return std::nullopt;
    if (e->bytes) return std::string_view(*e->bytes).substr(offset, length);
    // A large range is used where a mapped file has it; a small one (a bake reads a few
    // thousand elements at a time) is copied into `scratch`, which stays in cache, so
    // that the mapped pages are not all touched: they would count as this process's
    // memory (a 1,000,000-vertex bake: 116 MiB peak instead of 81, in the same time).
    // A small buffer is used where it is mapped whatever the range: touching all of it
    // costs less than a megabyte, while a read a range costs a system call (300,000 of
    // them for 100,000 nodes drawing 16 shared meshes, a tenth of the bake).
    if (length >= kViewAtLeast || e->length < kViewAtLeast)
        if (auto mapped = e->file->view(e->offset + offset, length)) return mapped;
    if (!e->file->read(e->offset + offset, length, scratch, error)) {
        error = "buffers[" + std::to_string(index) + "]: " + error;
        return std::nullopt;
    }
    return std::string_view(scratch);
}

std::string_view BufferCache::held_bytes(const HeldBuffer& held, uint64_t offset, uint64_t length) {
    std::lock_guard<std::mutex> lock(mutex_);  // bytes() joins the pieces the first time
    return held.bytes().substr(offset, length);
}

std::shared_ptr<const std::string> BufferCache::meshopt_view(size_t view, const MeshoptView& stream,
                                                         std::string& error) {
    std::lock_guard<std::recursive_mutex> lock(decoded_mutex_);
    auto& decoded = meshopt_views_[view];
    if (decoded) return decoded;
    const std::string where = "bufferViews[" + std::to_string(view) + "].extensions.EXT_meshopt_compression";
    const std::optional<uint64_t> size = this->size(stream.buffer, error);
    if (!size) return nullptr;
    if (stream.offset > *size || stream.length > *size - stream.offset) {
        error = where + ": bytes " + std::to_string(stream.offset) + " + " + std::to_string(stream.length) +
                " exceed buffer " + std::to_string(stream.buffer) + " (" + std::to_string(*size) + " bytes)";
        return nullptr;
    }
    // Refused before allocating: the codecs make at most 64 bytes of one (a block of
    // constant vertex bytes costs 2 bits for 16; a triangle half a byte for 12), so more
    // than that is a corrupt stream's count, not data.
    if (stream.count * stream.stride > 64 * stream.length + (64 << 10)) {
        error = where + ": count " + std::to_string(stream.count) + " × byteStride " + std::to_string(stream.stride) +
                " is more than a meshopt stream of " + std::to_string(stream.length) + " bytes decodes to";
        return nullptr;
    }
    std::string scratch;
    const std::optional<std::string_view> encoded = range(stream.buffer, stream.offset, stream.length, scratch, error);
    if (!encoded) return nullptr;
    std::optional<std::string> bytes = decode_meshopt(*encoded, static_cast<size_t>(stream.count),
                                                      static_cast<size_t>(stream.stride), stream.mode, stream.filter, error);
    if (!bytes) {
        error = where + ": " + error;
        return nullptr;
    }
    decoded = std::make_shared<const std::string>(std::move(*bytes));
    return decoded;
}

bool BufferCache::share(size_t index, uint64_t offset, uint64_t length, HeldBuffer& out, std::string& error) {
    if (held_ == Held::used)
        if (auto held = doc_.held_buffers.find(index); held != doc_.held_buffers.end()) {
            out.append(held->second, offset, length);
            return true;
        }
    const Entry* e = entry(index, error);
    if (!e) return false;
    if (e->bytes) {
        out.append(std::string_view(*e->bytes).substr(offset, length), e->bytes);
        return true;
    }
    if (auto mapped = e->file->view(e->offset + offset, length)) {
        out.append(*mapped, e->file, e->file->file_range(e->offset + offset, length));
        return true;
    }
    std::string bytes;
    if (!range(index, offset, length, bytes, error)) return false;
    out.append(std::move(bytes));
    return true;
}

int component_count(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

int matrix_rows(const std::string& type) {
    if (type == "MAT2") return 2;
    if (type == "MAT3") return 3;
    if (type == "MAT4") return 4;
    return 0;
}

int component_size(int component_type) {
    switch (component_type) {
        case 5120:
        case 5121: return 1;
        case 5122:
        case 5123: return 2;
        case 5125:
        case 5126: return 4;
        default: return 0;
    }
}

namespace {

// accessors[index], or null when there is no such object.
const json* accessor_at(const Document& doc, size_t index) {
    const json& list = member_array(doc.json, "accessors");
    return list.is_array() && index < list.size() && list[index].is_object() ? &list[index] : nullptr;
}

// An accessor's members checked and its elements located.
bool locate_accessor(const Document& doc, BufferCache& buffers, size_t index, AccessorLayout& out,
                     std::string& error) {
    const Where where("accessors", index);
    const json* accessor = accessor_at(doc, index);
    if (!accessor) {
        error = where.text() + ": does not exist";
        return false;
    }
    const json& a = *accessor;
    uint64_t count = 0, type = 0, offset = 0, view = UINT64_MAX;
    if (!member_uint(a, "count", UINT64_MAX, count, where, error) ||
        !member_uint(a, "componentType", 0, type, where, error) ||
        !member_uint(a, "byteOffset", 0, offset, where, error) || !member_uint(a, "bufferView", UINT64_MAX, view, where, error))
        return false;
    const bool typed = a.contains("type") && a["type"].is_string();
    out.components = typed ? component_count(a["type"].get_ref<const std::string&>()) : 0;
    out.matrix_rows = typed ? matrix_rows(a["type"].get_ref<const std::string&>()) : 0;
    out.component_type = static_cast<int>(std::min<uint64_t>(type, 1 << 20));
    if (count == UINT64_MAX || out.components == 0 || component_size(out.component_type) == 0) {
        error = where.text() + ": count, a known type and a known componentType are required";
        return false;
    }
    if (auto n = a.find("normalized"); n != a.end() && !n->is_boolean()) {
        error = where.text() + ".normalized: not a boolean";
        return false;
    }
    out.normalized = a.value("normalized", false);
    out.sparse = a.contains("sparse");
    out.has_view = view != UINT64_MAX;
    const uint64_t element = element_bytes(out.components, out.matrix_rows, out.component_type);
    // Without a view: a Draco primitive's values, or zeros (glTF 2.0 §3.6.2.3), sparse or not.
    if (!out.has_view) {
        std::string why;
        out.decoded = buffers.draco_accessor(index, out.component_type, out.components, count, why);
        if (!why.empty()) {
            error = why;
            return false;
        }
        if (out.decoded) {  // packed by the decoder, matrices too
            out.has_view = true;
            out.matrix_rows = 0;
            out.count = static_cast<size_t>(count);
            out.offset = 0;
            out.stride = element;
            return true;
        }
    }
    // Refuse before allocating: the data must fit in its view, or (zeros) the count must
    // not exceed what a document of this size could describe.
    if (!out.has_view && count > 64 * doc.source->size() + (1u << 20)) {
        error = where.text() + ": count " + std::to_string(count) + " is implausible for a file of " +
                std::to_string(doc.source->size()) + " bytes";
        return false;
    }
    ViewExtent extent;
    if (out.has_view && !element_extent(doc, buffers, view, offset, count, element, extent, where, error))
        return false;
    out.count = static_cast<size_t>(count);
    out.buffer = extent.buffer;
    out.offset = extent.offset + offset;
    out.stride = extent.stride;
    out.decoded = std::move(extent.decoded);
    return true;
}

ViewExtent extent_of(const AccessorLayout& layout) {
    return {layout.buffer, layout.offset, 0, layout.stride, layout.decoded};
}

}  // namespace

std::optional<AccessorLayout> accessor_layout(const Document& doc, BufferCache& buffers, size_t index,
                                              std::string& error) {
    AccessorLayout layout;
    if (!locate_accessor(doc, buffers, index, layout, error)) return std::nullopt;
    return layout;
}

bool read_accessor_range(BufferCache& buffers, const AccessorLayout& layout, size_t first, size_t n,
                         std::vector<double>& out, std::string& error) {
    out.resize(n * static_cast<size_t>(layout.components));
    if (!layout.has_view) {
        std::fill(out.begin(), out.end(), 0.0);
        return true;
    }
    return read_elements(buffers, extent_of(layout), first * layout.stride, n, layout.components, layout.matrix_rows,
                         layout.component_type, layout.normalized, out, static_cast<size_t>(layout.components),
                         nullptr, error);
}

std::optional<AccessorData> read_accessor(const Document& doc, BufferCache& buffers, size_t index, std::string& error) {
    AccessorLayout layout;
    if (!locate_accessor(doc, buffers, index, layout, error)) return std::nullopt;
    const json& a = *accessor_at(doc, index);
    AccessorData out;
    out.count = layout.count;
    out.components = layout.components;
    out.component_type = layout.component_type;
    out.normalized = layout.normalized;
    const uint64_t count = layout.count;
    const uint64_t element = element_bytes(out.components, layout.matrix_rows, out.component_type);
    if (!read_accessor_range(buffers, layout, 0, layout.count, out.values, error)) return std::nullopt;

    auto sparse = a.find("sparse");
    if (sparse == a.end()) return out;
    const std::string swhere = "accessors[" + std::to_string(index) + "].sparse";
    if (!sparse->is_object() || !sparse->contains("indices") || !sparse->contains("values") ||
        !(*sparse)["indices"].is_object() || !(*sparse)["values"].is_object()) {
        error = swhere + ": indices and values are required";
        return std::nullopt;
    }
    uint64_t scount = 0, itype = 0, iview = 0, ioffset = 0, vview = 0, voffset = 0;
    const json& si = (*sparse)["indices"];
    const json& sv = (*sparse)["values"];
    if (!member_uint(*sparse, "count", UINT64_MAX, scount, swhere, error) ||
        !member_uint(si, "bufferView", UINT64_MAX, iview, swhere + ".indices", error) ||
        !member_uint(si, "componentType", 0, itype, swhere + ".indices", error) ||
        !member_uint(si, "byteOffset", 0, ioffset, swhere + ".indices", error) ||
        !member_uint(sv, "bufferView", UINT64_MAX, vview, swhere + ".values", error) ||
        !member_uint(sv, "byteOffset", 0, voffset, swhere + ".values", error))
        return std::nullopt;
    if (scount == UINT64_MAX) {
        error = swhere + ".count: missing";
        return std::nullopt;
    }
    if (scount > count) {
        error = swhere + ".count: " + std::to_string(scount) + " exceeds the accessor's count " + std::to_string(count);
        return std::nullopt;
    }
    if (itype != 5121 && itype != 5123 && itype != 5125) {
        error = swhere + ".indices.componentType: " + std::to_string(itype) +
                " is not an unsigned integer type (5121, 5123 or 5125)";
        return std::nullopt;
    }
    std::vector<double> raw(static_cast<size_t>(scount));
    ViewExtent iextent;
    if (!element_extent(doc, buffers, iview, ioffset, scount, static_cast<uint64_t>(component_size(static_cast<int>(itype))),
                        iextent, swhere + ".indices", error) ||
        !read_elements(buffers, iextent, ioffset, scount, 1, 0, static_cast<int>(itype), false, raw, 1, nullptr, error))
        return std::nullopt;
    std::vector<uint64_t> targets(raw.size());
    for (size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] >= static_cast<double>(count)) {
            error = swhere + ".indices[" + std::to_string(i) + "]: " + std::to_string(static_cast<uint64_t>(raw[i])) +
                    " is past the accessor's count " + std::to_string(count);
            return std::nullopt;
        }
        targets[i] = static_cast<uint64_t>(raw[i]);
    }
    ViewExtent vextent;
    if (!element_extent(doc, buffers, vview, voffset, scount, element, vextent, swhere + ".values", error) ||
        !read_elements(buffers, vextent, voffset, scount, out.components, layout.matrix_rows, out.component_type,
                       out.normalized,
                       out.values, out.components, &targets, error))
        return std::nullopt;
    return out;
}

std::shared_ptr<const std::string> BufferCache::draco_accessor(size_t index, int component_type, int components,
                                                            uint64_t count, std::string& error) {
    std::lock_guard<std::recursive_mutex> lock(decoded_mutex_);
    if (!draco_sources_) draco_sources_ = draco_sources(doc_.json);
    auto source = draco_sources_->find(index);
    if (source == draco_sources_->end()) return nullptr;
    auto& decoded = draco_accessors_[index];
    if (decoded) return decoded;
    const DracoSource& s = source->second;
    const std::string where = "meshes[" + std::to_string(s.mesh) + "].primitives[" + std::to_string(s.primitive) +
                              "].extensions.KHR_draco_mesh_compression";
    // Each accessor of a primitive decodes the mesh again: a primitive has a handful, and
    // holding the meshes would cost more than that.
    ViewExtent extent;
    if (!view_extent(doc_, *this, s.view, extent, Where(where), error)) return nullptr;
    std::string scratch;
    const std::optional<std::string_view> bytes = range(extent.buffer, extent.offset, extent.length, scratch, error);
    if (!bytes) return nullptr;
    std::optional<DracoMesh> mesh = DracoMesh::decode(*bytes, error);
    if (!mesh) {
        error = where + ": " + error;
        return nullptr;
    }
    const bool indices = s.attribute == kDracoIndices;
    const size_t expected = indices ? mesh->corner_count() : mesh->point_count();
    if (count != expected) {
        error = "accessors[" + std::to_string(index) + "]: count " + std::to_string(count) + ", but the Draco mesh of " +
                where.substr(0, where.find(".extensions")) + " has " + std::to_string(expected) +
                (indices ? " corners" : " points");
        return nullptr;
    }
    std::optional<std::string> values = indices ? mesh->indices(component_type, error)
                                                : mesh->attribute(static_cast<uint32_t>(s.attribute), component_type,
                                                                  components, error);
    if (!values) {
        error = where + ": " + error;
        return nullptr;
    }
    decoded = std::make_shared<const std::string>(std::move(*values));
    return decoded;
}

}  // namespace shrt
