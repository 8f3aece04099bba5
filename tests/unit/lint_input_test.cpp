// lint of nodes scanned from the text (ops/lint_input) against lint of the parsed tree:
// the same findings, field for field, scanned and checked on one thread and on two (the
// nodes in blocks of 4,096, so that 20,000 make several), for the test scenes and
// for documents that take each way (a repeated key, a number the scanner leaves to the
// parser), and the same error for a document that is not valid.
#include <gtest/gtest.h>


#include "ops/lint_checks.hpp"
#include "ops/lint_input.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

std::vector<std::string> fields(const std::vector<Finding>& findings) {
    std::vector<std::string> out;
    for (const Finding& f : findings)
        out.push_back(f.id + "|" + std::string(severity_name(f.severity)) + "|" + f.location + "|" + f.pointer + "|" +
                      f.message + "|" + f.fix);
    return out;
}

std::vector<std::string> from_tree(const std::string& text) {
    std::string error;
    std::optional<Document> doc = load_document_from(memory_source(text), "t.gltf", ".", LoadOptions{}, error);
    EXPECT_TRUE(doc) << error;
    return doc ? fields(lint_document(*doc, LintPolicy())) : std::vector<std::string>{};
}

// Whether the nodes were scanned from the text (doc.json's "nodes" left null).
bool scanned(const std::string& text, unsigned threads = 1) {
    std::string error;
    std::optional<LintInput> in = load_for_lint(memory_source(text), "t.gltf", ".", LoadOptions{}, threads, error);
    EXPECT_TRUE(in) << error;
    return in && in->doc.json.contains("nodes") && in->doc.json["nodes"].is_null();
}

void expect_same_findings(const std::string& text, const std::string& what) {
    const std::vector<std::string> tree = from_tree(text);
    for (unsigned threads : {1u, 2u}) {
        std::string error;
        std::optional<LintInput> in = load_for_lint(memory_source(text), "t.gltf", ".", LoadOptions{}, threads, error);
        ASSERT_TRUE(in) << what << ": " << error;
        EXPECT_EQ(fields(lint_document(in->doc, in->nodes, LintPolicy(), threads)), tree)
            << what << ", " << threads << " threads";
    }
}

TEST(LintInput, TestScenesGiveTheTreesFindings) {
    for (const auto& [path, text] : test::files_in(SHRT_TEST_DATA_DIR, ".gltf")) {
        EXPECT_TRUE(scanned(text)) << path;
        expect_same_findings(text, path.string());
    }
}

// Enough nodes for the scan to read the array on two threads (over 1 MiB of text), with
// every kind of transform lint tells apart, in a random forest.
std::string many_nodes(uint64_t seed) {
    test::Random random(seed);
    std::string nodes;
    const int n = 20000;
    std::vector<std::vector<int>> children(n);
    for (int i = 1; i < n; ++i) children[random.integer(std::max(0, i - 50), i - 1)].push_back(i);
    for (int i = 0; i < n; ++i) {
        if (i) nodes += ",\n";
        nodes += "{\"name\": \"n" + std::to_string(i) + "\"";
        auto number = [&] { return std::to_string(random.uniform(-2, 2)); };
        switch (random.integer(0, 6)) {
            case 0: break;
            case 1:
                nodes += ", \"matrix\": [";
                // 1 on the diagonal, 0 0 0 in the bottom row (column-major), random elsewhere
                for (int k = 0; k < 16; ++k)
                    nodes += (k ? ", " : "") + (k % 5 == 0 ? std::string("1") : k < 12 && k % 4 == 3 ? "0" : number());
                nodes += "]";
                break;
            case 2: nodes += ", \"scale\": [" + number() + ", 1, " + number() + "]"; break;
            case 3: nodes += ", \"rotation\": [0, 0.7071067811865476, 0, 0.7071067811865476], \"translation\": [1, 2, 3]"; break;
            case 4: nodes += ", \"rotation\": [0, 0, 0, 1.5], \"skin\": 0"; break;
            case 5: nodes += ", \"matrix\": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], \"scale\": [1, 1, 1]"; break;
            default: nodes += ", \"scale\": [1, 0, 1], \"translation\": [\"x\", 0, 0]"; break;
        }
        if (!children[i].empty()) {
            nodes += ", \"children\": [";
            for (size_t k = 0; k < children[i].size(); ++k) nodes += (k ? ", " : "") + std::to_string(children[i][k]);
            nodes += "]";
        }
        nodes += "}";
    }
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
        "animations": [{"channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}], "samplers": []}],
        "nodes": [)" + nodes + "]}";
}

TEST(LintInput, ManyNodesOnTwoThreadsGiveTheTreesFindings) {
    for (uint64_t seed : {1, 2}) {
        const std::string text = many_nodes(seed);
        ASSERT_GT(text.size(), size_t{1} << 20);
        EXPECT_TRUE(scanned(text, 2)) << test::seed_note(seed);
        expect_same_findings(text, test::seed_note(seed));
    }
}

TEST(LintInput, ARepeatedKeyGoesToTheParser) {
    const std::string text = R"({"asset": {"version": "2.0"},
        "nodes": [{"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}],
        "nodes": [{"scale": [1, 2, 3], "name": "a", "name": "b"}]})";
    EXPECT_FALSE(scanned(text));
    expect_same_findings(text, "repeated nodes");
}

TEST(LintInput, ANumberTheScannerLeavesToTheParserGoesToTheParser) {
    const std::string text = R"({"asset": {"version": "2.0"}, "nodes": [{"children": [18446744073709551616]}, {"scale": [2, 1, 1]}]})";
    EXPECT_FALSE(scanned(text));
    expect_same_findings(text, "children beyond 64 bits");
}

TEST(LintInput, AnInvalidDocumentGivesTheParsersError) {
    for (const std::string text : {R"({"asset": {"version": "2.0"}, "nodes": [{}])", R"({"asset": {"version": "1.0"}, "nodes": []})",
                                   R"({"nodes": []})"}) {
        std::string tree_error, error;
        EXPECT_FALSE(load_document_from(memory_source(text), "t.gltf", ".", LoadOptions{}, tree_error));
        EXPECT_FALSE(load_for_lint(memory_source(text), "t.gltf", ".", LoadOptions{}, 1, error));
        EXPECT_EQ(error, tree_error) << text;
    }
}

}  // namespace
}  // namespace shrt
