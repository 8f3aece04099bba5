#include "gltf/repack_buffers.hpp"

#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>
#include <vector>

#include "gltf/compressed_data.hpp"
#include "gltf/resources.hpp"
#include "gltf/uri.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// Looked up once, by a key compared by length first: a bake adds 50,000 views one by one.
json& array_member(json& doc, std::string_view key) {
    json& member = doc[key];
    if (!member.is_array()) member = json::array();
    return member;
}

}  // namespace

NewBufferViews::NewBufferViews(Document& doc) : doc_(doc), buffer_(array_member(doc.json, "buffers").size()) {}

size_t NewBufferViews::add(std::string bytes, int target, uint64_t stride) {
    auto owned = std::make_shared<const std::string>(std::move(bytes));
    const std::string_view view(*owned);  // before `owned` is moved into an argument
    return add(view, std::move(owned), target, stride);
}

size_t NewBufferViews::add(std::shared_ptr<const char[]> bytes, size_t size, int target, uint64_t stride) {
    const std::string_view view(bytes.get(), size);
    return add(view, std::move(bytes), target, stride);
}

size_t NewBufferViews::add(std::shared_ptr<LateBytes> bytes, int target, uint64_t stride) {
    const size_t view = add_view(bytes->size(), target, stride);
    bytes_.append(std::move(bytes));
    return view;
}

size_t NewBufferViews::add(std::string_view bytes, std::shared_ptr<const void> owner, int target, uint64_t stride) {
    if (bytes.size() < kCopiedBelow) return add_copied(bytes, target, stride);
    const size_t view = add_view(bytes.size(), target, stride);
    bytes_.append(bytes, std::move(owner));
    return view;
}

size_t NewBufferViews::add_copied(std::string_view bytes, int target, uint64_t stride) {
    const size_t pad = static_cast<size_t>((4 - bytes_.size() % 4) % 4);
    if (!block_ || kBlock - block_used_ < pad + bytes.size()) {
        block_ = std::make_shared_for_overwrite<char[]>(kBlock);
        block_used_ = 0;
    }
    // The padding goes into the block too, so that the views stay one piece with it.
    char* at = block_.get() + block_used_;
    std::memset(at, 0, pad);
    if (!bytes.empty()) std::memcpy(at + pad, bytes.data(), bytes.size());
    block_used_ += pad + bytes.size();
    bytes_.append(std::string_view(at, pad), block_);
    const size_t view = add_view(bytes.size(), target, stride);
    bytes_.append(std::string_view(at + pad, bytes.size()), block_);
    return view;
}

size_t NewBufferViews::add_view(uint64_t size, int target, uint64_t stride) {
    bytes_.pad_to(4);
    // Appended to the members directly: an initializer list, or operator[] (which looks
    // each key up first), costs more than the rest of the call.
    json view = json::object();
    auto& members = view.get_ref<json::object_t&>();
    members.reserve(5);
    members.emplace_back("buffer", static_cast<uint64_t>(buffer_));
    members.emplace_back("byteOffset", bytes_.size());
    members.emplace_back("byteLength", size);
    if (stride) members.emplace_back("byteStride", stride);
    members.emplace_back("target", static_cast<uint64_t>(target));
    json& views = array_member(doc_.json, "bufferViews");
    views.push_back(std::move(view));
    return views.size() - 1;
}

void NewBufferViews::finish() {
    if (empty()) return;
    array_member(doc_.json, "buffers").push_back({{"byteLength", bytes_.size()}});
    doc_.held_buffers[buffer_] = std::move(bytes_);
    bytes_ = HeldBuffer();
}

bool repacks_as_data_uri(const Document& doc) {
    auto buffers = doc.json.find("buffers");
    if (buffers == doc.json.end() || !buffers->is_array() || buffers->empty()) return false;
    bool any_data = false;
    for (size_t i = 0; i < buffers->size(); ++i) {
        const json& b = (*buffers)[i];
        bool data = b.is_object() && b.contains("uri") && b["uri"].is_string() &&
                    is_data_uri(b["uri"].get_ref<const std::string&>());
        // Buffers added by the operation itself, and those without data (which stay as
        // they are), do not decide how the output stores data.
        if (!data && !doc.held_buffers.count(i) && !buffer_has_no_data(doc, i)) return false;
        any_data = any_data || data;
    }
    return any_data || !doc.held_buffers.empty();
}

