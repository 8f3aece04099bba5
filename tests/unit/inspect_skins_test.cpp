// inspect --skins' reading of skins (ops/inspect_skins) and lint's skin checks
// (ops/lint_skins), on small documents built here whose numbers are exact in float.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "gltf/uri.hpp"
#include "ops/inspect_skins.hpp"
#include "ops/lint_checks.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

using Matrix = std::vector<float>;  // 16, column-major

Matrix translation(float x, float y, float z) { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1}; }

// Nodes "A" at (0,1,0) → "B" at (0,2,0) → "C" at (1,0,0) (world: (0,1,0), (0,3,0),
// (1,3,0)), one skin of `joints` with `matrices` as its inverse bind matrices (none: no
// accessor).
json skinned(json joints, const std::vector<Matrix>& matrices) {
    json doc = {{"asset", {{"version", "2.0"}}},
                {"scenes", {{{"nodes", {0}}}}},
                {"nodes",
                 {{{"name", "A"}, {"translation", {0.0, 1.0, 0.0}}, {"children", {1}}},
                  {{"name", "B"}, {"translation", {0.0, 2.0, 0.0}}, {"children", {2}}},
                  {{"translation", {1.0, 0.0, 0.0}}}}},
                {"skins", {{{"joints", std::move(joints)}}}}};
    if (matrices.empty()) return doc;
    std::string bin;
    for (const Matrix& m : matrices)
        for (float v : m) {
            char b[4];
            std::memcpy(b, &v, 4);
            bin.append(b, 4);
        }
    doc["buffers"] = {{{"uri", "data:application/octet-stream;base64," + encode_base64(bin)}, {"byteLength", bin.size()}}};
    doc["bufferViews"] = {{{"buffer", 0}, {"byteLength", bin.size()}}};
    doc["accessors"] = {{{"bufferView", 0}, {"componentType", 5126}, {"count", matrices.size()}, {"type", "MAT4"}}};
    doc["skins"][0]["inverseBindMatrices"] = 0;
    return doc;
}

Document load(const json& j) {
    std::string error;
    std::optional<Document> doc = load_document_from(memory_source(j.dump()), "t.gltf", ".", LoadOptions{}, error);
    EXPECT_TRUE(doc) << error;
    return doc ? std::move(*doc) : Document{};
}

SkinRead skins_of(const json& j) {
    const Document doc = load(j);
    return read_skins(doc, node_table_from_json(doc.json));
}

std::vector<std::string> messages(const SkinRead& r) {
    std::vector<std::string> out;
    for (const SkinError& e : r.errors) out.push_back(e.message);
    return out;
}

TEST(InspectSkins, ExactInversesHaveNoBindPoseError) {
    SkinRead r = skins_of(skinned({0, 1, 2}, {translation(0, -1, 0), translation(0, -3, 0), translation(-1, -3, 0)}));
    ASSERT_EQ(messages(r), std::vector<std::string>{});
    ASSERT_EQ(r.skins.size(), 1u);
    const Skin& s = r.skins[0];
    EXPECT_EQ(s.inverse_binds, 0);
    ASSERT_EQ(s.joints.size(), 3u);
    for (const SkinJoint& j : s.joints) EXPECT_EQ(j.bind_pose_error, 0.0) << j.joint;
    EXPECT_EQ(s.joints[2].node, 2);
    EXPECT_EQ(s.joints[1].name, std::optional<std::string>("B"));
    EXPECT_EQ(s.joints[2].name, std::nullopt);
    EXPECT_EQ(s.joints[2].world, glm::translate(mat4(1.0), vec3(1, 3, 0)));
    EXPECT_EQ(s.joints[2].inverse_bind, glm::translate(mat4(1.0), vec3(-1, -3, 0)));
}

TEST(InspectSkins, AMovedJointHasItsExactError) {
    // Against the reference T(0,1,0)·T(0,-1,0) = I: C's inverse bind matrix is
    // T(-1,-2.75,0), not T(-1,-3,0), so world · it is T(0,0.25,0); B's is scaled by 2 in x,
    // T(0,3,0)·diag(2,1,1)·T(0,-3,0) = diag(2,1,1), entry (0,0) off by 1.
    Matrix b = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -3, 0, 1};
    SkinRead r = skins_of(skinned({0, 1, 2}, {translation(0, -1, 0), b, translation(-1, -2.75f, 0)}));
    ASSERT_EQ(r.skins.size(), 1u);
    EXPECT_EQ(r.skins[0].joints[0].bind_pose_error, 0.0);
    EXPECT_EQ(r.skins[0].joints[1].bind_pose_error, 1.0);
    EXPECT_EQ(r.skins[0].joints[2].bind_pose_error, 0.25);
}

