#include "ops/bake_transforms.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <map>
#include <memory_resource>
#include <numeric>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "gltf/accessor.hpp"
#include "gltf/accessor_encode.hpp"
#include "gltf/compressed_data.hpp"
#include "gltf/data_references.hpp"
#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "gltf/repack_buffers.hpp"
#include "math/triangle_winding.hpp"
#include "math/vertex_transform.hpp"
#include "ops/bake_plan.hpp"
#include "ops/made_later.hpp"
#include "parallel/run_in_order.hpp"

namespace shrt {

// Data made later, and what the result was when the bake began to write accessors into
// the document, with its counts where each piece of it was written: what a failure of the
// piece makes of the result.
class BakeLater {
public:
    std::shared_ptr<MadeLater> made;
    BakeResult before;
    struct Mark {
        size_t warnings, promoted;
    };
    std::vector<Mark> marks;  // of each piece
};

namespace {

using json = nlohmann::ordered_json;
// Keys as string_views where a lookup is hot: compared by length first, not measured
// again against every member.
using namespace std::string_view_literals;

// What an accessor holds for a primitive, which decides how it transforms. `copy`: its
// values as they are, for the data of a Draco primitive that becomes plain accessors.
enum class Role { position, normal, tangent, position_delta, normal_delta, tangent_delta, copy };

const char* role_name(Role role) {
    switch (role) {
        case Role::position: return "POSITION";
        case Role::normal: return "NORMAL";
        case Role::tangent: return "TANGENT";
        case Role::position_delta: return "target POSITION";
        case Role::normal_delta: return "target NORMAL";
        case Role::tangent_delta: return "target TANGENT";
        case Role::copy: return "attribute";
    }
    return "";
}

int expected_components(Role role) { return role == Role::tangent ? 4 : 3; }

bool role_of(const std::string& semantic, bool target, Role& role) {
    if (semantic == "POSITION") role = target ? Role::position_delta : Role::position;
    else if (semantic == "NORMAL") role = target ? Role::normal_delta : Role::normal;
    else if (semantic == "TANGENT") role = target ? Role::tangent_delta : Role::tangent;
    else return false;
    return true;
}

std::string accessor_label(size_t index) { return "accessors[" + std::to_string(index) + "]"; }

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
MatrixKey key_of(const mat4& m) {
    MatrixKey k;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) k[static_cast<size_t>(c * 4 + r)] = m[c][r] + 0.0;
    return k;
}

// Where in the input a primitive, or a member of it, is, as messages name it: `node 3
// "Leg": meshes[0].primitives[1]`, then `.attributes.NORMAL`, `.targets[0].POSITION` or
// `.indices`. Kept as indices and written out for a message only: a 100,000-node bake plans
// some 50,000 of them, and made as text up front they cost as much as the plan itself.
struct Where {
    enum class Part : uint8_t { primitive, attribute, target, member };
    const NodeTable* table = nullptr;
    size_t node = 0, mesh = 0, primitive = 0;
    Part part = Part::primitive;
    size_t target = 0;  // for Part::target
    std::string key;    // the attribute or member; empty for a target itself

    static Where of_primitive(const NodeTable& table, size_t node, size_t mesh, size_t primitive) {
        return {&table, node, mesh, primitive, Part::primitive, 0, {}};
    }
    Where attribute(const std::string& k) const { return with(Part::attribute, 0, k); }
    Where in_target(size_t t, const std::string& k = {}) const { return with(Part::target, t, k); }
    Where member(const std::string& k) const { return with(Part::member, 0, k); }

    std::string text() const {
        std::string s = node_label(static_cast<int>(node), table->nodes[node].name, LabelStyle::prose) + ": meshes[" +
                        std::to_string(mesh) + "].primitives[" + std::to_string(primitive) + "]";
        switch (part) {
            case Part::primitive: break;
            case Part::attribute: s += ".attributes." + key; break;
            case Part::target: s += ".targets[" + std::to_string(target) + "]" + (key.empty() ? "" : "." + key); break;
            case Part::member: s += "." + key; break;
        }
        return s;
    }

private:
    Where with(Part p, size_t t, const std::string& k) const {
        Where w = *this;
        w.part = p;
        w.target = t;
        w.key = k;
        return w;
    }
};

// An accessor the bake makes: what it is made from (decided while walking the meshes),
// then its bytes and members (made on a worker thread), written into the document in
// order.
struct Made {
    size_t accessor = 0;  // its index, reserved while walking
    Where where;          // for messages: the attribute, or the primitive whose faces turn
    // Vertex attributes: `source` transformed for `role` under `group`; `base`, for a
    // normal or tangent delta, the accessor of its base values (-1 for none).
    bool indices = false;
    size_t source = 0;
    Role role = Role::position;
    int64_t base = -1;
    size_t group = 0;
    // Reversed faces: of accessor `source` when `indexed`, else of `count` vertices; or,
    // without `reverse`, the indices copied as they are (a Draco primitive's).
    bool indexed = false;
    size_t count = 0;
    int mode = kModeTriangles;
    bool reverse = true;
    // The result.
    std::string error;
    std::vector<std::string> warnings;
    std::string bytes;
    // Or, for float data, bytes made in place: a string would be zeroed before it is
    // written (40 MB written twice in a 1,000,000-vertex bake).
    std::shared_ptr<char[]> floats;
    size_t floats_size = 0;
    bool later = false;  // made while the output is written (Baker::make_all)
    uint64_t stride = 0;
    int type = 5126;
    bool promoted = false;
    size_t elements = 0;
    json min, max;
};

// A float attribute as the ranged path reads it: its layout, that of its base values (a
// normal or tangent delta's; null for none), and how it transforms.
struct FloatSource {
    const AccessorLayout& layout;
    const AccessorLayout* base;
    const VertexTransform& transform;
    Role role;
    size_t accessor;  // named in messages
};

// The same held by value, for data made later: the Baker is gone by then.
struct LaterJob {
    AccessorLayout layout;
    std::optional<AccessorLayout> base;
    VertexTransform transform;
    Role role;
    size_t accessor;
    std::string where;
    // Or a triangle list reversed: `count` indices of `type`, read with `layout` when
    // `indexed`.
    bool indices = false, indexed = false;
    size_t count = 0;
    int type = 5126;
    uint64_t size = 0;  // of the bytes made
};

// Data of this many bytes or more may be made later: below it, handing a piece
// between threads and writing it with a system call of its own cost more than its making.
constexpr uint64_t kLaterAtLeast = 64 << 10;

class Baker {
public:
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
    bool plan_mesh(size_t mesh, size_t original, size_t user, size_t group) {
        json& primitives = doc_.json["meshes"][mesh]["primitives"];
        for (size_t p = 0; p < primitives.size(); ++p)
            if (!plan_primitive(primitives[p], group, Where::of_primitive(table_, user, original, p))) return false;
        return true;
    }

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
    bool make_all(unsigned jobs) {
        std::vector<LaterJob> later = plan_later();
        constexpr size_t kBatchElements = 1 << 15;
        std::vector<size_t> starts;  // of each batch in made_
        size_t elements = kBatchElements;
        for (size_t i = 0; i < made_.size(); ++i) {
            if (elements >= kBatchElements) {
                starts.push_back(i);
                elements = 0;
            }
            elements += 1 + work_of(made_[i]);
        }
        starts.push_back(made_.size());
        run_in_order(
            starts.size() - 1, jobs,
            [&](size_t b) {
                for (size_t i = starts[b]; i < starts[b + 1]; ++i)
                    if (!made_[i].later) make(made_[i]);
            },
            [](size_t) {});
        const auto failed = std::find_if(made_.begin(), made_.end(), [](const Made& m) { return !m.error.empty(); });
        if (failed != made_.end()) {
            // What was to be made later is made now up to the failure, so that the first
            // failure in plan order is reported, with the warnings before it.
            for (auto m = made_.begin(); m != failed; ++m)
                if (m->later) m->later = false, make(*m);
            later.clear();
        }
        // One thread fewer than -j gives: the writer needs a core of its own (with both
        // of two cores making, a 1,000,000-vertex bake took 61 ms instead of 51).
        if (!later.empty()) start_later(std::move(later), std::max(1u, job_count(jobs) - 1));
        forget_plan();
        // Each planned accessor is freed once written (its bytes are in the views now):
        // the document grows by every view and bound meanwhile, the peak of a bake.
        size_t piece = 0;
        for (; !made_.empty(); made_.pop_front()) {
            Made& m = made_.front();
            if (!m.error.empty()) return fail(m.error);
            if (m.later)
                write_later(m, piece++);
            else
                write(m);
        }
        return true;
    }

