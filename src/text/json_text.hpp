// JSON output with numbers in their shortest round-trip form.
//
// nlohmann::json builds the documents, but its serializer (Grisu2) is not always
// shortest: it writes 4.1752050594835004e+78 for 4.1752050594835e+78, and 1.0 for 1.
// std::to_chars is (tests/unit/json_text_test.cpp shows both).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace shrt {

// Reports write -0 as 0; documents keep what they read.
enum class JsonZero { unsigned_zero, keep_sign };

// indent < 0: one line. Otherwise objects and arrays of containers break across lines,
// and arrays of plain values stay on one line: "translation": [1, 2, 3].
// Non-finite numbers are written as null.
std::string dump_json(const nlohmann::ordered_json& value, int indent = -1, JsonZero zero = JsonZero::unsigned_zero);

// The same for an object with some of its members replaced: each member named in
// `replaced` is written as the value given there, or as its JSON text when that is given
// (left out when neither is; added at the end when the object lacks it). A writer changes
// a few members of a large document this way without copying it.
struct JsonReplacement {
    std::string key;
    const nlohmann::ordered_json* value = nullptr;
    std::optional<std::string_view> text;  // written as it is, instead of `value`
};
using JsonReplacements = std::vector<JsonReplacement>;
std::string dump_json(const nlohmann::ordered_json& object, const JsonReplacements& replaced, int indent, JsonZero zero);

// The same written in pieces, the members given as text referred to rather than copied in:
// a bake's 25 MB of edited nodes are written from where they are. The texts given must
// outlive the pieces. With `threads` > 1, long arrays among the object's members are
// written in parts on up to that many threads (a bake's 50,000 accessors, bufferViews and
// meshes); the text is the same.
struct JsonPieces {
    static constexpr size_t kNoPart = static_cast<size_t>(-1);
    struct Cut {
        size_t at;                // where in `text` a given text or a part goes
        std::string_view given;   // a given text, or
        size_t part = kNoPart;    // parts[part]
    };
    std::string text;  // all but the given texts and the parts
    std::vector<std::string> parts;
    std::vector<Cut> cuts;

    std::vector<std::string_view> pieces() const;  // in order, views of `text`, the parts and the given (none empty)
    size_t size() const;
};
JsonPieces dump_json_pieces(const nlohmann::ordered_json& object, const JsonReplacements& replaced, int indent,
                            JsonZero zero, unsigned threads = 1);

}  // namespace shrt