TEST(InspectSkins, TheFirstJointIsTheReference) {
    // Joint 0 is C (world T(1,3,0)), with the identity: every other joint is measured
    // against T(1,3,0). B with T(0,-3,0): world · it is the identity, 3 off in y, 1 in x.
    SkinRead r = skins_of(skinned({2, 1}, {translation(0, 0, 0), translation(0, -3, 0)}));
    ASSERT_EQ(r.skins.size(), 1u);
    EXPECT_EQ(r.skins[0].joints[0].node, 2);
    EXPECT_EQ(r.skins[0].joints[1].bind_pose_error, 3.0);
}

TEST(InspectSkins, WithoutInverseBindMatricesEachIsTheIdentity) {
    SkinRead r = skins_of(skinned({0, 1}, {}));
    ASSERT_EQ(messages(r), std::vector<std::string>{});
    ASSERT_EQ(r.skins.size(), 1u);
    EXPECT_EQ(r.skins[0].inverse_binds, std::nullopt);
    for (const SkinJoint& j : r.skins[0].joints) EXPECT_EQ(j.inverse_bind, mat4(1.0));
    EXPECT_EQ(r.skins[0].joints[1].bind_pose_error, 2.0);  // worlds (0,1,0) and (0,3,0)
}

TEST(InspectSkins, NameAndSkeleton) {
    json doc = skinned({0, 1}, {});
    doc["skins"][0]["name"] = "Rig";
    doc["skins"][0]["skeleton"] = 0;
    SkinRead r = skins_of(doc);
    ASSERT_EQ(r.skins.size(), 1u);
    EXPECT_EQ(r.skins[0].name, std::optional<std::string>("Rig"));
    EXPECT_EQ(r.skins[0].skeleton, std::optional<int>(0));
    EXPECT_EQ(skins_of(skinned({0}, {})).skins[0].skeleton, std::nullopt);
}

TEST(InspectSkins, ErrorsNameTheSkinAndLeaveItOut) {
    auto only_error = [](const json& doc) {
        SkinRead r = skins_of(doc);
        EXPECT_TRUE(r.skins.empty());
        return r.errors.size() == 1 ? r.errors[0] : SkinError{-1, SkinError::Kind::skin, "not one error"};
    };
    SkinError e = only_error(skinned({0, 3}, {}));
    EXPECT_EQ(e.message, "skins[0].joints[1]: 3 is not a node index (the file has 3 nodes)");
    EXPECT_EQ(e.kind, SkinError::Kind::skin);
    EXPECT_EQ(only_error(skinned({0, -1}, {})).message, "skins[0].joints[1]: -1 is not a node index (the file has 3 nodes)");
    EXPECT_EQ(only_error(skinned({0, -0.0}, {})).message, "skins[0].joints[1]: -0.0 is not a node index (the file has 3 nodes)");
    EXPECT_EQ(only_error(skinned({1.5}, {})).message, "skins[0].joints[0]: 1.5 is not a node index (the file has 3 nodes)");
    EXPECT_EQ(only_error(skinned(json::array(), {})).message,
              "skins[0].joints: expected an array of node indices, at least one");

    json cycle = skinned({1}, {});  // B → C → B, below no root
    cycle["nodes"][0].erase("children");
    cycle["nodes"][2]["children"] = {1};
    EXPECT_EQ(only_error(cycle).message, "skins[0].joints[0]: nodes[1] \"B\" is in a cycle, or below one");

    json bad_transform = skinned({2}, {});
    bad_transform["nodes"][1]["scale"] = {1.0, 1.0};
    EXPECT_EQ(only_error(bad_transform).message,
              "skins[0].joints[0]: nodes[2] has no world transform (its transform or an ancestor's cannot be read)");

    e = only_error(skinned({0, 1, 2}, {translation(0, 0, 0), translation(0, 0, 0)}));
    EXPECT_EQ(e.message, "skins[0].inverseBindMatrices: accessors[0] has 2 matrices for 3 joints");
    EXPECT_EQ(e.kind, SkinError::Kind::accessor);

    json vec4 = skinned({0}, {translation(0, 0, 0)});
    vec4["accessors"][0]["type"] = "VEC4";
    EXPECT_EQ(only_error(vec4).message, "skins[0].inverseBindMatrices: accessors[0] is not MAT4 of floats (glTF 2.0 §5.28)");

    json named = skinned({0}, {translation(0, 0, 0)});
    named["skins"][0]["inverseBindMatrices"] = "seven";
    EXPECT_EQ(only_error(named).message, "skins[0].inverseBindMatrices: \"seven\" is not an accessor index");

    json missing = skinned({0}, {translation(0, 0, 0)});
    missing["skins"][0]["inverseBindMatrices"] = 5;
    e = only_error(missing);
    EXPECT_EQ(e.message.rfind("skins[0].inverseBindMatrices: accessors[5]", 0), 0u) << e.message;
    EXPECT_EQ(e.kind, SkinError::Kind::accessor);

    // Only the matrices of the joints are looked at: the third is not one.
    Matrix nan = translation(0, 0, 0), inf = translation(0, 0, 0);
    nan[0] = NAN, inf[12] = INFINITY;
    e = only_error(skinned({0, 1}, {translation(0, 0, 0), nan, inf}));
    EXPECT_EQ(e.message, "skins[0].inverseBindMatrices: accessors[0]: 1 of 2 matrices hold NaN or infinity (first: matrix 1)");
    EXPECT_EQ(e.kind, SkinError::Kind::non_finite);
    e = only_error(skinned({0, 1, 2}, {inf, translation(0, 0, 0), nan}));
    EXPECT_EQ(e.message, "skins[0].inverseBindMatrices: accessors[0]: 2 of 3 matrices hold NaN or infinity (first: matrix 0)");

    // The other skins are still read.
    json two = skinned({0, 7}, {});
    two["skins"].push_back({{"joints", {1}}});
    SkinRead r = skins_of(two);
    ASSERT_EQ(r.skins.size(), 1u);
    EXPECT_EQ(r.skins[0].index, 1);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].skin, 0);
}

