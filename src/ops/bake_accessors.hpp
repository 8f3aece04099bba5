// The Baker: the new accessors of a bake, planned primitive by primitive for each
// transform, made on worker threads, then written into the document in plan order. Its
// members are defined by job: planning in bake_primitive_plan.cpp, vertex attributes in
// bake_attributes.cpp, index lists in bake_indices.cpp, data made later in
// bake_later.cpp, making and writing in bake_accessors.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <memory>
#include <memory_resource>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/accessor.hpp"
#include "gltf/document.hpp"
#include "gltf/node_table.hpp"
#include "gltf/repack_buffers.hpp"
#include "math/types.hpp"
#include "math/vertex_transform.hpp"
#include "ops/bake_later.hpp"
#include "ops/bake_planned_accessor.hpp"
#include "ops/bake_transforms.hpp"

namespace shrt::bake {

// A transform as a map key: its 16 elements, -0 made +0 so that the key agrees with ==
// (the plan refuses non-finite transforms, so NaN never reaches here). Grouping users by
// key keeps a 100,000-node file linear where comparing each with each is not.
using MatrixKey = std::array<double, 16>;
// Hashed rather than ordered: 48,712 distinct transforms in a tree of 16-double keys
// cost a cache miss a level.
struct MatrixKeyHash {
    size_t operator()(const MatrixKey& k) const {
        uint64_t h = 14695981039346656037ull;  // FNV-1a over the elements' bits
        for (double d : k) {
            uint64_t bits;
            std::memcpy(&bits, &d, sizeof bits);
            h = (h ^ bits) * 1099511628211ull;
        }
        return static_cast<size_t>(h ^ (h >> 29));
    }
};

class Baker {
public:
    using json = nlohmann::ordered_json;

    Baker(Document& doc, const NodeTable& table, BakeResult& result, const BakeOptions& options)
        : doc_(doc),
          table_(table),
          r_(result),
          buffers_(doc),
          views_(doc),
          whole_attributes_(options.whole_accessors),
          make_later_(options.make_later) {}

    // Walks every primitive of meshes[mesh] (a copy of meshes[original] or that mesh
    // itself) for transform group `group`, pointing it at the accessors it will have;
    // messages name the input's mesh and a node that draws it.
    bool plan_mesh(size_t mesh, size_t original, size_t user, size_t group);

    // Makes every planned accessor on up to `jobs` threads, then writes them into the
    // document in plan order. The workers read the document while they run, so nothing
    // is written into it until all have finished (their bytes are moved into the views,
    // not copied, so holding them costs nothing more). Small ones go in batches: a
    // 100,000-node file of one-triangle meshes would otherwise spend its time handing
    // single triangles between threads.
    //
    // Large float data without min/max (normals, tangents) and reversed triangle lists
    // can instead be made later (BakeOptions::make_later): their accessors and views are
    // known before they are made, so they are made on threads of their own while the
    // output is written, from take_later().
    bool make_all(unsigned jobs);

    // What only planning and making read, given back before the accessors are written
    // (the data made later holds copies of what it needs). The maps are emptied before
    // their arena is released, so that none points into it.
    void forget_plan();

    std::shared_ptr<BakeLater> take_later() { return std::move(later_); }

    // Elements `m` is made of, an estimate of its work: its source accessor is checked
    // only when it is read.
    size_t work_of(const Made& m) const;

    // An accessor's count as it says it, 0 if it says none: read_accessor checks it later.
    static size_t declared_count(const json& accessor);

    // Room for `n` transform groups, made before they are looked up: growing a hash map of
    // 48,712 matrices rehashed it a dozen times over, a cache miss an entry each time.
    void expect_groups(size_t n) {
        groups_.reserve(n);
        transforms_.reserve(n);
    }

    size_t group_of(const mat4& m);

    void finish() { views_.finish(); }
    BufferCache& buffers() { return buffers_; }
    // The input's primitives (mesh, primitive) whose baked data came from compressed data.
    const std::set<std::pair<size_t, size_t>>& decompressed() const { return decompressed_; }

private:
    bool fail(const std::string& message) {
        r_.errors.push_back(message);
        return false;
    }

    // Planning (bake_primitive_plan.cpp).
    std::optional<size_t> index_member(const json& obj, const std::string& key, const Where& where);
    bool plan_primitive(json& prim, size_t group, const Where& where);
    bool make_plain(json& prim, json& attributes, std::optional<size_t> indices_before, const Where& where);
    size_t copied_indices(size_t source, const json& prim, const Where& where);
    size_t reserve_accessor(const json& like);
    size_t transformed(size_t source, Role role, int64_t base, size_t group, const Where& where);
    void locate(size_t index);
    bool reverse_faces(json& prim, std::optional<size_t> position, const Where& where);

    // Making, on a worker: reads only the document's input accessors and buffers, writes
    // only `m` (bake_accessors.cpp, bake_attributes.cpp, bake_indices.cpp).
    void make(Made& m);
    std::optional<AccessorData> read(size_t index, Made& m) { return read_accessor(doc_, buffers_, index, m.error); }
    bool float_layouts(const Made& m, const AccessorLayout*& layout, const AccessorLayout*& base) const;
    bool make_float_attribute(Made& m);
    bool wants_bounds(const Made& m) const;
    void make_attribute(Made& m);
    void encode(Made& m, const AccessorData& data, bool bounds);
    void make_indices(Made& m);

    // Data made later (bake_later.cpp).
    std::vector<LaterJob> plan_later();
    std::optional<LaterJob> later_list(const Made& m);
    void start_later(std::vector<LaterJob> jobs, unsigned threads);
    void write_later(const Made& m, size_t k);

    // Writing, back on the calling thread (bake_accessors.cpp).
    static void set_index_members(json& a, size_t view, int type, size_t count);
    void write(Made& m);

    Document& doc_;
    const NodeTable& table_;  // for the names in messages
    BakeResult& r_;
    BufferCache buffers_;
    NewBufferViews views_;
    const bool whole_attributes_;
    const bool make_later_;
    std::shared_ptr<BufferCache> later_buffers_;  // the input's, for data made later
    std::shared_ptr<const std::vector<LaterJob>> later_jobs_;  // shared with the threads making them
    std::shared_ptr<BakeLater> later_;
    // The maps below hold an entry or two for each of up to 100,000 transforms: taken from
    // one arena, they are given back at once rather than node by node (freeing them one
    // by one was 2% of a 100,000-node bake).
    std::pmr::monotonic_buffer_resource arena_;
    std::pmr::unordered_map<MatrixKey, size_t, MatrixKeyHash> groups_{&arena_};  // transform → its group
    std::vector<VertexTransform> transforms_;
    // A deque: 300,000 planned accessors of a few hundred bytes each are never moved as
    // it grows, nor held twice while it does.
    std::deque<Made> made_;
    // (source or count, role or mode, base, group) → the accessor planned for it.
    using PlannedKey = std::tuple<size_t, int, int64_t, size_t>;
    std::pmr::map<PlannedKey, size_t> planned_{&arena_}, planned_indices_{&arena_};
    std::pmr::map<size_t, std::optional<AccessorLayout>> layouts_{&arena_};  // read by the workers, filled before
    std::set<std::pair<size_t, size_t>> decompressed_;
};

}  // namespace shrt::bake
