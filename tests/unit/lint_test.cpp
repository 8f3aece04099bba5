// One small asset per check, triggering exactly that finding; a clean asset triggering
// none; the two cases glTF-Validator's norm comparison misses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "gltf/uri.hpp"
#include "ops/lint_checks.hpp"
#include "report/lint_output.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

std::string floats(std::initializer_list<float> values) {
    std::string bytes;
    for (float v : values) {
        char b[4];
        std::memcpy(b, &v, 4);
        bytes.append(b, 4);
    }
    return bytes;
}

// A document with the given nodes and, optionally, one primitive whose attributes are
// float accessors over one data-URI buffer.
json asset(json nodes, std::vector<std::pair<std::string, std::pair<std::string, std::string>>> attributes = {}) {
    json doc = {{"asset", {{"version", "2.0"}}}, {"nodes", std::move(nodes)}};
    if (attributes.empty()) return doc;
    std::string bin;
    json views = json::array(), accessors = json::array(), attrs = json::object();
    for (auto& [semantic, data] : attributes) {
        const auto& [type, bytes] = data;
        int comps = type == "VEC4" ? 4 : 3;
        views.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}});
        accessors.push_back({{"bufferView", views.size() - 1}, {"componentType", 5126},
                             {"count", bytes.size() / (4 * comps)}, {"type", type}});
        attrs[semantic] = accessors.size() - 1;
        bin += bytes;
    }
    doc["buffers"] = {{{"uri", "data:application/octet-stream;base64," + encode_base64(bin)}, {"byteLength", bin.size()}}};
    doc["bufferViews"] = views;
    doc["accessors"] = accessors;
    doc["meshes"] = {{{"primitives", {{{"attributes", attrs}}}}}};
    return doc;
}

std::vector<Finding> lint_json(const json& j, const LintPolicy& policy = LintPolicy()) {
    std::string error;
    std::optional<Document> doc = load_document_from(memory_source(j.dump()), "t.gltf", ".", LoadOptions{}, error);
    EXPECT_TRUE(doc) << error;
    return doc ? lint_document(*doc, policy) : std::vector<Finding>{};
}

std::vector<std::string> ids(const std::vector<Finding>& findings) {
    std::vector<std::string> out;
    for (const Finding& f : findings) out.push_back(f.id);
    return out;
}

json matrix(std::initializer_list<double> m) { return json(std::vector<double>(m)); }

json one_node() { return json::array({json::object()}); }

TEST(Lint, CleanAssetHasNoFinding) {
    json doc = asset({{{"translation", {1.0, 2.0, 3.0}}, {"rotation", {0.0, 0.0, 0.0, 1.0}}, {"scale", {2.0, 2.0, 2.0}}}},
                     {{"POSITION", {"VEC3", floats({0, 0, 0, 1, 0, 0, 0, 1, 0})}},
                      {"NORMAL", {"VEC3", floats({0, 0, 1, 0, 0, 1, 0, 0, 1})}},
                      {"TANGENT", {"VEC4", floats({1, 0, 0, 1, 1, 0, 0, -1, 1, 0, 0, 1})}}});
    EXPECT_EQ(ids(lint_json(doc)), std::vector<std::string>{});
}

struct Case {
    const char* id;
    json doc;
};

