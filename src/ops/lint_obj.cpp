// OBJ checks of shrt lint, over a line scanner that keeps only counts in memory.
#include <algorithm>
#include <cmath>
#include <map>

#include "io/asset_kind.hpp"
#include "ops/lint_checks.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

constexpr uint64_t kChunk = 1 << 20;
constexpr size_t kMaxLine = 16 << 20;  // longer lines are reported, not held in memory
constexpr size_t kMaxFindingsPerCheck = 20;  // then one line says how many more

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

class ObjLinter {
public:
    ObjLinter(const LintPolicy& policy, std::vector<Finding>& out) : policy_(policy), out_(out) {}

    void line(std::string_view text, uint64_t number) {
        if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
        size_t hash = text.find('#');
        if (hash != std::string_view::npos) text = text.substr(0, hash);
        std::vector<std::string_view> t = tokens(text);
        if (t.empty()) return;
        std::string_view kind = t[0];
        if (kind == "v" || kind == "vn" || kind == "vt") {
            size_t min = kind == "vt" ? 1 : 3, max = kind == "v" ? 7 : (kind == "vt" ? 3 : 3);
            if (t.size() - 1 < min || t.size() - 1 > max) return malformed(number, kind, "wrong number of values");
            // Counted even when bad, so later indices still refer to the right statements.
            if (kind == "v") ++vertices_;
            if (kind == "vt") ++texcoords_;
            if (kind == "vn") ++normals_;
            double v[7];
            for (size_t i = 1; i < t.size(); ++i) {
                std::optional<double> d = parse_double(t[i]);
                if (!d) return malformed(number, kind, "'" + std::string(t[i]) + "' is not a number");
                v[i - 1] = *d;
                if (!std::isfinite(*d)) return add(number, "non-finite", std::string(kind) + " holds " + std::string(t[i]));
            }
            if (kind == "vn") {
                double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                if (std::fabs(len - 1.0) > 1e-3)
                    add(number, "non-unit-normal", "normal length " + format_significant(len, 6) + " is off 1 by more than 0.001");
            }
        } else if (kind == "f" || kind == "l" || kind == "p") {
            if (t.size() < (kind == "f" ? 4u : 2u)) return malformed(number, kind, "too few vertices");
            for (size_t i = 1; i < t.size(); ++i) reference(t[i], number, kind);
        }
    }

    void overlong(uint64_t number, size_t limit) {
        malformed(number, "line", "longer than " + std::to_string(limit >> 20) + " MiB");
    }

    void finish() {
        const uint64_t counts[3] = {vertices_, texcoords_, normals_};
        const char* names[3] = {"vertex", "texture coordinate", "normal"};
        for (const Forward& f : forward_)
            if (f.index > static_cast<int64_t>(counts[f.slot]))
                add(f.line, "index-out-of-range",
                    std::string(names[f.slot]) + " index " + std::to_string(f.index) + " past the " +
                        std::to_string(counts[f.slot]) + " in the file");
        for (size_t slot = 0; slot < 3; ++slot)
            if (unlisted_max_[slot] > static_cast<int64_t>(counts[slot]))
                add_raw("index-out-of-range", "",
                        "up to " + std::to_string(unlisted_[slot]) + " more " + names[slot] +
                            " references past the end (largest index " + std::to_string(unlisted_max_[slot]) + ", " +
                            std::to_string(counts[slot]) + " in the file)");
        for (auto& [id, extra] : overflow_)
            if (extra) add_raw(id, "", std::to_string(extra) + " more " + id + " findings not listed");
    }

private:
    void reference(std::string_view group, uint64_t number, std::string_view kind) {
        const uint64_t counts[3] = {vertices_, texcoords_, normals_};
        const char* names[3] = {"vertex", "texture coordinate", "normal"};
        size_t slot = 0, start = 0;
        for (size_t i = 0; i <= group.size(); ++i) {
            if (i < group.size() && group[i] != '/') continue;
            std::string_view part = group.substr(start, i - start);
            start = i + 1;
            if (slot > 2) return malformed(number, kind, "'" + std::string(group) + "' has more than three parts");
            if (part.empty()) {
                if (slot == 0) return malformed(number, kind, "'" + std::string(group) + "' has no vertex index");
                ++slot;
                continue;
            }
            int64_t index = 0;
            std::optional<double> d = parse_double(part);
            if (!d || *d != std::floor(*d) || std::fabs(*d) > 9e15)
                return malformed(number, kind, "'" + std::string(part) + "' is not an index");
            index = static_cast<int64_t>(*d);
            int64_t count = static_cast<int64_t>(counts[slot]);
            if (index > count) {
                // Absolute indices may name a vertex defined further down: decided at the end,
                // individually for the first few, by the largest index for the rest.
                if (forward_.size() < kMaxFindingsPerCheck)
                    forward_.push_back({slot, index, number});
                else
                    unlisted_max_[slot] = std::max(unlisted_max_[slot], index), ++unlisted_[slot];
            } else if (index == 0 || -index > count) {
                add(number, "index-out-of-range",
                    std::string(names[slot]) + " index " + std::to_string(index) +
                        (index == 0 ? " (OBJ counts from 1)" : " reaches before the first of " + std::to_string(count)));
            }
            ++slot;
        }
    }
    void malformed(uint64_t number, std::string_view kind, const std::string& why) {
        add(number, "malformed-line", std::string(kind) + ": " + why);
    }
    void add(uint64_t number, const char* id, std::string message) {
        add_raw(id, "line " + std::to_string(number), std::move(message));
    }
    void add_raw(const std::string& id, std::string location, std::string message) {
        int i = check_index(id);
        if (i < 0 || !policy_.enabled[i]) return;
        if (!location.empty() && listed_[id]++ >= kMaxFindingsPerCheck) {
            ++overflow_[id];
            return;
        }
        out_.push_back({id, policy_.severity[i], std::move(message), std::move(location), "", ""});
    }