    // What only planning and making read, given back before the accessors are written
    // (the data made later holds copies of what it needs). The maps are emptied before
    // their arena is released, so that none points into it.
    void forget_plan() {
        groups_ = decltype(groups_)(&arena_);
        planned_ = decltype(planned_)(&arena_);
        planned_indices_ = decltype(planned_indices_)(&arena_);
        layouts_ = decltype(layouts_)(&arena_);
        arena_.release();
        std::vector<VertexTransform>().swap(transforms_);
    }

    std::shared_ptr<BakeLater> take_later() { return std::move(later_); }

    // Elements `m` is made of, an estimate of its work: its source accessor is checked
    // only when it is read.
    size_t work_of(const Made& m) const {
        return m.indices && !m.indexed ? m.count : declared_count(std::as_const(doc_.json)["accessors"][m.source]);
    }

    // An accessor's count as it says it, 0 if it says none: read_accessor checks it later.
    static size_t declared_count(const json& accessor) {
        auto count = accessor.is_object() ? accessor.find("count") : accessor.end();
        return count != accessor.end() && count->is_number_unsigned() ? count->get<size_t>() : 0;
    }

    // Room for `n` transform groups, made before they are looked up: growing a hash map of
    // 48,712 matrices rehashed it a dozen times over, a cache miss an entry each time.
    void expect_groups(size_t n) {
        groups_.reserve(n);
        transforms_.reserve(n);
    }

    size_t group_of(const mat4& m) {
        auto [it, added] = groups_.try_emplace(key_of(m), transforms_.size());
        if (added) transforms_.push_back(vertex_transform(m));
        return it->second;
    }

    void finish() { views_.finish(); }
    BufferCache& buffers() { return buffers_; }
    // The input's primitives (mesh, primitive) whose baked data came from compressed data.
    const std::set<std::pair<size_t, size_t>>& decompressed() const { return decompressed_; }

private:
    bool fail(const std::string& message) {
        r_.errors.push_back(message);
        return false;
    }

    // obj[key] as the index of an accessor that is an object (a planned accessor copies it).
    // `where` names obj[key].
    std::optional<size_t> index_member(const json& obj, const std::string& key, const Where& where) {
        const json& v = obj[key];
        auto accessors = std::as_const(doc_.json).find("accessors");
        if (!v.is_number_unsigned() || accessors == doc_.json.cend() || !accessors->is_array() ||
            v.get<uint64_t>() >= accessors->size()) {
            fail(where.text() + ": not an accessor index");
            return std::nullopt;
        }
        if (!(*accessors)[v.get<size_t>()].is_object()) {
            fail(accessor_label(v.get<size_t>()) + ": not an object");
            return std::nullopt;
        }
        return v.get<size_t>();
    }

    bool plan_primitive(json& prim, size_t group, const Where& where) {
        // Each member looked up once: the accessors planned below touch no primitive.
        const auto attributes_it = prim.is_object() ? prim.find("attributes"sv) : prim.end();
        if (attributes_it == prim.end() || !attributes_it->is_object())
            return fail(where.text() + ": attributes are required");
        const auto extensions = prim.find("extensions"sv);
        const bool draco = extensions != prim.end() && extensions->is_object() &&
                           extensions->contains("KHR_draco_mesh_compression"sv);
        json& attributes = *attributes_it;
        // Bases of the target deltas, as the primitive had them before this bake.
        std::optional<size_t> base_normal, base_tangent, position;
        for (auto it = attributes.begin(); it != attributes.end(); ++it) {
            if (it.key() != "POSITION" && it.key() != "NORMAL" && it.key() != "TANGENT") continue;
            std::optional<size_t> index = index_member(attributes, it.key(), where.attribute(it.key()));
            if (!index) return false;
            (it.key() == "NORMAL" ? base_normal : it.key() == "TANGENT" ? base_tangent : position) = index;
        }
        if (const auto targets = prim.find("targets"sv); targets != prim.end()) {
            if (!targets->is_array()) return fail(where.member("targets").text() + ": not an array");
            for (size_t k = 0; k < targets->size(); ++k) {
                json& target = (*targets)[k];
                if (!target.is_object()) return fail(where.in_target(k).text() + ": not an object");
                for (auto it = target.begin(); it != target.end(); ++it) {
                    Role role;
                    if (!role_of(it.key(), true, role)) continue;
                    std::optional<size_t> index = index_member(target, it.key(), where.in_target(k, it.key()));
                    if (!index) return false;
                    const std::optional<size_t>& base_of = role == Role::normal_delta ? base_normal : base_tangent;
                    const int64_t base = role != Role::position_delta && base_of ? static_cast<int64_t>(*base_of) : -1;
                    it.value() = transformed(*index, role, base, group, where.in_target(k, it.key()));
                }
            }
        }
        bool compressed = false;  // data of the primitive's that lies in a compressed view
        for (auto it = attributes.begin(); it != attributes.end(); ++it) {
            Role role;
            if (!role_of(it.key(), false, role)) continue;
            const size_t source = it.value().get<size_t>();
            it.value() = transformed(source, role, -1, group, where.attribute(it.key()));
            const std::optional<AccessorLayout>& layout = layouts_.at(source);
            compressed = compressed || (layout && layout->decoded);
        }
        const std::optional<size_t> indices_before =
            prim.contains("indices"sv) && prim["indices"sv].is_number_unsigned() ? std::optional(prim["indices"sv].get<size_t>())
                                                                                 : std::nullopt;
        if (transforms_[group].det < 0.0 && !reverse_faces(prim, position, where)) return false;
        if (draco && !make_plain(prim, attributes, indices_before, where)) return false;
        if (draco || compressed) decompressed_.insert({where.mesh, where.primitive});
        return true;
    }

