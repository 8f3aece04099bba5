// Baker's making and writing: every planned accessor made on worker threads in batches
// (or handed to the threads that make data later), then written into the document in
// plan order, its bytes moved into new bufferViews.
#include "ops/bake_accessors.hpp"

#include <algorithm>
#include <utility>

#include "parallel/run_in_order.hpp"

namespace shrt::bake {

namespace {

using namespace std::string_view_literals;

}  // namespace

bool Baker::make_all(unsigned jobs) {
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

void Baker::forget_plan() {
    groups_ = decltype(groups_)(&arena_);
    planned_ = decltype(planned_)(&arena_);
    planned_indices_ = decltype(planned_indices_)(&arena_);
    layouts_ = decltype(layouts_)(&arena_);
    arena_.release();
    std::vector<VertexTransform>().swap(transforms_);
}

size_t Baker::work_of(const Made& m) const {
    return m.indices && !m.indexed ? m.count : declared_count(std::as_const(doc_.json)["accessors"][m.source]);
}

size_t Baker::declared_count(const json& accessor) {
    auto count = accessor.is_object() ? accessor.find("count") : accessor.end();
    return count != accessor.end() && count->is_number_unsigned() ? count->get<size_t>() : 0;
}

// Worker side: reads only the document's input accessors and buffers, writes only `m`.
void Baker::make(Made& m) {
    if (m.indices)
        make_indices(m);
    else
        make_attribute(m);
}

// An index accessor's members but for those it was planned with (name, extras).
void Baker::set_index_members(json& a, size_t view, int type, size_t count) {
    a["bufferView"sv] = view;
    a["componentType"sv] = static_cast<uint64_t>(type);
    a["count"sv] = count;
    a["type"sv] = "SCALAR";
}

// Back on the calling thread: the accessor's view and members.
void Baker::write(Made& m) {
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

}  // namespace shrt::bake