    const LintPolicy& policy_;
    std::vector<Finding>& out_;
    struct Forward {
        size_t slot;
        int64_t index;
        uint64_t line;
    };
    std::vector<Forward> forward_;
    int64_t unlisted_max_[3] = {0, 0, 0};
    uint64_t unlisted_[3] = {0, 0, 0};
    uint64_t vertices_ = 0, texcoords_ = 0, normals_ = 0;
    std::map<std::string, size_t> listed_, overflow_;
};

}  // namespace

std::vector<Finding> lint_obj(const ByteSource& source, const LintPolicy& policy, std::string& error) {
    std::vector<Finding> findings;
    ObjLinter linter(policy, findings);
    std::string chunk, carry;
    uint64_t number = 0;
    bool too_long = false;  // the current line passed kMaxLine: skip to its end
    auto end_line = [&] {
        ++number;
        if (too_long)
            linter.overlong(number, kMaxLine);
        else
            linter.line(carry, number);
        carry.clear();
        too_long = false;
    };
    auto keep = [&](const std::string& from, size_t start, size_t count) {
        if (too_long) return;
        if (carry.size() + count > kMaxLine) {
            too_long = true;
            carry.clear();
            carry.shrink_to_fit();
            return;
        }
        carry.append(from, start, count);
    };
    // A NUL byte: binary data, or UTF-16 text without a byte-order mark.
    auto not_text = [&] {
        error = "line " + std::to_string(number + 1) + ": NUL byte: binary data, not OBJ text";
        return std::vector<Finding>{};
    };
    for (uint64_t at = 0; at < source.size(); at += kChunk) {
        if (!source.read(at, std::min(kChunk, source.size() - at), chunk, error)) return {};
        size_t start = 0;
        if (at == 0) {
            if (std::string_view bom = utf16_byte_order_mark(chunk); !bom.empty()) {
                error = "UTF-16 text (byte-order mark " + std::string(bom) + "); OBJ must be ASCII or UTF-8";
                return {};
            }
            if (chunk.rfind("\xEF\xBB\xBF", 0) == 0) start = 3;  // a UTF-8 byte-order mark is not a statement
        }
        // The chunk's first NUL, if any, lies in the line being read once a line ends after it.
        const size_t nul = chunk.find('\0', start);
        for (size_t nl = chunk.find('\n', start); nl != std::string::npos; nl = chunk.find('\n', start)) {
            if (nul < nl) return not_text();
            keep(chunk, start, nl - start);
            end_line();
            start = nl + 1;
        }
        if (nul != std::string::npos) return not_text();
        keep(chunk, start, chunk.size() - start);
    }
    if (!carry.empty() || too_long) end_line();
    linter.finish();
    return findings;
}

}  // namespace shrt