    // A Draco primitive baked: every accessor it has becomes a plain one (those the bake
    // did not transform are copied as they are), and it loses the extension, so that what
    // it draws no longer depends on the Draco mesh (which primitives that keep their
    // transform may still use).
    bool make_plain(json& prim, json& attributes, std::optional<size_t> indices_before, const Where& where) {
        for (auto it = attributes.begin(); it != attributes.end(); ++it) {
            Role role;
            if (role_of(it.key(), false, role)) continue;
            std::optional<size_t> index = index_member(attributes, it.key(), where.attribute(it.key()));
            if (!index) return false;
            // Group 0 for every copy: its transform is not applied, and one copy serves all.
            it.value() = transformed(*index, Role::copy, -1, 0, where.attribute(it.key()));
        }
        if (indices_before && prim["indices"sv].get<size_t>() == *indices_before) {
            std::optional<size_t> indices = index_member(prim, "indices", where.member("indices"));
            if (!indices) return false;
            prim["indices"sv] = copied_indices(*indices, prim, where);
        }
        json& extensions = prim["extensions"sv];
        extensions.erase("KHR_draco_mesh_compression");
        if (extensions.empty()) prim.erase("extensions");
        return true;
    }

    // A plain copy of index accessor `source` (once, whatever the transform).
    size_t copied_indices(size_t source, const json& prim, const Where& where) {
        const PlannedKey key{source, 0, 1, 0};
        if (auto it = planned_indices_.find(key); it != planned_indices_.end()) return it->second;
        Made m;
        m.indices = true;
        m.indexed = true;
        m.reverse = false;
        m.source = source;
        m.mode = prim.contains("mode"sv) && prim["mode"sv].is_number_integer()
                     ? static_cast<int>(std::clamp<int64_t>(prim["mode"sv].get<int64_t>(), -1, 1 << 20))
                     : kModeTriangles;
        m.where = where;
        m.accessor = reserve_accessor(doc_.json["accessors"][source]);
        locate(source);
        made_.push_back(std::move(m));
        return planned_indices_[key] = made_.back().accessor;
    }

    // A new accessor, like `like` (name, extras, extensions) but for its data members,
    // at the end of the accessors; its index.
    // The other members are copied one by one (a copy of the whole accessor, bounds
    // included, then erasing its data members cost more than the rest of the plan).
    size_t reserve_accessor(const json& like) {
        json made = json::object();
        auto& members = made.get_ref<json::object_t&>();
        members.reserve(like.size());
        for (auto it = like.begin(); it != like.end(); ++it)
            if (!is_data_member(it.key())) members.emplace_back(it.key(), it.value());  // keys of an object: no repeats
        json& accessors = doc_.json["accessors"];
        accessors.push_back(std::move(made));
        return accessors.size() - 1;
    }

    // The members reserve_accessor leaves out, told apart by length first: compared with
    // each name in turn, they were a third of the call.
    static bool is_data_member(std::string_view k) {
        switch (k.size()) {
            case 3: return k == "min" || k == "max";
            case 6: return k == "sparse";
            case 10: return k == "bufferView" || k == "byteOffset";
            default: return false;
        }
    }

    // The accessor that will hold `source` transformed for `role` under group `group`;
    // planned once per (source, role, base, group) and shared by every primitive that asks
    // for it.
    size_t transformed(size_t source, Role role, int64_t base, size_t group, const Where& where) {
        const PlannedKey key{source, static_cast<int>(role), base, group};
        if (auto it = planned_.find(key); it != planned_.end()) return it->second;
        Made m;
        m.accessor = reserve_accessor(doc_.json["accessors"][source]);
        locate(source);
        if (base >= 0) locate(static_cast<size_t>(base));
        m.where = where;
        m.source = source;
        m.role = role;
        m.base = base;
        m.group = group;
        made_.push_back(std::move(m));
        return planned_[key] = made_.back().accessor;
    }

    // Where the float path will read accessor `index`, found once however many transforms
    // it is made under (100,000 nodes may draw one mesh): nullopt when it does not check
    // out, which the whole path then reports in its own words.
    void locate(size_t index) {
        if (layouts_.count(index)) return;
        std::string unused;
        layouts_.emplace(index, accessor_layout(doc_, buffers_, index, unused));
    }

    // Under a negative determinant every face turns inside out: reverse it in the data.
    bool reverse_faces(json& prim, std::optional<size_t> position, const Where& where) {
        auto mode_it = prim.find("mode"sv);
        if (mode_it != prim.end() && !mode_it->is_number_integer())
            return fail(where.member("mode").text() + ": not an integer");
        const int mode = mode_it == prim.end()
                             ? kModeTriangles
                             : static_cast<int>(std::clamp<int64_t>(mode_it->get<int64_t>(), -1, 1 << 20));
        if (!is_triangle_mode(mode)) return true;
        Made m;
        m.indices = true;
        m.mode = mode;
        m.where = where;
        if (prim.contains("indices"sv)) {
            std::optional<size_t> indices = index_member(prim, "indices", where.member("indices"));
            if (!indices) return false;
            m.indexed = true;
            m.source = *indices;
        } else {
            if (!position) return fail(where.text() + ": a primitive without indices needs POSITION");
            m.count = declared_count(std::as_const(doc_.json)["accessors"][*position]);
        }
        // An indexed primitive by its indices accessor, a non-indexed one by its count.
        const PlannedKey key{m.indexed ? m.source : m.count, m.indexed ? mode : -mode, 0, 0};
        auto it = planned_indices_.find(key);
        if (it == planned_indices_.end()) {
            m.accessor = m.indexed ? reserve_accessor(doc_.json["accessors"][m.source]) : reserve_accessor(json::object());
            it = planned_indices_.emplace(key, m.accessor).first;
            made_.push_back(std::move(m));
        }
        prim["indices"sv] = it->second;
        if (prim.contains("mode"sv)) prim["mode"sv] = static_cast<uint64_t>(kModeTriangles);
        ++r_.primitives_reversed;
        return true;
    }