TEST(Lint, EachCheckFindsExactlyItsProblem) {
    std::vector<Case> cases = {
        {"matrix-not-trs", asset({{{"matrix", matrix({1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})}}})},
        {"non-affine-matrix", asset({{{"matrix", matrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1})}}})},
        {"matrix-and-trs",
         asset({{{"matrix", matrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1})}, {"translation", {1.0, 0.0, 0.0}}}})},
        {"animated-node-matrix", [] {
             json d = asset({{{"matrix", matrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1})}}});
             // One key: time 0, translation (1, 0, 0).
             const std::string bin = floats({0, 1, 0, 0});
             d["buffers"] = {{{"byteLength", 16}, {"uri", "data:application/octet-stream;base64," + encode_base64(bin)}}};
             d["bufferViews"] = {{{"buffer", 0}, {"byteLength", 16}}};
             d["accessors"] = {{{"bufferView", 0}, {"componentType", 5126}, {"count", 1}, {"type", "SCALAR"}},
                               {{"bufferView", 0}, {"byteOffset", 4}, {"componentType", 5126}, {"count", 1}, {"type", "VEC3"}}};
             d["animations"] = {{{"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}},
                                 {"samplers", {{{"input", 0}, {"output", 1}}}}}};
             return json::parse(d.dump());  // integers unsigned, as a file's
         }()},
        {"non-unit-quaternion", asset({{{"rotation", {0.0, 0.0, 0.0, 0.9}}}})},
        {"non-finite", asset(one_node(), {{"POSITION", {"VEC3", floats({0, 0, 0, NAN, 0, 0, 0, 1, 0})}}})},
        {"node-graph", asset({{{"children", {1}}}, {{"children", {0}}}})},
        {"invalid-tangent-w", asset(one_node(), {{"TANGENT", {"VEC4", floats({1, 0, 0, 1, 1, 0, 0, 0.5})}}})},
        {"invalid-transform", asset({{{"scale", {1.0, 1.0}}}})},
        {"invalid-accessor", [] {
             json d = asset(one_node(), {{"POSITION", {"VEC3", floats({0, 0, 0})}}});
             d["accessors"][0]["count"] = 4000000000LL;
             return d;
         }()},
        {"non-unit-normal", asset(one_node(), {{"NORMAL", {"VEC3", floats({0, 0, 1, 0, 0, 0.5})}}})},
        {"reflection", asset({{{"scale", {1.0, 1.0, -1.0}}}})},
        {"singular-transform", asset({{{"scale", {1.0, 0.0, 1.0}}}})},
        {"skinned-node-transform", [] {
             json d = asset(json::array({{{"skin", 0}, {"translation", {1.0, 0.0, 0.0}}}, json::object()}));
             d["skins"] = {{{"joints", {1}}}};
             return d;
         }()},
        {"world-shear", asset({{{"scale", {1.0, 2.0, 1.0}}, {"children", {1}}},
                               {{"rotation", {0.0, 0.0, 0.3826834323650898, 0.9238795325112867}}}})},
        {"identity-matrix", asset({{{"matrix", matrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})}}})},
        {"gimbal-lock", asset({{{"rotation", {0.0, 0.7071067811865476, 0.0, 0.7071067811865476}}}})},
    };
    for (const Case& c : cases) {
        std::vector<Finding> f = lint_json(c.doc);
        std::vector<std::string> found = ids(f);
        // world-shear comes with the parent's non-uniform-scale; that one is expected.
        std::erase(found, std::string("non-uniform-scale"));
        found.erase(std::unique(found.begin(), found.end()), found.end());  // a cycle of two: two lines
        EXPECT_EQ(found, std::vector<std::string>{c.id}) << c.id << ": " << (f.empty() ? "" : f[0].message);
    }
    EXPECT_EQ(ids(lint_json(asset({{{"scale", {1.0, 2.0, 1.0}}}}))), std::vector<std::string>{"non-uniform-scale"});
}

// A matrix whose third column nearly lies in the plane of the other two (CONVENTIONS §3.5):
// singular, with a scale that is small but not zero, and not TRS either, since that scale
// comes with shears of 2e13 and 3e13 (set to zero, it would hide the shear).
TEST(Lint, NearlySingularMatrixIsSingularAndSheared) {
    std::vector<Finding> f = lint_json(asset({{{"matrix", matrix({2, 0, 0, 0, 0, 3, 0, 0, 2, 3, 1e-13, 0, 5, 6, 7, 1})}}}));
    ASSERT_EQ(ids(f), (std::vector<std::string>{"matrix-not-trs", "singular-transform"}));
    EXPECT_EQ(f[0].message, "shear yz=3e+13 exceeds 1e-06");
    EXPECT_EQ(f[1].message, "scale 2 3 1e-13 has one below 1e-12 × the largest");
    // A zero scale is named as one.
    f = lint_json(asset({{{"scale", {1.0, 0.0, 1.0}}}}));
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].message, "scale 1 0 1 has a zero");
}

TEST(Lint, MessagesCarryTheMeasuredValue) {
    std::vector<Finding> f = lint_json(asset({{{"name", "Wheel.L"},
                                               {"matrix", matrix({1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})}}}));
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].location, "nodes[0] \"Wheel.L\"");
    EXPECT_EQ(f[0].message, "shear xy=0.5 exceeds 1e-06");
    EXPECT_EQ(f[0].fix, "shrt rewrite --shear split");
    EXPECT_EQ(f[0].pointer, "/nodes/0/matrix");
}

