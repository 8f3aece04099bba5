// The lint policy from --config FILE, then the command line (which wins): --fail-on,
// --enable, --disable, --severity ID=LEVEL, --shear-tolerance, --order.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ops/lint_checks.hpp"

namespace shrt {

struct LintPolicyArgs {
    std::string config;
    std::string fail_on;  // empty: from the config, else "error"
    std::vector<std::string> enable, disable, severity;
    std::optional<double> shear_tolerance;
    std::string order;
};

struct ResolvedLintPolicy {
    LintPolicy policy;
    std::optional<Severity> fail_on = Severity::error;  // nullopt: never
};

// nullopt with `error` set on a bad config file or an unknown check id (usage errors).
std::optional<ResolvedLintPolicy> resolve_lint_policy(const LintPolicyArgs& args, std::string& error);

}  // namespace shrt