    // Worker side: reads only the document's input accessors and buffers, writes only `m`.
    void make(Made& m) {
        if (m.indices)
            make_indices(m);
        else
            make_attribute(m);
    }

    std::optional<AccessorData> read(size_t index, Made& m) { return read_accessor(doc_, buffers_, index, m.error); }

    // Accessor min/max, per component, of the values as the buffer holds them (glTF 2.0
    // §5.1.1: the float32 value, or the integer code), gathered over one or more ranges.
    struct Bounds {
        explicit Bounds(size_t components)
            : lo(components, std::numeric_limits<double>::infinity()),
              hi(components, -std::numeric_limits<double>::infinity()) {}
        template <typename Stored>
        void extend(const std::vector<double>& values, Stored stored) {
            for (size_t i = 0; i < values.size(); i += lo.size())
                for (size_t c = 0; c < lo.size(); ++c) {
                    const double v = stored(values[i + c]);
                    lo[c] = std::min(lo[c], v);
                    hi[c] = std::max(hi[c], v);
                }
        }
        // The same for `n` float32 values as encode_floats_into wrote them, which are what
        // the buffer will hold: nothing to round, and the bounds kept in locals. Rows of up
        // to 4 (the vertex data a bake transforms has 3 or 4 components).
        void extend_floats(const char* bytes, size_t n) {
            const size_t k = lo.size();
            std::array<double, 4> l{}, h{};
            std::copy(lo.begin(), lo.end(), l.begin());
            std::copy(hi.begin(), hi.end(), h.begin());
            for (size_t i = 0; i < n; i += k)
                for (size_t c = 0; c < k; ++c) {
                    const double v = float_at(bytes, i + c);
                    l[c] = std::min(l[c], v);
                    h[c] = std::max(h[c], v);
                }
            std::copy(l.begin(), l.begin() + k, lo.begin());
            std::copy(h.begin(), h.begin() + k, hi.begin());
        }
        static double float_at(const char* bytes, size_t i) {
            float f;
            std::memcpy(&f, bytes + i * sizeof f, sizeof f);
            return f;
        }
        // Built as vectors and then moved in: json::array() and push_back allocated four
        // times an array, 100,000 times in a bake of 50,000 one-triangle meshes.
        void set(Made& m) const {
            json::array_t min, max;
            min.reserve(lo.size());
            max.reserve(hi.size());
            for (size_t c = 0; c < lo.size(); ++c) {
                min.emplace_back(lo[c] + 0.0);
                max.emplace_back(hi[c] + 0.0);
            }
            m.min = std::move(min);
            m.max = std::move(max);
        }
        std::vector<double> lo, hi;
    };

    // The layouts of float attributes that are not sparse, nearly every one, which are
    // made a range at a time (make_floats); false for any other accessor, or one whose
    // base is sparse, of another shape or shorter, or that does not check out:
    // make_attribute reads those whole, which also reports what is wrong with them in its
    // own order. `base` is null for no base.
    bool float_layouts(const Made& m, const AccessorLayout*& layout, const AccessorLayout*& base) const {
        const std::optional<AccessorLayout>& l = layouts_.at(m.source);
        if (m.role == Role::copy || !l || l->sparse || l->component_type != 5126 || l->components != expected_components(m.role))
            return false;
        base = nullptr;
        if (m.base >= 0) {
            const std::optional<AccessorLayout>& b = layouts_.at(static_cast<size_t>(m.base));
            if (!b || b->sparse || b->count < l->count || b->components != (m.role == Role::normal_delta ? 3 : 4))
                return false;
            base = &*b;
        }
        layout = &*l;
        return true;
    }

    // The ranged path: bytes, warnings and bounds those of the whole path exactly
    // (tests/unit/bake_ranged_read_test.cpp compares the two).
    bool make_float_attribute(Made& m) {
        const AccessorLayout *layout, *base;
        if (!float_layouts(m, layout, base)) return false;
        const bool bounds = wants_bounds(m);
        Bounds range(static_cast<size_t>(layout->components));
        const FloatSource source{*layout, base, transforms_[m.group], m.role, m.source};
        if (!make_floats(buffers_, source, bounds ? &range : nullptr, [&m] { return m.where.text(); }, m.floats,
                         m.error, m.warnings))
            return true;
        m.type = 5126;
        m.floats_size = float_size(*layout);
        m.elements = layout->count;
        if (bounds && layout->count > 0) range.set(m);
        return true;
    }

    static size_t float_size(const AccessorLayout& layout) {
        return layout.count * static_cast<size_t>(layout.components) * sizeof(float);
    }

    // The float32 bytes of `s` transformed, a few thousand elements at a time: the doubles
    // stay in cache and each output byte is written once. `bounds`, unless null, gathers
    // their min/max. False, with `error`, for data that cannot be baked; `where()` names
    // the attribute in messages. Reads only `buffers` and `s`: data made later
    // (make_all) is made by it while the output is written.
    template <typename WhereText>
    static bool make_floats(BufferCache& buffers, const FloatSource& s, Bounds* bounds, WhereText where,
                            std::shared_ptr<char[]>& out, std::string& error, std::vector<std::string>& warnings) {
        constexpr size_t kChunk = 4096;
        const size_t count = s.layout.count;
        const size_t components = static_cast<size_t>(s.layout.components);
        std::shared_ptr<char[]> bytes = std::make_shared_for_overwrite<char[]>(float_size(s.layout));
        std::vector<double> values, base_values;
        size_t skipped = 0;
        for (size_t first = 0; first < count; first += kChunk) {
            const size_t n = std::min(kChunk, count - first);
            if (!read_accessor_range(buffers, s.layout, first, n, values, error) ||
                (s.base && !read_accessor_range(buffers, *s.base, first, n, base_values, error)))
                return false;
            if (!all_finite(values)) {
                error = non_finite_error(where(), s.accessor, first + *first_element(values, components, non_finite));
                return false;
            }
            skipped += transform_values(s.transform, s.role, base_values, values);
            char* at = bytes.get() + first * components * sizeof(float);
            if (!encode_floats_into(values.data(), values.size(), at)) {
                error = past_float_error(where(), s.accessor, first + *first_element(values, components, past_float));
                return false;
            }
            if (bounds) bounds->extend_floats(at, values.size());
        }
        warn_zero_length(warnings, where, s.role, skipped, count);
        out = std::move(bytes);
        return true;
    }