// glTF-Validator compares norms at float precision: it misses a 0.5 shear next to a
// translation of 100, and a 2e-5 shear. An element-wise exact decomposition does not.
TEST(Lint, CatchesWhatTheValidatorMisses) {
    json with_translation = asset({{{"matrix", matrix({1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 100, 0, 0, 1})}}});
    json tiny = asset({{{"matrix", matrix({1, 0, 0, 0, 2e-5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})}}});
    EXPECT_EQ(ids(lint_json(with_translation)), std::vector<std::string>{"matrix-not-trs"});
    std::vector<Finding> f = lint_json(tiny);
    ASSERT_EQ(ids(f), std::vector<std::string>{"matrix-not-trs"});
    EXPECT_EQ(f[0].message, "shear xy=2e-05 exceeds 1e-06");
}

TEST(Lint, PolicyDisablesAndRetunes) {
    json doc = asset({{{"scale", {1.0, 1.0, -1.0}}}});
    LintPolicy off;
    off.enabled[check_index("reflection")] = false;
    EXPECT_TRUE(lint_json(doc, off).empty());
    EXPECT_FALSE(off.is_enabled("reflection"));
    EXPECT_EQ(check_index("no-such-check"), -1);
    LintPolicy severe;
    severe.severity[check_index("reflection")] = Severity::error;
    EXPECT_EQ(lint_json(doc, severe).at(0).severity, Severity::error);
    LintPolicy loose;
    loose.shear_tolerance = 1e-4;
    EXPECT_TRUE(lint_json(asset({{{"matrix", matrix({1, 0, 0, 0, 2e-5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})}}}), loose).empty());
}

std::vector<Finding> lint_obj_text(const std::string& text) {
    std::string error;
    std::vector<Finding> f = lint_obj(*memory_source(text), LintPolicy(), error);
    EXPECT_EQ(error, "");
    return f;
}

TEST(Lint, ObjChecks) {
    std::string obj = "# comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 2\nvt 0 0\n"
                      "f 1/1/1 2/1/1 3/1/2\nf -1 -2 -3\nf 1 2 9\nf 0 1 2\nf 1//3 2//1 3//1\nv 1 nan 0\nf 1 2\nv a b c\n";
    std::vector<Finding> f = lint_obj_text(obj);
    std::vector<std::string> lines;
    for (const Finding& x : f) lines.push_back(x.location + " " + x.id + ": " + x.message);
    EXPECT_EQ(lines, (std::vector<std::string>{
                         "line 6 non-unit-normal: normal length 2 is off 1 by more than 0.001",
                         "line 11 index-out-of-range: vertex index 0 (OBJ counts from 1)",
                         "line 13 non-finite: v holds nan",
                         "line 14 malformed-line: f: too few vertices",
                         "line 15 malformed-line: v: 'a' is not a number",
                         "line 10 index-out-of-range: vertex index 9 past the 5 in the file",  // bad v lines count too
                         "line 12 index-out-of-range: normal index 3 past the 2 in the file",
                     }));
}

TEST(Lint, ObjBadVertexStillCountsAndManyForwardReferencesAreSummed) {
    std::vector<Finding> f = lint_obj_text("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].id, "non-finite");  // and no index-out-of-range for index 3
    std::string many = "v 0 0 0\n";
    for (int i = 0; i < 30; ++i) many += "f 1 1 " + std::to_string(100 + i) + "\n";
    std::vector<Finding> g = lint_obj_text(many);
    ASSERT_EQ(g.size(), 21u);
    EXPECT_EQ(g.back().message, "up to 10 more vertex references past the end (largest index 129, 1 in the file)");
}

TEST(Lint, ObjLineLongerThan16MiBIsReportedNotKept) {
    std::string obj = "v 0 0 0\n# " + std::string(17 << 20, 'x') + "\nv 1 0 0\n";
    std::vector<Finding> f = lint_obj_text(obj);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].location, "line 2");
    EXPECT_EQ(f[0].message, "line: longer than 16 MiB");
}

// Text that is not OBJ is unreadable, not a clean file: UTF-16 would otherwise lint clean
// (no statement is recognised), and a NUL byte would end up inside a message.
TEST(Lint, ObjThatIsNotTextIsUnreadable) {
    using namespace std::string_literals;
    std::string error;
    EXPECT_TRUE(lint_obj(*memory_source("\xFF\xFEv\0 \0001\0"s), LintPolicy(), error).empty());
    EXPECT_EQ(error, "UTF-16 text (byte-order mark FF FE); OBJ must be ASCII or UTF-8");
    error.clear();
    EXPECT_TRUE(lint_obj(*memory_source("v 0 0 0\nv 1 0\0 0\nf 1 2 x\n"s), LintPolicy(), error).empty());
    EXPECT_EQ(error, "line 2: NUL byte: binary data, not OBJ text");
    error.clear();
    std::string far = "v 0 0 0\n" + std::string((1 << 20) + 5, '#') + "\n\n" + std::string(1, '\0');
    EXPECT_TRUE(lint_obj(*memory_source(far), LintPolicy(), error).empty());
    EXPECT_EQ(error, "line 4: NUL byte: binary data, not OBJ text");  // found in the second chunk read
}


