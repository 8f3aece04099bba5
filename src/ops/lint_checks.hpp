// shrt lint's checks (CLI.md, lint): stable ids, default severities, a finding per problem
// with the measured value in its message and the shrt command that fixes it, if any.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gltf/document.hpp"
#include "gltf/node_table.hpp"
#include "math/transform_record.hpp"

namespace shrt {

enum class Severity { info = 0, warning = 1, error = 2 };

std::string_view severity_name(Severity s);
std::optional<Severity> parse_severity(std::string_view name);

struct CheckInfo {
    std::string_view id;
    Severity severity;
    std::string_view summary;
    std::string_view validator_code;  // the glTF-Validator code it matches, or empty
};

// Every check, in the order of CLI.md's table.
const std::vector<CheckInfo>& all_checks();
int check_index(std::string_view id);  // index in all_checks(), -1 for an unknown id

struct Finding {
    std::string id;
    Severity severity = Severity::error;
    std::string message;
    std::string location;  // "nodes[3] \"Wheel.L\"", "accessor 2", or empty for the file
    std::string pointer;   // JSON pointer, e.g. "/nodes/3"
    std::string fix;       // e.g. "shrt rewrite --shear split"
};

struct LintPolicy {
    std::vector<bool> enabled;        // by index of all_checks()
    std::vector<Severity> severity;   // by index of all_checks()
    std::vector<bool> severity_set;   // by index: set by the user, not the check's default
    double shear_tolerance = 1e-6;
    Sequence order{{0, 1, 2}};
    LintPolicy();
    bool is_enabled(std::string_view id) const;
};

// The findings for one glTF document, in node then accessor order.
std::vector<Finding> lint_document(const Document& doc, const LintPolicy& policy);
// The same with its nodes read already: `nodes` is node_table_from_json(doc.json), and
// doc.json's own "nodes" is not read (ops/lint_input leaves it null). The nodes are
// checked in blocks on up to `threads` threads; the findings are the same on any number.
std::vector<Finding> lint_document(const Document& doc, const NodeTable& nodes, const LintPolicy& policy,
                                   unsigned threads = 1);

}  // namespace shrt

namespace shrt {

// Wavefront OBJ: non-finite, non-unit-normal, index-out-of-range (a face referring to a
// vertex, texture coordinate or normal that does not exist, or index 0) and malformed-line
// (a v, vt, vn or f statement that does not parse). Streams the file; memory stays flat.
// Bytes that are not OBJ text (UTF-16, a NUL byte) or that cannot be read set `error`
// (e.g. "line 2: NUL byte: binary data, not OBJ text"): the file is unreadable then.
std::vector<Finding> lint_obj(const ByteSource& source, const LintPolicy& policy, std::string& error);

}  // namespace shrt
