// Fuzz target: matrix text (decompose's input), in both layouts; a parsed matrix must print
// and parse back to the same values, and decomposes as `shrt decompose` would.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "text/transform_json.hpp"
#include "text/json_text.hpp"
#include "text/matrix_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace shrt;
    const std::string text = fuzz::bytes_of(data, size);
    for (Layout layout : {Layout::column_major, Layout::row_major}) {
        MatrixParse parsed = parse_matrix(std::string_view(text), layout);
        if (!parsed.matrix) {
            if (parsed.error.empty()) fuzz::invariant_failed("a refused matrix without an error");
            continue;
        }
        // Equal values (format_matrix writes -0 as 0, as all text output does).
        MatrixParse again = parse_matrix(std::string_view(format_matrix(*parsed.matrix, layout)), layout);
        if (!again.matrix || *again.matrix != *parsed.matrix)
            fuzz::invariant_failed("format_matrix does not parse back to the same matrix");
        Convention convention;
        convention.orders = {Sequence{{0, 1, 2}}, Sequence{{2, 0, 2}}};
        TransformReport report = report_transform(*parsed.matrix, convention);
        (void)dump_json(transform_json(report, convention), 2);
    }
    return 0;
}
