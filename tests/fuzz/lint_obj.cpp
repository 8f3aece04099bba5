// Fuzz target: the OBJ scanner of `shrt lint` (ops/lint_obj.cpp) over bytes in memory,
// with every check on, and its findings rendered as the text, JSON and SARIF reports.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "ops/lint_checks.hpp"
#include "report/lint_output.hpp"
#include "text/json_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace shrt;
    static const LintPolicy policy = [] {
        LintPolicy p;
        p.enabled.assign(p.enabled.size(), true);
        return p;
    }();
    std::shared_ptr<ByteSource> source = memory_source(fuzz::bytes_of(data, size));
    std::string error;
    std::vector<LintedFile> files{{"fuzz.obj", lint_obj(*source, policy, error), ""}};
    if (!error.empty() && !files[0].findings.empty()) fuzz::invariant_failed("findings for an unreadable file");
    (void)lint_text(files[0]);
    (void)dump_json(lint_json(files), 2);
    (void)dump_json(lint_sarif(files), 2);
    return 0;
}