namespace {

// Copies the bytes `ref` names (a bufferView, or the compressed data its
// EXT_meshopt_compression names) into `packed`, and points it there. A reference to a
// buffer without data is renumbered (`packed_index`) and nothing read. `where` names it
// in a message only.
template <class Where>
bool pack_reference(json& ref, const std::vector<size_t>& packed_index, BufferCache& cache, HeldBuffer& packed,
                    Where&& where, std::string& error) {
    if (!ref.is_object()) {
        error = where() + ": needs a buffer index and a byteLength";
        return false;
    }
    const auto end = ref.end(), buffer = ref.find(std::string_view("buffer")),
               byte_length = ref.find(std::string_view("byteLength"));
    if (buffer == end || !buffer->is_number_unsigned() || buffer->get<uint64_t>() >= packed_index.size() ||
        byte_length == end || !byte_length->is_number_unsigned()) {
        error = where() + ": needs a buffer index and a byteLength";
        return false;
    }
    const size_t b = buffer->get<size_t>();
    if (packed_index[b] == SIZE_MAX) {  // a compressed stream said to lie in a buffer without data
        error = where() + ".buffer: buffer " + std::to_string(b) + " has no data";
        return false;
    }
    if (packed_index[b] != 0) {
        *buffer = uint64_t{packed_index[b]};
        return true;
    }
    const std::optional<uint64_t> size = cache.size(b, error);
    if (!size) return false;
    const auto byte_offset = ref.find(std::string_view("byteOffset"));
    if (byte_offset != end && !byte_offset->is_number_unsigned()) {
        error = where() + ".byteOffset: not a non-negative integer";
        return false;
    }
    const uint64_t offset = byte_offset == end ? 0 : byte_offset->get<uint64_t>();
    const uint64_t length = byte_length->get<uint64_t>();
    if (offset > *size || length > *size - offset) {
        error = where() + ": bytes " + std::to_string(offset) + " + " + std::to_string(length) + " exceed buffer " +
                std::to_string(b) + " (" + std::to_string(*size) + " bytes)";
        return false;
    }
    packed.pad_to(4);
    *buffer = uint64_t{0};
    if (byte_offset != end)
        *byte_offset = packed.size();
    else if (packed.size())
        ref["byteOffset"] = packed.size();
    return cache.share(b, offset, length, packed, error);
}

constexpr size_t kDropped = SIZE_MAX;

// packed_buffer_indices, but a buffer without data that no bufferView names any more (a
// meshopt fallback whose views an operation replaced) is dropped: kDropped.
std::vector<size_t> kept_buffer_indices(const Document& doc) {
    std::vector<size_t> index = packed_buffer_indices(doc);
    std::vector<bool> named(index.size(), false);
    if (auto views = doc.json.find("bufferViews"); views != doc.json.end() && views->is_array())
        for (const json& view : *views) {
            auto buffer = view.is_object() ? view.find("buffer") : view.end();
            if (buffer != view.end() && buffer->is_number_unsigned() && buffer->get<uint64_t>() < named.size())
                named[buffer->get<size_t>()] = true;
        }
    size_t kept = 0;
    for (size_t i = 0; i < index.size(); ++i)
        if (index[i] != 0) index[i] = named[i] ? ++kept : kDropped;
    return index;
}

}  // namespace

bool repack_buffers(Document& doc, BufferCache& cache, std::string& error) {
    const bool all_data_uris = repacks_as_data_uri(doc);
    const std::vector<size_t> packed_index = kept_buffer_indices(doc);
    json& buffers = array_member(doc.json, "buffers");
    HeldBuffer packed;
    if (doc.json.contains("bufferViews") && doc.json["bufferViews"].is_array()) {
        size_t k = 0;
        // Each member looked up once, and the view named only in a message: for 50,000
        // views, a dozen lookups and a name each were most of the repack.
        for (json& view : doc.json["bufferViews"]) {
            auto where = [k] { return "bufferViews[" + std::to_string(k) + "]"; };
            ++k;
            if (!pack_reference(view, packed_index, cache, packed, where, error)) return false;
            // Compressed data lies elsewhere than the view (which may be of a buffer without
            // data, its fallback): it is packed too.
            json* meshopt = meshopt_extension(view);
            if (!meshopt) continue;
            auto ext_where = [&where] { return where() + ".extensions.EXT_meshopt_compression"; };
            if (!pack_reference(*meshopt, packed_index, cache, packed, ext_where, error)) return false;
        }
    }
    // The packed buffer keeps the members of the first buffer it packs; those without data
    // that views still name follow it as they were.
    json first = json::object(), kept = json::array();
    for (size_t i = 0; i < buffers.size(); ++i) {
        if (packed_index[i] == kDropped) continue;
        if (packed_index[i] != 0)
            kept.push_back(buffers[i]);
        else if (first.empty() && buffers[i].is_object())
            first = buffers[i];
    }
    first.erase("uri");
    doc.held_buffers.clear();
    if (packed.size() == 0 && kept.empty()) {
        doc.json.erase("buffers");
        return true;
    }
    // Buffer 0 stays before the buffers without data: with at least one byte (as every
    // buffer has), since a GLB's buffer 0 without a uri is its BIN chunk.
    if (packed.size() == 0) packed.append(std::string(4, '\0'));
    first["byteLength"] = packed.size();
    if (all_data_uris) {
        json out = json::object();
        out["uri"] = "data:application/octet-stream;base64," + encode_base64(packed.bytes());
        for (auto it = first.begin(); it != first.end(); ++it) out[it.key()] = it.value();
        buffers = json::array({out});
    } else {
        buffers = json::array({first});
        doc.held_buffers[0] = std::move(packed);
    }
    for (json& buffer : kept) buffers.push_back(std::move(buffer));
    return true;
}

}  // namespace shrt