TEST(InspectSkins, NoSkins) {
    json doc = skinned({0}, {});
    doc.erase("skins");
    SkinRead r = skins_of(doc);
    EXPECT_TRUE(r.skins.empty());
    EXPECT_TRUE(r.errors.empty());
}

std::vector<Finding> lint(const json& j, const LintPolicy& policy = LintPolicy()) { return lint_document(load(j), policy); }

TEST(LintSkins, ConsistentSkinHasNoFinding) {
    EXPECT_TRUE(lint(skinned({0, 1, 2}, {translation(0, -1, 0), translation(0, -3, 0), translation(-1, -3, 0)})).empty());
}

TEST(LintSkins, BindMatrixFindingsAndTheirSeverities) {
    Matrix sheared = {1, 0, 0, 0, 0.5f, 1, 0, 0, 0, 0, 1, 0, 0, -3, 0, 1};
    Matrix mirrored = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, -1, -3, 0, 1};
    std::vector<Finding> f = lint(skinned({0, 1, 2}, {translation(0, -1, 0), sheared, mirrored}));
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[0].id, "skin-bind-matrix");
    EXPECT_EQ(f[0].severity, Severity::warning);
    EXPECT_EQ(f[0].location, "skins[0] joints[1] nodes[1] \"B\"");
    EXPECT_EQ(f[0].pointer, "/skins/0/inverseBindMatrices");
    EXPECT_EQ(f[0].message, "inverse bind matrix shear xy=0.5 exceeds 1e-06");
    EXPECT_EQ(f[1].severity, Severity::warning);
    EXPECT_EQ(f[1].location, "skins[0] joints[2] nodes[2]");
    EXPECT_EQ(f[1].message, "inverse bind matrix determinant -1: mirrored");
    // Against the reference I: B's world · sheared is H, (0,1) off by 0.5; C's world ·
    // mirrored is diag(1,1,-1), (2,2) off by 2. The largest entry is 3: the tolerance 3e-5.
    EXPECT_EQ(f[2].id, "skin-bind-pose");
    EXPECT_EQ(f[2].severity, Severity::info);
    EXPECT_EQ(f[2].location, "skins[0]");
    EXPECT_EQ(f[2].pointer, "/skins/0");
    EXPECT_EQ(f[2].message,
              "2 of 3 joints differ from joints[0] in jointWorld · inverseBind by more than 3e-05 (worst 2 at joints[2] "
              "nodes[2])");

    Matrix singular = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1};
    Matrix projective = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0.25f, 0, -3, 0, 1};
    LintPolicy policy;
    policy.enabled[check_index("skin-bind-pose")] = false;
    f = lint(skinned({0, 1}, {singular, projective}), policy);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].severity, Severity::error);
    EXPECT_EQ(f[0].message, "inverse bind matrix is singular: determinant 0, scale 1 0 1 has a zero");
    EXPECT_EQ(f[1].severity, Severity::error);
    EXPECT_EQ(f[1].message, "inverse bind matrix bottom row 0 0 0.25 1 is not 0 0 0 1");

    // --severity skin-bind-matrix=LEVEL holds for every finding of the check.
    policy.severity[check_index("skin-bind-matrix")] = Severity::info;
    policy.severity_set[check_index("skin-bind-matrix")] = true;
    for (const Finding& x : lint(skinned({0, 1, 2}, {singular, sheared, mirrored}), policy))
        EXPECT_EQ(x.severity, Severity::info) << x.message;
    // And =error too, even though that is the check's default.
    policy.severity[check_index("skin-bind-matrix")] = Severity::error;
    for (const Finding& x : lint(skinned({0, 1, 2}, {singular, sheared, mirrored}), policy))
        EXPECT_EQ(x.severity, Severity::error) << x.message;
}