    // The first element of `values` (rows of `components`) with a component `bad` holds.
    template <typename Bad>
    static std::optional<size_t> first_element(const std::vector<double>& values, size_t components, Bad bad) {
        for (size_t i = 0; i < values.size(); ++i)
            if (bad(values[i])) return i / components;
        return std::nullopt;
    }

    // Whether no value is NaN or infinite. No early exit, so that the loop vectorizes: it
    // reads every value a bake transforms.
    static bool all_finite(const std::vector<double>& values) {
        unsigned bad = 0;
        for (double v : values) bad |= !(std::fabs(v) <= std::numeric_limits<double>::max());
        return bad == 0;
    }

    // NaN or infinity in the input: it cannot be transformed into anything meaningful, nor
    // bounded by min/max, and is refused, as lint's non-finite check reports it.
    static bool non_finite(double v) { return !std::isfinite(v); }

    // Once transformed, what a float cannot hold: past its range (a huge scale), or NaN (a
    // normal matrix that overflowed). Integer data that no longer fits its type is written
    // as float, so this is the limit for every type.
    static bool past_float(double v) { return !std::isfinite(static_cast<float>(v)); }

    static std::string past_float_error(const std::string& where, size_t accessor, size_t element) {
        return where + ": " + accessor_label(accessor) + " element " + std::to_string(element) +
               " does not fit a float once transformed, which cannot be baked";
    }
    static std::string past_float_error(const Made& m, size_t element) {
        return past_float_error(m.where.text(), m.source, element);
    }

    static std::string non_finite_error(const std::string& where, size_t accessor, size_t element) {
        return where + ": " + accessor_label(accessor) + " element " + std::to_string(element) +
               " holds NaN or infinity, which cannot be baked";
    }
    static std::string non_finite_error(const Made& m, size_t element) {
        return non_finite_error(m.where.text(), m.source, element);
    }

    // `values` transformed for `role` under `t` (`base`: the base vectors of a normal or
    // tangent delta, empty for none); how many were left as they were.
    static size_t transform_values(const VertexTransform& t, Role role, const std::vector<double>& base,
                                   std::vector<double>& values) {
        switch (role) {
            case Role::position: transform_positions(t, values); return 0;
            case Role::position_delta: transform_position_deltas(t, values); return 0;
            case Role::normal: return transform_normals(t, values);
            case Role::tangent: return transform_tangents(t, values);
            case Role::normal_delta: return transform_normal_deltas(t, base, values);
            case Role::tangent_delta: return transform_tangent_deltas(t, base, values);
            case Role::copy: return 0;
        }
        return 0;
    }

    template <typename WhereText>
    static void warn_zero_length(std::vector<std::string>& warnings, WhereText where, Role role, size_t skipped,
                                 size_t count) {
        if (skipped)
            warnings.push_back(where() + ": " + std::to_string(skipped) + " of " + std::to_string(count) + " " +
                               role_name(role) + " values map to zero length and were left as they were");
    }

    // Positions always carry min/max (glTF §3.7.2.1), other data when the input gave them.
    bool wants_bounds(const Made& m) const {
        const json& source = std::as_const(doc_.json)["accessors"][m.source];
        return m.role == Role::position || m.role == Role::position_delta || source.contains("min") ||
               source.contains("max");
    }

    void make_attribute(Made& m) {
        if (!whole_attributes_ && make_float_attribute(m)) return;
        std::optional<AccessorData> data = read(m.source, m);
        if (!data) return;
        if (m.role != Role::copy && data->components != expected_components(m.role)) {
            m.error = m.where.text() + ": " + accessor_label(m.source) + " has " + std::to_string(data->components) +
                      " components, " + role_name(m.role) + " needs " + std::to_string(expected_components(m.role));
            return;
        }
        if (std::optional<size_t> bad = first_element(data->values, static_cast<size_t>(data->components), non_finite)) {
            m.error = non_finite_error(m, *bad);
            return;
        }
        std::optional<AccessorData> b;
        const bool delta = m.role == Role::normal_delta || m.role == Role::tangent_delta;
        if (delta && m.base >= 0 && !(b = read(static_cast<size_t>(m.base), m))) return;
        static const std::vector<double> none;
        const size_t skipped = transform_values(transforms_[m.group], m.role, b ? b->values : none, data->values);
        if (b && b->count < data->count) {
            m.error = m.where.text() + ": " + accessor_label(m.source) + " has more deltas than the primitive has vertices";
            return;
        }
        if (std::optional<size_t> bad = first_element(data->values, static_cast<size_t>(data->components), past_float)) {
            m.error = past_float_error(m, *bad);
            return;
        }
        warn_zero_length(m.warnings, [&m] { return m.where.text(); }, m.role, skipped, data->count);
        encode(m, *data, wants_bounds(m));
    }

    // The bytes of `data`, in its own component type while the values fit it, else as
    // float; with min/max when `bounds`.
    void encode(Made& m, const AccessorData& data, bool bounds) {
        m.type = data.component_type;
        bool normalized = data.normalized;
        if (!values_fit(data.values, m.type, normalized)) {
            m.warnings.push_back(m.where.text() + ": " + accessor_label(m.source) +
                                 "'s values no longer fit component type " + std::to_string(m.type) +
                                 (normalized ? " (normalized)" : "") + "; written as float");
            m.promoted = true;
            m.type = 5126;
            normalized = false;
        }
        const size_t size = static_cast<size_t>(component_size(m.type));
        const size_t element = size * data.components;
        const size_t stride = (element + 3) / 4 * 4;  // vertex attributes are 4-byte aligned (§3.6.2.4)
        m.bytes = encode_values(data.values, m.type, normalized);
        if (stride != element) {
            std::string padded(stride * data.count, '\0');
            for (size_t i = 0; i < data.count; ++i) padded.replace(i * stride, element, m.bytes, i * element, element);
            m.bytes = std::move(padded);
            m.stride = stride;
        }
        m.elements = data.count;
        if (bounds && data.count > 0) {
            Bounds range(static_cast<size_t>(data.components));
            range.extend(data.values, [&](double v) { return buffer_value(v, m.type, normalized); });
            range.set(m);
        }
    }

