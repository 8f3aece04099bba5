// Baker's data made later: which planned accessors are large enough to be made while the
// output is written, the threads that make them, their members written before their
// bytes exist, and finish_later, which puts their warnings and failures where making them
// with the rest would have.
#include "ops/bake_later.hpp"

#include <utility>

#include "gltf/accessor_encode.hpp"
#include "gltf/repack_buffers.hpp"
#include "math/triangle_winding.hpp"
#include "ops/bake_accessors.hpp"
#include "ops/bake_float_data.hpp"
#include "ops/bake_indices.hpp"

namespace shrt {

namespace bake {

namespace {

using namespace std::string_view_literals;

// A triangle list's faces reversed, made later: as many indices as it had, of the
// same type (or the type generated_index_type gives a list that had none).
bool make_reversed_list(BufferCache& buffers, const LaterJob& j, std::shared_ptr<char[]>& out, std::string& error) {
    std::vector<uint32_t> order;
    if (!read_indices(buffers, j.indexed ? &j.layout : nullptr, j.count, order, error)) return false;
    const std::vector<uint32_t> faces = reversed_triangle_list(kModeTriangles, std::move(order));
    std::shared_ptr<char[]> bytes = std::make_shared_for_overwrite<char[]>(j.size);
    encode_indices_into(faces, j.type, bytes.get());
    out = std::move(bytes);
    return true;
}

}  // namespace

// What to make later: large float attributes without min/max and triangle lists
// (later_list), read a range at a time from buffers located now (the bake replaces the document's buffers before the
// output is written), unless they are to be written as a data URI (which needs them
// all at once).
std::vector<LaterJob> Baker::plan_later() {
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
std::optional<LaterJob> Baker::later_list(const Made& m) {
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

void Baker::start_later(std::vector<LaterJob> jobs, unsigned threads) {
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
void Baker::write_later(const Made& m, size_t k) {
    later_->marks.push_back({r_.warnings.size(), r_.accessors_promoted});
    json& a = doc_.json["accessors"sv][m.accessor];
    const LaterJob& job = (*later_jobs_)[k];
    if (m.indices)
        return set_index_members(a, views_.add(later_->made->piece(k), kElementArrayBuffer), job.type, job.count);
    a["bufferView"sv] = views_.add(later_->made->piece(k), kArrayBuffer);
    a["componentType"sv] = uint64_t{5126};
    a["count"sv] = job.count;
}

}  // namespace bake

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

}  // namespace shrt
