#include "ops/inspect_obj.hpp"

#include <cmath>
#include <map>

#include "io/line_scanner.hpp"
#include "math/normal_matrix.hpp"
#include "text/number_text.hpp"
#include "text/obj_statement.hpp"

namespace shrt {
namespace {

constexpr size_t kMaxErrors = 20;

class ObjReader {
public:
    explicit ObjReader(ObjInspection& out) : out_(out) {}

    void line(std::string_view text, uint64_t number) {
        obj_statement(text, words_);
        if (words_.empty()) return;
        std::string_view kind = words_[0];
        if (kind == "o" || kind == "g") return start_entry(kind);
        if (kind == "v" || kind == "vn") return vertex(kind, number);
        if (kind == "f") {
            if (words_.size() < 4) return error(number, "f: too few vertices");
            ++current().faces;
        }
    }

    void overlong(uint64_t number) {
        error(number, "longer than " + std::to_string(kMaxLineLength >> 20) + " MiB");
    }

    void finish() {
        if (dropped_ > 0) out_.errors.push_back(std::to_string(dropped_) + " more malformed lines");
    }

private:
    // The name is the rest of the line as written (a group line may name several groups:
    // "g body wheel" is one entry, named "body wheel").
    void start_entry(std::string_view kind) {
        std::string name;
        for (size_t i = 1; i < words_.size(); ++i) {
            if (i > 1) name += ' ';
            name += words_[i];
        }
        auto [it, added] = index_.try_emplace({std::string(kind), name}, out_.entries.size());
        if (added) out_.entries.push_back({std::string(kind), std::move(name)});
        current_ = it->second;
    }

    ObjEntry& current() {
        if (current_ == kNone) {  // statements before the first o or g
            current_ = out_.entries.size();
            out_.entries.emplace_back();
        }
        return out_.entries[current_];
    }

    // Counted even when malformed, as lint counts them, so the counts match the indices
    // faces use.
    void vertex(std::string_view kind, uint64_t number) {
        const bool position = kind == "v";
        ObjEntry& e = current();
        ++(position ? e.vertices : e.normals);
        const size_t values = words_.size() - 1;
        if (values < 3 || values > (position ? 7u : 3u)) return error(number, std::string(kind) + ": wrong number of values");
        double v[3];
        for (size_t i = 0; i < 3; ++i) {
            std::optional<double> d = parse_double(words_[i + 1]);
            if (!d) return error(number, std::string(kind) + ": '" + std::string(words_[i + 1]) + "' is not a number");
            if (!std::isfinite(*d)) return error(number, std::string(kind) + " holds " + std::string(words_[i + 1]));
            v[i] = *d;
        }
        for (size_t i = 4; i < words_.size(); ++i)  // w or a vertex colour
            if (!parse_double(words_[i])) return error(number, std::string(kind) + ": '" + std::string(words_[i]) + "' is not a number");
        if (!position) {
            if (std::fabs(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - 1.0) > kNormalTolerance) ++e.non_unit_normals;
            return;
        }
        const vec3 p(v[0], v[1], v[2]);
        e.min = e.has_bounds ? glm::min(e.min, p) : p;
        e.max = e.has_bounds ? glm::max(e.max, p) : p;
        e.has_bounds = true;
    }

    void error(uint64_t number, const std::string& what) {
        if (out_.errors.size() < kMaxErrors)
            out_.errors.push_back("line " + std::to_string(number) + ": " + what);
        else
            ++dropped_;
    }

    static constexpr size_t kNone = static_cast<size_t>(-1);
    ObjInspection& out_;
    std::map<std::pair<std::string, std::string>, size_t> index_;
    size_t current_ = kNone;
    uint64_t dropped_ = 0;
    std::vector<std::string_view> words_;
};

}  // namespace

std::optional<ObjInspection> inspect_obj(const ByteSource& source, std::string& error) {
    ObjInspection out;
    ObjReader reader(out);
    if (!scan_lines(
            source, [&](std::string_view line, uint64_t number) { reader.line(line, number); },
            [&](uint64_t number) { reader.overlong(number); }, error))
        return std::nullopt;
    reader.finish();
    return out;
}

}  // namespace shrt