    void make_indices(Made& m) {
        std::vector<uint32_t> order;
        if (m.indexed) {
            const std::optional<AccessorLayout> layout = accessor_layout(doc_, buffers_, m.source, m.error);
            if (!layout) return;
            // A sparse index list (rare) is read whole, which checks its sparse members first.
            std::optional<AccessorData> sparse;
            if (layout->sparse && !(sparse = read(m.source, m))) return;
            if (layout->components != 1) {
                m.error = m.where.text() + ".indices: " + accessor_label(m.source) + " is not SCALAR";
                return;
            }
            if (!is_index_layout(*layout)) {
                m.error = m.where.text() + ".indices: " + accessor_label(m.source) +
                          " is not of unsigned integers (componentType 5121, 5123 or 5125, not normalized)";
                return;
            }
            m.type = layout->component_type;
            if (sparse)
                order.assign(sparse->values.begin(), sparse->values.end());
            else if (!read_indices(buffers_, &*layout, layout->count, order, m.error))
                return;
        } else {
            read_indices(buffers_, nullptr, m.count, order, m.error);
            m.type = generated_index_type(m.count);
        }
        const std::vector<uint32_t> faces = m.reverse ? reversed_triangle_list(m.mode, std::move(order)) : std::move(order);
        m.bytes = encode_indices(faces, m.type);
        m.elements = faces.size();
    }

    // glTF §3.7.2.1: unsigned byte, short or int, not normalized (a float or signed index
    // would not even convert to an index).
    static bool is_index_layout(const AccessorLayout& layout) {
        const int t = layout.component_type;
        return (t == 5121 || t == 5123 || t == 5125) && !layout.normalized;
    }

    // 65535 is the primitive restart value of 16-bit indices.
    static int generated_index_type(size_t count) { return count < 65535 ? 5123 : 5125; }

    // The indices of a list that is not sparse, a few thousand at a time so that none is
    // held as doubles; 0 … count - 1 for none (`layout` null).
    static bool read_indices(BufferCache& buffers, const AccessorLayout* layout, size_t count,
                             std::vector<uint32_t>& order, std::string& error) {
        if (!layout) {
            order.resize(count);
            std::iota(order.begin(), order.end(), 0u);
            return true;
        }
        order.reserve(count);  // checked to fit its view
        std::vector<double> chunk;
        for (size_t first = 0; first < count; first += 4096) {
            const size_t n = std::min<size_t>(4096, count - first);
            if (!read_accessor_range(buffers, *layout, first, n, chunk, error)) return false;
            order.insert(order.end(), chunk.begin(), chunk.end());
        }
        return true;
    }

    // A triangle list's faces reversed, made later: as many indices as it had, of the
    // same type (or the type generated_index_type gives a list that had none).
    static bool make_reversed_list(BufferCache& buffers, const LaterJob& j, std::shared_ptr<char[]>& out,
                                   std::string& error) {
        std::vector<uint32_t> order;
        if (!read_indices(buffers, j.indexed ? &j.layout : nullptr, j.count, order, error)) return false;
        const std::vector<uint32_t> faces = reversed_triangle_list(kModeTriangles, std::move(order));
        std::shared_ptr<char[]> bytes = std::make_shared_for_overwrite<char[]>(j.size);
        encode_indices_into(faces, j.type, bytes.get());
        out = std::move(bytes);
        return true;
    }

    // What to make later: large float attributes without min/max and triangle lists
    // (later_list), read a range at a time from buffers located now (the bake replaces the document's buffers before the
    // output is written), unless they are to be written as a data URI (which needs them
    // all at once).
    std::vector<LaterJob> plan_later() {
        std::vector<LaterJob> jobs;
        if (!make_later_ || whole_attributes_ || !doc_.held_buffers.empty() || repacks_as_data_uri(doc_)) return jobs;
        later_buffers_ = std::make_shared<BufferCache>(doc_, BufferCache::Held::ignored);
        std::string error;
        for (Made& m : made_) {
            if (m.indices) {
                if (std::optional<LaterJob> job = later_list(m)) {
                    m.later = true;
                    jobs.push_back(std::move(*job));
                }
                continue;
            }
            const AccessorLayout *layout, *base;
            // The size first: most accessors of a file of many small meshes go no further.
            if (!float_layouts(m, layout, base) || float_size(*layout) < kLaterAtLeast || wants_bounds(m) ||
                !layout->has_view || (base && !base->has_view) || !later_buffers_->size(layout->buffer, error) ||
                (base && !later_buffers_->size(base->buffer, error)))
                continue;
            m.later = true;
            jobs.push_back({*layout, base ? std::optional<AccessorLayout>(*base) : std::nullopt, transforms_[m.group],
                            m.role, m.source, m.where.text()});
            jobs.back().size = float_size(*layout);
            jobs.back().count = layout->count;
        }
        return jobs;
    }

    // A triangle list to reverse later: one whose indices make_indices would accept and
    // reads a range at a time, or that has none, whose size is that of the input list.
    // Strips and fans, whose size depends on the faces they join, are made first.
    std::optional<LaterJob> later_list(const Made& m) {
        if (m.mode != kModeTriangles || !m.reverse) return std::nullopt;
        LaterJob job{{}, std::nullopt, {}, Role::position, m.source, {}};
        job.indices = true;
        job.indexed = m.indexed;
        if (!m.indexed) {
            job.count = m.count;
            job.type = generated_index_type(m.count);
        } else {
            // Its declared count first: looking at the accessor costs more than that.
            const size_t declared = declared_count(std::as_const(doc_.json)["accessors"][m.source]);
            if (declared * 4 < kLaterAtLeast) return std::nullopt;
            std::string error;
            std::optional<AccessorLayout> layout = accessor_layout(doc_, buffers_, m.source, error);
            if (!layout || layout->sparse || !layout->has_view || layout->components != 1 || !is_index_layout(*layout) ||
                !later_buffers_->size(layout->buffer, error))
                return std::nullopt;
            job.layout = *layout;
            job.count = layout->count;
            job.type = layout->component_type;
        }
        job.size = job.count * static_cast<size_t>(component_size(job.type));
        if (job.size < kLaterAtLeast) return std::nullopt;
        return job;
    }

    void start_later(std::vector<LaterJob> jobs, unsigned threads) {
        std::vector<uint64_t> sizes;
        for (const LaterJob& j : jobs) sizes.push_back(j.size);
        later_jobs_ = std::make_shared<const std::vector<LaterJob>>(std::move(jobs));
        later_ = std::make_shared<BakeLater>();
        later_->before = r_;
        auto make = [jobs = later_jobs_, buffers = later_buffers_](size_t i, MadeLater::Piece& p) {
            const LaterJob& j = (*jobs)[i];
            if (j.indices) {
                make_reversed_list(*buffers, j, p.bytes, p.error);
                return;
            }
            const FloatSource source{j.layout, j.base ? &*j.base : nullptr, j.transform, j.role, j.accessor};
            make_floats(*buffers, source, nullptr, [&j] { return j.where; }, p.bytes, p.error, p.warnings);
        };
        later_->made = MadeLater::start(std::move(sizes), threads, std::move(make));
    }