TEST(LintSkins, BindPoseToleranceFollowsTheScaleOfTheMatrices) {
    // A rig 1000 units from the origin, whose largest entry is 1000: 1/128 off is within
    // 1e-5 × 1000, 1/64 is not.
    json doc = skinned({0, 1}, {translation(-1000, -1, 0), translation(-1000, -3.0078125f, 0)});
    doc["nodes"][0]["translation"] = {1000.0, 1.0, 0.0};
    EXPECT_TRUE(lint(doc).empty());
    doc = skinned({0, 1}, {translation(-1000, -1, 0), translation(-1000, -3.015625f, 0)});
    doc["nodes"][0]["translation"] = {1000.0, 1.0, 0.0};
    std::vector<Finding> f = lint(doc);
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].message,
              "1 of 2 joints differ from joints[0] in jointWorld · inverseBind by more than 0.01 (worst 0.015625 at "
              "joints[1] nodes[1] \"B\")");
}

TEST(LintSkins, WorldMatricesBeyondTheRangeOfDoublesAreNotJudged) {
    json doc = skinned({0, 1}, {translation(0, -1, 0), translation(0, -3, 0)});
    doc["nodes"][0]["scale"] = {1e308, 1.0, 1.0};
    doc["nodes"][1]["scale"] = {10.0, 1.0, 1.0};  // its world scales x by inf: its product holds inf × 0
    for (const Finding& f : lint(doc)) EXPECT_NE(f.id.rfind("skin-", 0), 0u) << f.message;  // the nodes' only
}

TEST(LintSkins, UnreadableInverseBindMatricesAreAnInvalidAccessor) {
    std::vector<Finding> f = lint(skinned({0, 1}, {translation(0, -1, 0)}));
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].id, "invalid-accessor");
    EXPECT_EQ(f[0].location, "skins[0]");
    EXPECT_EQ(f[0].pointer, "/skins/0/inverseBindMatrices");
    EXPECT_EQ(f[0].message, "inverseBindMatrices: accessors[0] has 1 matrix for 2 joints");
}

TEST(LintSkins, InverseBindMatricesWithNaNAreNonFinite) {
    Matrix nan = translation(0, 0, 0);
    nan[5] = NAN;
    std::vector<Finding> f = lint(skinned({0, 1}, {translation(0, -1, 0), nan}));
    ASSERT_EQ(f.size(), 1u);
    EXPECT_EQ(f[0].id, "non-finite");
    EXPECT_EQ(f[0].location, "skins[0]");
    EXPECT_EQ(f[0].message, "inverseBindMatrices: accessors[0]: 1 of 2 matrices hold NaN or infinity (first: matrix 1)");
}

TEST(LintSkins, TheProjectScenesSkinIsClean) {
    std::string error;
    std::optional<Document> doc = load_document(SHRT_TEST_DATA_DIR "/scene.gltf", LoadOptions{}, error);
    ASSERT_TRUE(doc) << error;
    for (const Finding& f : lint_document(*doc, LintPolicy())) {
        EXPECT_NE(f.id, "skin-bind-matrix") << f.message;
        EXPECT_NE(f.id, "skin-bind-pose") << f.message;
    }
    SkinRead r = read_skins(*doc, node_table_from_json(doc->json));
    ASSERT_EQ(r.skins.size(), 1u);
    for (const SkinJoint& j : r.skins[0].joints) EXPECT_EQ(j.bind_pose_error, 0.0);
}

}  // namespace
}  // namespace shrt
