// The quick JSON parser against nlohmann's: wherever it gives a value, nlohmann gives the
// same one (same types, same key order, same bits), and it reads glTF as shrt's
// generators and other tools write it, so the quick path is the one taken.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "text/json_parse.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// Types and bits included: 1, 1u and 1.0 differ, -0.0 and 0.0 differ.
std::string exact(const json& v) {
    switch (v.type()) {
        case json::value_t::object: {
            std::string s = "{";
            for (auto it = v.begin(); it != v.end(); ++it) s += json(it.key()).dump() + ":" + exact(it.value()) + ",";
            return s + "}";
        }
        case json::value_t::array: {
            std::string s = "[";
            for (const json& item : v) s += exact(item) + ",";
            return s + "]";
        }
        case json::value_t::number_float: {
            const double d = v.get<double>();
            uint64_t bits;
            std::memcpy(&bits, &d, 8);
            return "f" + std::to_string(bits);
        }
        case json::value_t::number_unsigned: return "u" + std::to_string(v.get<uint64_t>());
        case json::value_t::number_integer: return "i" + std::to_string(v.get<int64_t>());
        default: return v.dump();
    }
}

// "declined", or what both parsers made of `text` (a failure when they differ).
std::string compare(const std::string& text) {
    std::optional<json> quick = parse_json_quickly(text);
    if (!quick) return "declined";
    json full;
    try {
        full = json::parse(text);
    } catch (const json::exception& e) {
        ADD_FAILURE() << "quick parser accepted what nlohmann refuses (" << e.what() << "): " << text;
        return "accepted invalid";
    }
    EXPECT_EQ(exact(*quick), exact(full)) << text;
    return "parsed";
}

TEST(JsonParse, ReadsWhatNlohmannReadsTheSame) {
    const std::vector<std::string> valid = {
        R"({})", R"([])", " \t\r\n{ \"a\" : [ 1 , 2 ] } \n", R"({"a":{"b":{"c":[[],[{}]]}}})",
        R"({"s":"plain","e":"a\"b\\c\/d\b\f\n\r\t","utf8":"é☃😀","empty":""})",
        R"(["\u00e9\u2603\ud83d\ude00\u0000z", "\u0041"])",
        R"([0, -0, 1, -1, 18446744073709551615, -9223372036854775808, 9223372036854775807])",
        R"([0.0, -0.0, 1.5, -2e-3, 1E+2, 0e5, 2.5e-310, 4e-324, 1.7976931348623157e308, 0.1, 1e-7, 9e15])",
        R"([true, false, null, "x", {"k": null}])", R"("top-level string")", "42", R"({"b":1,"a":2,"c":3})",
    };
    for (const std::string& text : valid) EXPECT_EQ(compare(text), "parsed") << text;
}

TEST(JsonParse, DeclinesWhatItLeavesToNlohmann) {
    const std::vector<std::string> declined = {
        R"({"a":1,"a":2})",                 // repeated key: nlohmann keeps the first place, the last value
        R"(["\udc00"])", R"(["\ud83d"])", R"(["\ud83dx"])", R"(["\u12"])",  // lone surrogates, short escapes
        R"([18446744073709551616])",         // past uint64: nlohmann makes it a double
        R"([-9223372036854775809])",         // past int64
        R"([1e400])", R"([1e-400])",         // out of double range
        "[\"\x80\"]", "[\"\xC0\xAF\"]", "[\"\xED\xA0\x80\"]", "[\"\xF4\x90\x80\x80\"]",  // not UTF-8
        "[\"a\nb\"]",                        // control character in a string
        R"([01])", R"([1.])", R"([.5])", R"([+1])", R"([1e])", R"([-])", R"([tru])", R"([1,])", R"({"a"})",
        R"({"a":1,})", R"({1:2})", R"([1] x)", "", "   ",
    };
    for (const std::string& text : declined) EXPECT_EQ(compare(text), "declined") << text;
}

// As deep as the loader allows, and no deeper: it then leaves the message to the loader.
TEST(JsonParse, DeclinesNestingDeeperThanTheLoaderAllows) {
    auto nested = [](int levels) { return std::string(levels, '[') + std::string(levels, ']'); };
    EXPECT_EQ(compare(nested(kQuickParseMaxDepth)), "parsed");
    EXPECT_EQ(compare(nested(kQuickParseMaxDepth + 1)), "declined");
    EXPECT_EQ(compare("{\"a\":" + nested(kQuickParseMaxDepth - 1) + "}"), "parsed");
    EXPECT_EQ(compare("{\"a\":" + nested(kQuickParseMaxDepth) + "}"), "declined");
}

// Every test scene of the repository takes the quick path, odd-values.gltf (escapes,
// the largest and smallest doubles, -0) too, and reads as nlohmann reads it.
TEST(JsonParse, ReadsTheTestScenes) {
    size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(SHRT_TEST_DATA_DIR)) {
        if (entry.path().extension() != ".gltf") continue;
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), {});
        EXPECT_EQ(compare(text), "parsed") << entry.path();
        ++files;
    }
    EXPECT_GE(files, 9u);
}

// One or two bytes of a valid document replaced, at every place, by bytes that matter to
// JSON: the quick parser never accepts what nlohmann refuses, nor reads anything
// differently. Seed 42, printed with every failing text.
TEST(JsonParse, AgreesWithNlohmannOnDamagedText) {
    const std::string base = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"name": "né☃", )"
                             R"("children": [1], "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1.5, -2e-3, 0, 1]}, )"
                             R"({"translation": [1, 2, 3], "rotation": [0, 0, 0, 1], "scale": [2, 2, 2], "extras": null}, )"
                             R"(true, false, -0, 12345678901234567890]})";
    const char replacements[] = {'"', '\\', ',', ':', '[', ']', '{', '}', '-', '+', '.', 'e', '0', '9',
                                 ' ', 'u', 'n', 't', '\x80', '\xE2', '\n', '\0'};
    uint64_t state = 42;
    auto next = [&state] { return (state = state * 6364136223846793005ull + 1442695040888963407ull) >> 33; };
    size_t parsed = 0;
    for (size_t at = 0; at < base.size(); ++at)
        for (char c : replacements) {
            std::string text = base;
            text[at] = c;
            if (next() % 4 == 0) text[next() % text.size()] = replacements[next() % sizeof replacements];
            parsed += compare(text) == "parsed";
            if (::testing::Test::HasFailure()) {
                ADD_FAILURE() << "seed 42, byte " << at;
                return;
            }
        }
    EXPECT_GT(parsed, 1000u);  // the damage often leaves valid JSON: those cases were compared
}

}  // namespace
}  // namespace shrt
