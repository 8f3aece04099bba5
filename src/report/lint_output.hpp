// shrt lint output: text, JSON, SARIF 2.1.0 and GitHub workflow annotations.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ops/lint_checks.hpp"

namespace shrt {

struct LintedFile {
    std::string file;
    std::vector<Finding> findings;
    // Why the file could not be read or parsed (it then has no findings): not a finding,
    // which --fail-on and --disable would rule, but a failure of the run (exit 3).
    std::string unreadable;
};

struct LintSummary {
    size_t files = 0, unreadable = 0, errors = 0, warnings = 0, infos = 0;
};

LintSummary summarize(const std::vector<LintedFile>& files);

// "FILE: node 3 "Wheel.L": error matrix-not-trs: MESSAGE (fix: COMMAND)", one a line.
std::string lint_text(const LintedFile& file);
std::string lint_text_summary(const LintSummary& summary);  // "3 files (1 unreadable): 2 errors, ..."


// "::error file=FILE,title=ID::LOCATION: MESSAGE"
std::string lint_github(const LintedFile& file);

nlohmann::ordered_json lint_json(const std::vector<LintedFile>& files);
nlohmann::ordered_json lint_sarif(const std::vector<LintedFile>& files);

}  // namespace shrt
