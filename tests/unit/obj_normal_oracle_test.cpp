// The cofactor identity on real faces (CONVENTIONS §5): after apply, each triangle's
// cross-product normal agrees in direction with its transformed vertex normals exactly
// where it did before, and a flat-shading normal (the face normal itself, or its
// opposite) stays parallel to the transformed face normal. Random meshes with fixed
// seeds, under mirrors, shear and non-uniform scale, where transforming normals by A, or
// skipping the winding flip, fails both.
#include <gtest/gtest.h>

#include <charconv>
#include <sstream>

#include "math/compose.hpp"
#include "math/quaternion.hpp"
#include "obj/apply_obj.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

struct Corner {
    int v, n;
};

struct Mesh {
    std::vector<vec3> positions, normals;
    std::vector<std::array<Corner, 3>> faces;
};

// Just enough of OBJ for what the test writes: v, vn and "f a//n b//n c//n".
Mesh parse(const std::string& text) {
    Mesh m;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string kind;
        words >> kind;
        if (kind == "v" || kind == "vn") {
            double x, y, z;
            words >> x >> y >> z;
            (kind == "v" ? m.positions : m.normals).push_back(vec3(x, y, z));
        } else if (kind == "f") {
            std::array<Corner, 3> f{};
            for (Corner& c : f) {
                std::string group;
                words >> group;
                size_t slash = group.find("//");
                c.v = std::stoi(group.substr(0, slash)) - 1;
                c.n = std::stoi(group.substr(slash + 2)) - 1;
            }
            m.faces.push_back(f);
        }
    }
    return m;
}

vec3 face_normal(const Mesh& m, const std::array<Corner, 3>& f) {
    return glm::normalize(
        glm::cross(m.positions[f[1].v] - m.positions[f[0].v], m.positions[f[2].v] - m.positions[f[0].v]));
}

// For every corner of every face: does its normal point the way the face's winding does?
// Indexed by the corner's normal (each is used by one corner), since a reversed face
// lists its corners in another order.
std::vector<bool> agreement(const Mesh& m) {
    std::vector<bool> out(m.normals.size());
    for (const auto& f : m.faces)
        for (const Corner& c : f) out[c.n] = glm::dot(face_normal(m, f), m.normals[c.n]) > 0.0;
    return out;
}

// The largest angle (radians) between a face's first corner normal and the face normal
// or its opposite: the first corner of each face carries the flat normal.
double flat_normal_angle(const Mesh& m) {
    double worst = 0;
    for (const auto& f : m.faces) {
        const vec3 g = face_normal(m, f), n = m.normals[f[0].n];
        worst = std::max(worst, std::atan2(glm::length(glm::cross(g, n)), std::fabs(glm::dot(g, n))));
    }
    return worst;
}

std::string random_obj(test::Random& rng, int faces) {
    std::string s;
    int vertices = 0, normals = 0;
    auto num = [](double v) {
        char buf[32];
        return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    };
    for (int i = 0; i < faces; ++i) {
        vec3 p[3];
        vec3 g;
        do {
            for (vec3& q : p) q = vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
            g = glm::cross(p[1] - p[0], p[2] - p[0]);
        } while (glm::length(g) < 0.05);  // no sliver: its normal is well defined
        g = glm::normalize(g);
        for (const vec3& q : p) s += "v " + num(q.x) + " " + num(q.y) + " " + num(q.z) + "\n";
        for (int k = 0; k < 3; ++k) {
            // The face normal or its opposite, and for the other corners a little off it
            // (far less than the transforms' condition numbers can turn round).
            vec3 n = (rng.coin() ? 1.0 : -1.0) * g;
            if (k > 0) n = glm::normalize(n + 0.004 * rng.unit_vector());
            s += "vn " + num(n.x) + " " + num(n.y) + " " + num(n.z) + "\n";
        }
        s += "f";
        for (int k = 0; k < 3; ++k) s += " " + std::to_string(vertices + k + 1) + "//" + std::to_string(normals + k + 1);
        s += "\n";
        vertices += 3;
        normals += 3;
    }
    return s;
}

TEST(ObjNormalOracle, CrossProductNormalsAgreeWithTransformedNormalsAsBefore) {
    for (uint64_t seed : {11u, 12u, 13u, 14u, 15u, 16u}) {
        test::Random rng(seed);
        const std::string input = random_obj(rng, 400);
        // Every other seed mirrors; all are sheared and stretched by up to 20:1.
        vec3 s(rng.log_uniform(0.2, 4), rng.log_uniform(0.2, 4), rng.log_uniform(0.2, 4));
        if (seed % 2) s[static_cast<int>(seed / 2 % 3)] *= -1;
        const mat4 m = compose(vec3(rng.uniform(-5, 5), 2, 3), matrix_from_quaternion(rng.rotation()),
                               Shear{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}, s);
        StringStream in(input);
        StringSink out;
        ObjApplyOptions o;
        o.transform = m;
        ObjApplyResult r = apply_obj(in, out, o);
        ASSERT_TRUE(r.run.ok()) << r.run.error << ", " << test::seed_note(seed);
        EXPECT_EQ(r.counts.faces_reversed, seed % 2 ? 400u : 0u) << test::seed_note(seed);

        const Mesh mesh_before = parse(input), mesh_after = parse(out.bytes());
        EXPECT_LT(flat_normal_angle(mesh_before), 1e-12);
        EXPECT_LT(flat_normal_angle(mesh_after), 1e-4) << test::seed_note(seed);
        const std::vector<bool> before = agreement(mesh_before), after = agreement(mesh_after);
        ASSERT_EQ(before.size(), after.size());
        size_t differ = 0, agree = 0;
        for (size_t i = 0; i < before.size(); ++i) differ += before[i] != after[i], agree += before[i];
        EXPECT_EQ(differ, 0u) << test::seed_note(seed);
        EXPECT_GT(agree, before.size() / 4);  // both kinds of corner are there
        EXPECT_LT(agree, before.size() * 3 / 4);
    }
}

}  // namespace
}  // namespace shrt