// The UTF-8 byte-order mark is not part of the first statement, whose vertex still counts.
TEST(Lint, ObjWithUtf8ByteOrderMark) {
    EXPECT_TRUE(lint_obj_text("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").empty());
}

TEST(LintOutput, SarifHasTheRequiredMembers) {
    LintedFile file{"a.gltf", lint_json(asset({{{"scale", {1.0, 1.0, -1.0}}}})), ""};
    json sarif = json::parse(lint_sarif({file}).dump());
    EXPECT_EQ(sarif["version"], "2.1.0");
    EXPECT_TRUE(sarif["$schema"].is_string());
    const json& run = sarif["runs"][0];
    EXPECT_EQ(run["tool"]["driver"]["name"], "shrt");
    EXPECT_EQ(run["tool"]["driver"]["rules"].size(), all_checks().size());
    EXPECT_EQ(run["invocations"][0]["executionSuccessful"], true);
    EXPECT_FALSE(run["invocations"][0].contains("toolExecutionNotifications"));
    const json& result = run["results"][0];
    EXPECT_EQ(result["ruleId"], "reflection");
    EXPECT_EQ(result["level"], "warning");
    EXPECT_TRUE(result["message"]["text"].is_string());
    EXPECT_EQ(result["locations"][0]["physicalLocation"]["artifactLocation"]["uri"], "a.gltf");
}

// A file that cannot be read is no finding: no rule, result, line or annotation of its
// own; SARIF says the run failed, with a notification naming the file.
TEST(LintOutput, AnUnreadableFileIsAFailureOfTheRunNotAFinding) {
    LintedFile bad{"gone.gltf", {}, "cannot open: No such file or directory"};
    LintedFile good{"a.gltf", {{"reflection", Severity::warning, "determinant -1", "node 1", "", ""}}, ""};
    EXPECT_EQ(lint_text(bad), "");
    EXPECT_EQ(lint_github(bad), "");
    const std::vector<LintedFile> files = {bad, good};
    EXPECT_EQ(lint_text_summary(summarize(files)), "2 files (1 unreadable): 0 errors, 1 warning, 0 info\n");
    EXPECT_EQ(lint_text_summary(summarize(std::vector<LintedFile>{good})), "1 file: 0 errors, 1 warning, 0 info\n");

    json doc = json::parse(shrt::lint_json(files).dump());
    EXPECT_EQ(doc["files"][0]["unreadable"], "cannot open: No such file or directory");
    EXPECT_EQ(doc["files"][0]["findings"].size(), 0u);
    EXPECT_FALSE(doc["files"][1].contains("unreadable"));
    EXPECT_EQ(doc["summary"]["unreadable"], 1);
    EXPECT_EQ(doc["summary"]["error"], 0);

    json run = json::parse(lint_sarif(files).dump())["runs"][0];
    for (const json& rule : run["tool"]["driver"]["rules"]) EXPECT_NE(rule["id"], "unreadable");
    ASSERT_EQ(run["results"].size(), 1u);
    EXPECT_EQ(run["results"][0]["ruleId"], "reflection");
    const json& invocation = run["invocations"][0];
    EXPECT_EQ(invocation["executionSuccessful"], false);
    ASSERT_EQ(invocation["toolExecutionNotifications"].size(), 1u);
    const json& note = invocation["toolExecutionNotifications"][0];
    EXPECT_EQ(note["level"], "error");
    EXPECT_EQ(note["message"]["text"], "cannot open: No such file or directory");
    EXPECT_EQ(note["locations"][0]["physicalLocation"]["artifactLocation"]["uri"], "gone.gltf");
}

TEST(LintOutput, GithubAnnotationsEscape) {
    LintedFile file{"dir,a:b.gltf", {{"reflection", Severity::warning, "50% off\nnext", "node 1", "", ""}}, ""};
    EXPECT_EQ(lint_github(file), "::warning file=dir%2Ca%3Ab.gltf,title=reflection::node 1: 50%25 off%0Anext\n");
}

}  // namespace
}  // namespace shrt
