// Where the checks of one document put their findings: only enabled checks, each at the
// severity the policy gives it. Shared by the files that hold lint's checks.
#pragma once

#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "ops/lint_checks.hpp"

namespace shrt {

class LintCollector {
public:
    LintCollector(const LintPolicy& policy, std::vector<Finding>& out) : policy_(policy), out_(out) {}
    bool enabled(std::string_view id) const { return policy_.is_enabled(id); }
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
        out_.push_back({std::string(id), policy_.severity[i], std::move(message), std::move(location), std::move(pointer),
                        std::move(fix)});
    }

private:
    const LintPolicy& policy_;
    std::vector<Finding>& out_;
};

}  // namespace shrt
