// What the files of lint's checks share: the LintCollector, where each finding is kept when
// its check is enabled, with the severity the policy gives it, and the wording of numbers
// and shears.
#pragma once

#include <cmath>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "math/decompose.hpp"
#include "ops/lint_checks.hpp"
#include "text/number_text.hpp"

namespace shrt {

class LintCollector {
public:
    LintCollector(const LintPolicy& policy, std::vector<Finding>& out) : policy_(policy), out_(out) {}
    bool enabled(std::string_view id) const { return policy_.is_enabled(id); }
    double shear_tolerance() const { return policy_.shear_tolerance; }
    // A collector with the same policy into `findings`, for a block of work on a thread.
    LintCollector for_block(std::vector<Finding>& findings) const { return LintCollector(policy_, findings); }
    // The blocks' findings, in order, after those collected so far: moved once into room
    // made for all of them, rather than into a vector that grows by copying.
    void take(std::vector<std::vector<Finding>>& blocks) {
        size_t total = out_.size();
        for (const std::vector<Finding>& b : blocks) total += b.size();
        out_.reserve(total);
        for (std::vector<Finding>& b : blocks) {
            out_.insert(out_.end(), std::make_move_iterator(b.begin()), std::make_move_iterator(b.end()));
            b = {};
        }
    }
    void add(std::string_view id, std::string location, std::string pointer, std::string message, std::string fix = {}) {
        int i = check_index(id);
        if (i < 0 || !policy_.enabled[i]) return;
        push(id, policy_.severity[i], location, pointer, message, fix);
    }
    // For a check whose findings differ in severity (skin-bind-matrix): `severity` unless
    // the policy set the check's own (--severity ID=LEVEL, the config), which then holds
    // for all of them.
    void add(std::string_view id, Severity severity, std::string location, std::string pointer, std::string message,
             std::string fix = {}) {
        int i = check_index(id);
        if (i < 0 || !policy_.enabled[i]) return;
        push(id, policy_.severity_set[i] ? policy_.severity[i] : severity, location, pointer, message, fix);
    }

private:
    void push(std::string_view id, Severity severity, std::string& location, std::string& pointer, std::string& message,
              std::string& fix) {
        out_.push_back({std::string(id), severity, std::move(message), std::move(location), std::move(pointer),
                        std::move(fix)});
    }

    const LintPolicy& policy_;
    std::vector<Finding>& out_;
};

// A number in a finding's message: six significant digits, enough to tell values apart
// without the noise of the last bits.
inline std::string finding_number(double v) { return format_significant(v, 6); }

// "shear xz=0.5": the largest of the three, for a message.
inline std::string largest_shear(const Shear& h) {
    const char* name = "xy";
    double v = h.xy;
    if (std::fabs(h.xz) > std::fabs(v)) name = "xz", v = h.xz;
    if (std::fabs(h.yz) > std::fabs(v)) name = "yz", v = h.yz;
    return std::string("shear ") + name + "=" + finding_number(v);
}

}  // namespace shrt