    // The members write() gives, for data made later (piece `k`).
    void write_later(const Made& m, size_t k) {
        later_->marks.push_back({r_.warnings.size(), r_.accessors_promoted});
        json& a = doc_.json["accessors"sv][m.accessor];
        const LaterJob& job = (*later_jobs_)[k];
        if (m.indices)
            return set_index_members(a, views_.add(later_->made->piece(k), kElementArrayBuffer), job.type, job.count);
        a["bufferView"sv] = views_.add(later_->made->piece(k), kArrayBuffer);
        a["componentType"sv] = uint64_t{5126};
        a["count"sv] = job.count;
    }

    // An index accessor's members but for those it was planned with (name, extras).
    static void set_index_members(json& a, size_t view, int type, size_t count) {
        a["bufferView"sv] = view;
        a["componentType"sv] = static_cast<uint64_t>(type);
        a["count"sv] = count;
        a["type"sv] = "SCALAR";
    }

    // Back on the calling thread: the accessor's view and members.
    void write(Made& m) {
        r_.warnings.insert(r_.warnings.end(), m.warnings.begin(), m.warnings.end());
        json& a = doc_.json["accessors"sv][m.accessor];
        if (m.indices)
            return set_index_members(a, views_.add(std::move(m.bytes), kElementArrayBuffer), m.type, m.elements);
        if (m.promoted) {
            ++r_.accessors_promoted;
            a.erase("normalized");
        }
        a["bufferView"sv] = m.floats ? views_.add(std::move(m.floats), m.floats_size, kArrayBuffer, m.stride)
                                   : views_.add(std::move(m.bytes), kArrayBuffer, m.stride);
        a["componentType"sv] = static_cast<uint64_t>(m.type);
        a["count"sv] = m.elements;
        if (!m.min.is_null()) {
            a["min"sv] = std::move(m.min);
            a["max"sv] = std::move(m.max);
        }
    }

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

// "meshes[0].primitives[1], meshes[2].primitives[0]: ...", the first few named.
std::string decompressed_note(const std::set<std::pair<size_t, size_t>>& primitives) {
    constexpr size_t kNamed = 8;
    std::string text;
    size_t k = 0;
    for (const auto& [mesh, primitive] : primitives) {
        if (k++ == kNamed) break;
        text += (text.empty() ? "" : ", ") + ("meshes[" + std::to_string(mesh) + "].primitives[" +
                                               std::to_string(primitive) + "]");
    }
    if (primitives.size() > kNamed) text += " and " + std::to_string(primitives.size() - kNamed) + " more";
    return text + ": compressed data decoded; the baked data is written as plain accessors";
}

std::vector<int> scenes_to_bake(const json& doc, const BakeOptions& options, std::string& error) {
    const size_t count = doc.contains("scenes") && doc["scenes"].is_array() ? doc["scenes"].size() : 0;
    std::vector<int> all(count);
    std::iota(all.begin(), all.end(), 0);
    if (options.scene) {
        if (*options.scene < 0 || static_cast<size_t>(*options.scene) >= count) {
            error = "--scene " + std::to_string(*options.scene) + ": the file has " + std::to_string(count) +
                    (count == 1 ? " scene" : " scenes");
            return {};
        }
        return {*options.scene};
    }
    if (!options.all_scenes && doc.contains("scene") && doc["scene"].is_number_unsigned() &&
        doc["scene"].get<uint64_t>() < count)
        return {doc["scene"].get<int>()};
    return all;
}

// What changes in each node, `new_mesh` its copy of the mesh it draws, told to
// options.node_changes_known.
void node_changes_known(const BakePlan& plan, const std::vector<std::optional<size_t>>& new_mesh,
                        const BakeOptions& options, NodeChanges& changes) {
    for (size_t i = 0; i < plan.nodes.size(); ++i) {
        const NodeBake& b = plan.nodes[i];
        NodeChange change{i, new_mesh[i], NodeChange::Transform::same, 0};
        if ((b.role == BakeRole::cleared && b.rewrite_local) ||
            (b.role == BakeRole::absorbed && b.rewrite_local && b.local < 0)) {
            change.transform = NodeChange::Transform::cleared;
        } else if (b.role == BakeRole::absorbed && b.rewrite_local) {
            change.transform = NodeChange::Transform::matrix;
            change.matrix = changes.matrices.size();
            changes.matrices.push_back(plan.local_of(b));
        }
        if (change.mesh || change.transform != NodeChange::Transform::same) changes.nodes.push_back(change);
    }
    if (options.node_changes_known) options.node_changes_known(changes);
}

}  // namespace

BakeResult bake_transforms(Document& doc, const NodeTable& table, const BakeOptions& options, NodeChanges& changes) {
    BakeResult r;
    changes = NodeChanges();
    json& j = doc.json;
    std::string error;
    r.scenes = scenes_to_bake(j, options, error);
    if (!error.empty()) {
        r.ok = false;
        r.errors.push_back(error);
        return r;
    }
    const NodeGraph graph = build_node_graph(table);
    BakePlan plan = plan_bake(j, table, graph, r.scenes);
    if (!plan.errors.empty()) {
        r.ok = false;
        r.errors = std::move(plan.errors);
        return r;
    }

    // Which transform each mesh is drawn under: nullopt where it stays as it is.
    const size_t mesh_count = j.contains("meshes") && j["meshes"].is_array() ? j["meshes"].size() : 0;
    std::vector<std::vector<std::pair<size_t, const mat4*>>> uses(mesh_count);
    std::vector<std::optional<size_t>> new_mesh(plan.nodes.size());
    // Whether each mesh has its primitives, decided once however many nodes draw it.
    std::vector<int8_t> mesh_ok(mesh_count, -1);
    const json* all_meshes = mesh_count ? &j["meshes"] : nullptr;
    bool any_data = false;
    for (size_t i = 0; i < plan.nodes.size(); ++i) {
        const IndexMember& mesh = table.nodes[i].mesh;
        if (mesh.shape == IndexMember::Shape::absent) continue;
        if (mesh.shape != IndexMember::Shape::index || mesh.index >= mesh_count) {
            r.ok = false;
            r.errors.push_back("nodes[" + std::to_string(i) + "].mesh: not a mesh index");
            continue;
        }
        const size_t m = mesh.index;
        if (mesh_ok[m] < 0) {
            const json& one = (*all_meshes)[m];
            auto primitives = one.is_object() ? one.find("primitives") : one.end();
            mesh_ok[m] = primitives != one.end() && primitives->is_array();
        }
        if (!mesh_ok[m]) {
            r.ok = false;
            r.errors.push_back("meshes[" + std::to_string(m) + "]: primitives are required");
            continue;
        }
        uses[m].push_back({i, plan.mesh_of(plan.nodes[i])});
        any_data = any_data || plan.nodes[i].mesh >= 0;
    }
    if (!r.ok) return r;

    if (any_data) {
        for (const char* array : {"accessors", "bufferViews", "buffers"})
            if (!j.contains(array) || !j[array].is_array()) j[array] = json::array();
        const DataReferences before = count_data_references(j);
        Baker baker(doc, table, r, options);
        // Meshes drawn under several transforms: the first (or the untouched) users keep
        // the mesh, each further transform gets a copy. Copies are made before any
        // primitive is rewritten so that they start from the original data.
        struct Work {
            size_t mesh, original, group;
            size_t user;  // the first node drawing it, named in messages
        };
        std::vector<Work> work;
        json& meshes = j["meshes"];
        size_t transformed_uses = 0;
        for (const auto& users : uses)
            for (const auto& use : users) transformed_uses += use.second != nullptr;
        baker.expect_groups(transformed_uses);
        // Each group's place among the current mesh's distinct transforms, valid where its
        // stamp is that mesh (groups are numbered densely, across meshes).
        std::vector<std::pair<size_t, size_t>> slot;  // group → (mesh + 1, place)
        // The current mesh's distinct transforms (transform groups) in order of first use,
        // with the first user and the mesh baked for them, and each use's place among them:
        // flat and kept from mesh to mesh, where a list of users for each was 50,000
        // allocations in a 100,000-node bake.
        struct Distinct {
            size_t group, user, target;
        };
        std::vector<Distinct> distinct;
        std::vector<size_t> place;
        for (size_t m = 0; m < mesh_count; ++m) {
            distinct.clear();
            place.assign(uses[m].size(), 0);
            bool original_taken = false;  // by a user that leaves the mesh as it is
            for (size_t u = 0; u < uses[m].size(); ++u) {
                const auto& [node, transform] = uses[m][u];
                if (!transform) {
                    original_taken = true;
                    continue;
                }
                const size_t group = baker.group_of(*transform);
                if (group >= slot.size()) slot.resize(group + 1, {0, 0});
                if (slot[group].first != m + 1) {
                    slot[group] = {m + 1, distinct.size()};
                    distinct.push_back({group, node, m});
                }
                place[u] = slot[group].second;
            }
            for (Distinct& d : distinct) {
                if (original_taken) {
                    meshes.push_back(meshes[m]);
                    d.target = meshes.size() - 1;
                    ++r.meshes_added;
                }
                original_taken = true;
                work.push_back({d.target, m, d.group, d.user});
            }
            for (size_t u = 0; u < uses[m].size(); ++u)
                if (uses[m][u].second && distinct[place[u]].target != m) new_mesh[uses[m][u].first] = distinct[place[u]].target;
        }
        node_changes_known(plan, new_mesh, options, changes);
        for (const Work& w : work)
            if (!baker.plan_mesh(w.mesh, w.original, w.user, w.group)) {
                r.ok = false;
                return r;
            }
        if (!baker.make_all(options.jobs)) {
            r.ok = false;
            return r;
        }
        r.later = baker.take_later();
        r.meshes_baked = work.size();
        baker.finish();
        std::string why_not;
        if (!remove_orphaned_data(j, before, why_not))
            r.warnings.push_back("the data the bake replaced is kept in the file: " + why_not);
        forget_unused_compression(j);
        r.primitives_decompressed = baker.decompressed().size();
        if (!baker.decompressed().empty()) r.notes.push_back(decompressed_note(baker.decompressed()));
        if (!repack_buffers(doc, baker.buffers(), error)) {
            r.ok = false;
            r.errors.push_back(error);
            finish_later(r);  // a failure of the data made later comes first, as it would have
            return r;
        }
        for (const char* array : {"accessors", "bufferViews"})
            if (j[array].empty()) j.erase(array);
    }

    if (!any_data) node_changes_known(plan, new_mesh, options, changes);
    for (size_t i = 0; i < plan.nodes.size(); ++i) {
        const NodeBake& b = plan.nodes[i];
        r.nodes_cleared += b.role == BakeRole::cleared && b.rewrite_local;
        if ((b.role == BakeRole::kept || b.role == BakeRole::absorbed) && b.local >= 0)
            r.kept.push_back({static_cast<int>(i), node_label(static_cast<int>(i), table.nodes[i].name, LabelStyle::prose),
                              b.reasons});
    }
    return r;
}

void finish_later(BakeResult& r) {
    if (!r.later) return;
    const std::shared_ptr<BakeLater> later = std::move(r.later);
    r.later = nullptr;
    MadeLater& made = *later->made;
    made.finish();
    const std::optional<size_t> failed = made.first_failure();
    if (failed) {
        const BakeLater::Mark& at = later->marks[*failed];
        BakeResult out = later->before;
        out.ok = false;
        out.warnings.assign(r.warnings.begin(), r.warnings.begin() + static_cast<std::ptrdiff_t>(at.warnings));
        out.accessors_promoted = at.promoted;
        out.errors = {made.result(*failed).error};
        r = std::move(out);
    }
    // Each piece's warnings where they would have been, the last first so that the marks
    // before it still hold.
    for (size_t k = failed.value_or(made.size()); k-- > 0;) {
        const std::vector<std::string>& w = made.result(k).warnings;
        r.warnings.insert(r.warnings.begin() + static_cast<std::ptrdiff_t>(later->marks[k].warnings), w.begin(), w.end());
    }
}

BakeResult bake_transforms(Document& doc, const BakeOptions& options) {
    NodeChanges changes;
    BakeResult r = bake_transforms(doc, node_table_from_json(doc.json), options, changes);
    if (!r.ok || changes.nodes.empty()) return r;  // the changes are known before a late failure
    json& nodes = doc.json["nodes"];
    for (const NodeChange& c : changes.nodes) {
        json& node = nodes[c.node];
        if (c.mesh) node["mesh"] = *c.mesh;
        if (c.transform == NodeChange::Transform::cleared)
            clear_transform(node);
        else if (c.transform == NodeChange::Transform::matrix)
            node = with_transform(std::move(node), json{{"matrix", matrix_json(changes.matrices[c.matrix])}});
    }
    return r;
}

}  // namespace shrt
