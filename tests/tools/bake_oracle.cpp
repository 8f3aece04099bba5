// bake_oracle INPUT BAKED: whether the file `shrt bake` wrote draws what its input draws,
// judged without any of shrt's code: both files are read by tinygltf (tinygltf_accessors
// decodes the accessors), and what each node draws is computed here in long double, as a
// renderer does, from the file alone:
//   - world matrices by a walk of the node tree (a matrix, or T·R·S from the quaternion),
//     parent × child;
//   - positions by the world matrix; normals by transpose(inverse(A)) of its 3×3 part A,
//     tangents by A with w negated where det A < 0, both normalised (a normal under a
//     singular A is not judged); morph targets at full weight each, their deltas added
//     before the transform; a skinned node by the weighted joint matrices instead;
//   - triangles (TRIANGLES, strips and fans by glTF §3.7.2.1, degenerate index triples left
//     out) with their corners in the order that makes the front face counter-clockwise in
//     world space: reversed where det A < 0 (§3.7.4).
// For every node that draws a mesh, every primitive's corners must agree: position to a
// relative 1e-6, a normal's or tangent's direction within the step of the baked file's
// type (1e-6 rad for float), tangent handedness exactly. And each corner's normal must lie
// on the same side of the geometric face normal of the baked positions as the input's did
// (where neither is degenerate). Prints a summary, or the first mismatch of each kind
// (position, normal, tangent, handedness, face, ...), a line each; exit 0 when the
// files agree, 1 when not, 2 usage, 3 a file tinygltf cannot read.
// What a bake promises of the nodes themselves is judged on the nodes listed (comma-
// separated indices) after the two files:
//   --identity LIST     no transform left: the local matrix is exactly identity;
//   --translation LIST  a translation only: the 3×3 part exactly identity;
//   --rigid LIST        a rotation and a translation: the 3×3 part orthonormal with
//                       determinant +1 (to 1e-12), unit scale and no shear;
//   --unchanged LIST    the same transform members as in INPUT, bit for bit;
//   --root LIST         a root of a scene: no parent, listed in some scene's nodes.
// And `--map I:J,...` pairs input node I with BAKED's node J wherever a node that draws
// moved to another index (flatten's splits and --prune); others pair by index.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "tools/tinygltf_accessors.hpp"

namespace {

using real = long double;
using V3 = glm::vec<3, real>;
using V4 = glm::vec<4, real>;
using M3 = glm::mat<3, 3, real>;
using M4 = glm::mat<4, 4, real>;

struct Failure {
    std::string what;
};

bool accept_any_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                      void*) {
    return true;
}

tinygltf::Model load(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(accept_any_image, nullptr);
    tinygltf::Model model;
    std::string error, warning;
    const bool glb = in.gcount() == 4 && std::string(magic, 4) == "glTF";
    if (!(glb ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
              : loader.LoadASCIIFromFile(&model, &error, &warning, path)))
        throw Failure{path + ": tinygltf cannot load it: " + error};
    return model;
}

// The node's own matrix: `matrix` (column-major), else translation · rotation · scale.
M4 local_matrix(const tinygltf::Node& n) {
    M4 m(1.0L);
    if (n.matrix.size() == 16) {
        for (int k = 0; k < 16; ++k) m[k / 4][k % 4] = n.matrix[k];
        return m;
    }
    V3 t(0), s(1);
    if (n.translation.size() == 3) t = V3(n.translation[0], n.translation[1], n.translation[2]);
    if (n.scale.size() == 3) s = V3(n.scale[0], n.scale[1], n.scale[2]);
    real x = 0, y = 0, z = 0, w = 1;
    if (n.rotation.size() == 4) x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
    const real len = std::sqrt(x * x + y * y + z * z + w * w);
    x /= len, y /= len, z /= len, w /= len;
    // Rotation matrix columns of the unit quaternion (x, y, z, w), each scaled by s.
    const M3 r(V3(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)),
               V3(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)),
               V3(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)));
    for (int c = 0; c < 3; ++c) m[c] = V4(r[c] * s[c], 0);
    m[3] = V4(t, 1);
    return m;
}

// World matrix of every node: parent's world × own, from each node without a parent down.
std::vector<M4> world_matrices(const tinygltf::Model& model) {
    const size_t n = model.nodes.size();
    std::vector<int> parent(n, -1);
    for (size_t i = 0; i < n; ++i)
        for (int c : model.nodes[i].children) {
            if (c < 0 || static_cast<size_t>(c) >= n || parent[c] != -1) throw Failure{"nodes: not a tree"};
            parent[c] = static_cast<int>(i);
        }
    std::vector<M4> world(n);
    std::vector<bool> done(n, false);
    std::vector<size_t> stack;
    for (size_t i = 0; i < n; ++i)
        if (parent[i] == -1) {
            world[i] = local_matrix(model.nodes[i]);
            done[i] = true;
            stack.push_back(i);
        }
    while (!stack.empty()) {
        const size_t i = stack.back();
        stack.pop_back();
        for (int c : model.nodes[i].children) {
            world[c] = world[i] * local_matrix(model.nodes[c]);
            done[c] = true;
            stack.push_back(static_cast<size_t>(c));
        }
    }
    if (std::find(done.begin(), done.end(), false) != done.end()) throw Failure{"nodes: a cycle"};
    return world;
}

// One corner as drawn in world space; `normal`/`tangent` empty where the primitive has none
// or the transform takes them to nothing.
struct Corner {
    V3 position{0};
    std::optional<V3> normal;
    std::optional<V4> tangent;
    bool has_normal = false, has_tangent = false;  // the primitive's attributes
    std::vector<V3> morphed_position;
    std::vector<std::optional<V3>> morphed_normal, morphed_tangent;
};

struct Primitive {
    int mode = 4;
    int normal_type = 0, tangent_type = 0;  // componentType of the attributes
    std::vector<std::array<Corner, 3>> triangles;
    std::vector<Corner> points;  // points and lines: the vertices in index order
};

std::optional<V3> direction(const V3& v) {
    const real l = glm::length(v);
    if (!(l > 0) || !std::isfinite(l)) return std::nullopt;
    return v / l;
}

struct Reader {
    const tinygltf::Model& model;
    std::map<int, std::vector<double>> cache;
    const std::vector<double>& values(int accessor) {
        auto it = cache.find(accessor);
        if (it != cache.end()) return it->second;
        std::string error;
        std::optional<std::vector<double>> v = shrt::tinygltf_check::decode_accessor(model, static_cast<size_t>(accessor), error);
        if (!v) throw Failure{"accessors[" + std::to_string(accessor) + "]: " + error};
        return cache[accessor] = std::move(*v);
    }
    int components(int accessor) const {
        const tinygltf::Accessor& a = model.accessors.at(static_cast<size_t>(accessor));
        return tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    }
    V3 vec3_at(int accessor, size_t i) {
        const std::vector<double>& v = values(accessor);
        const size_t at = static_cast<size_t>(components(accessor)) * i;
        return V3(v.at(at), v.at(at + 1), v.at(at + 2));
    }
    real at(int accessor, size_t i) { return values(accessor).at(i); }
};

int attribute(const std::map<std::string, int>& attributes, const char* key) {
    auto it = attributes.find(key);
    return it == attributes.end() ? -1 : it->second;
}

// What every node with a mesh draws, by node index.
std::map<size_t, std::vector<Primitive>> draw(const tinygltf::Model& model) {
    Reader reader{model, {}};
    const std::vector<M4> world = world_matrices(model);
    std::map<size_t, std::vector<Primitive>> out;
    for (size_t ni = 0; ni < model.nodes.size(); ++ni) {
        const tinygltf::Node& node = model.nodes[ni];
        if (node.mesh < 0) continue;
        // The skin's joint matrices: joint world × inverse bind matrix.
        std::vector<M4> joints;
        if (node.skin >= 0) {
            const tinygltf::Skin& skin = model.skins.at(static_cast<size_t>(node.skin));
            for (size_t k = 0; k < skin.joints.size(); ++k) {
                M4 ibm(1.0L);
                if (skin.inverseBindMatrices >= 0)
                    for (size_t c = 0; c < 16; ++c) ibm[c / 4][c % 4] = reader.at(skin.inverseBindMatrices, 16 * k + c);
                joints.push_back(world.at(static_cast<size_t>(skin.joints[k])) * ibm);
            }
        }
        for (const tinygltf::Primitive& prim : model.meshes.at(static_cast<size_t>(node.mesh)).primitives) {
            Primitive p;
            p.mode = prim.mode < 0 ? 4 : prim.mode;
            const int pos = attribute(prim.attributes, "POSITION"), nrm = attribute(prim.attributes, "NORMAL"),
                      tan = attribute(prim.attributes, "TANGENT");
            if (pos < 0) throw Failure{"a primitive without POSITION"};
            if (nrm >= 0) p.normal_type = model.accessors.at(static_cast<size_t>(nrm)).componentType;
            if (tan >= 0) p.tangent_type = model.accessors.at(static_cast<size_t>(tan)).componentType;
            const size_t count = model.accessors.at(static_cast<size_t>(pos)).count;
            const int joints_0 = attribute(prim.attributes, "JOINTS_0"), weights_0 = attribute(prim.attributes, "WEIGHTS_0");
            const bool skinned = !joints.empty() && joints_0 >= 0 && weights_0 >= 0;
            auto matrix_of = [&](size_t v) {
                if (!skinned) return world[ni];
                M4 m(0.0L);
                for (size_t k = 0; k < 4; ++k)
                    m += static_cast<real>(reader.at(weights_0, 4 * v + k)) *
                         joints.at(static_cast<size_t>(reader.at(joints_0, 4 * v + k)));
                return m;
            };
            auto corner = [&](size_t v) {
                const M4 m = matrix_of(v);
                const M3 a(m);
                const real det = glm::determinant(a);
                const bool invertible = std::abs(det) > 1e-12L * std::pow(glm::length(a[0]) + glm::length(a[1]) + glm::length(a[2]), 3);
                const M3 normal_matrix = invertible ? glm::transpose(glm::inverse(a)) : M3(0.0L);
                Corner c;
                const V3 x = reader.vec3_at(pos, v);
                c.position = V3(m * V4(x, 1));
                c.has_normal = nrm >= 0, c.has_tangent = tan >= 0;
                if (nrm >= 0 && invertible) c.normal = direction(normal_matrix * reader.vec3_at(nrm, v));
                if (tan >= 0)
                    if (auto t = direction(a * reader.vec3_at(tan, v)))
                        c.tangent = V4(*t, det < 0 ? -reader.at(tan, 4 * v + 3) : reader.at(tan, 4 * v + 3));
                for (const std::map<std::string, int>& target : prim.targets) {
                    if (int d = attribute(target, "POSITION"); d >= 0)
                        c.morphed_position.push_back(V3(m * V4(x + reader.vec3_at(d, v), 1)));
                    if (int d = attribute(target, "NORMAL"); d >= 0 && nrm >= 0)
                        c.morphed_normal.push_back(invertible ? direction(normal_matrix * (reader.vec3_at(nrm, v) + reader.vec3_at(d, v)))
                                                              : std::nullopt);
                    if (int d = attribute(target, "TANGENT"); d >= 0 && tan >= 0)
                        c.morphed_tangent.push_back(direction(a * (reader.vec3_at(tan, v) + reader.vec3_at(d, v))));
                }
                return c;
            };
            std::vector<size_t> index(count);
            for (size_t v = 0; v < count; ++v) index[v] = v;
            if (prim.indices >= 0) {
                const std::vector<double>& i = reader.values(prim.indices);
                index.assign(i.begin(), i.end());
            }
            // A mirror reverses the front face; the corners are listed so that it is counter-clockwise again.
            const bool mirrored = !skinned && glm::determinant(M3(world[ni])) < 0;
            auto triangle = [&](size_t a, size_t b, size_t c) {
                if (index[a] == index[b] || index[b] == index[c] || index[a] == index[c]) return;
                if (mirrored) std::swap(b, c);
                p.triangles.push_back({corner(index[a]), corner(index[b]), corner(index[c])});
            };
            for (size_t k = 0; p.mode == 4 && k + 2 < index.size(); k += 3) triangle(k, k + 1, k + 2);
            for (size_t k = 0; p.mode == 5 && k + 2 < index.size(); ++k) triangle(k, k + 1 + k % 2, k + 2 - k % 2);
            for (size_t k = 1; p.mode == 6 && k + 1 < index.size(); ++k) triangle(k, k + 1, 0);
            if (p.mode < 4)
                for (size_t v : index) p.points.push_back(corner(v));
            out[ni].push_back(std::move(p));
        }
    }
    return out;
}

std::string text(const V3& v) {
    std::ostringstream s;
    s.precision(9);
    s << "(" << static_cast<double>(v.x) << ", " << static_cast<double>(v.y) << ", " << static_cast<double>(v.z) << ")";
    return s.str();
}

real angle(const V3& a, const V3& b) { return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)); }

// The direction error a stored type allows: its quantization step, or float rounding.
real direction_tolerance(int type) {
    return type == TINYGLTF_COMPONENT_TYPE_BYTE ? 0.02L : type == TINYGLTF_COMPONENT_TYPE_SHORT ? 1e-4L : 1e-6L;
}

struct Counts {
    size_t corners = 0, triangles = 0, faces_judged = 0, normals_not_judged = 0, nodes_judged = 0;
};

class Judge {
public:
    Counts counts;
    std::vector<std::pair<std::string, std::string>> first_mismatch;  // per kind, in order met

    void fail(const std::string& kind, const std::string& what) {
        for (const auto& [k, w] : first_mismatch)
            if (k == kind) return;
        first_mismatch.emplace_back(kind, what);
    }

    bool near(const V3& want, const V3& got) {
        return glm::length(want - got) <= 1e-6L * std::max<real>(1, glm::length(want));
    }

    void direction(const char* kind, const std::optional<V3>& want, const std::optional<V3>& got, real tolerance,
                   const std::string& where) {
        if (!want) {
            ++counts.normals_not_judged;
            return;
        }
        if (!got) return fail(kind, where + ": baked is zero, want " + text(*want));
        if (!(angle(*want, *got) <= tolerance)) return fail(kind, where + ": want " + text(*want) + ", baked " + text(*got));
    }

    void corner(const Corner& want, const Corner& got, const Primitive& baked, const std::string& where) {
        ++counts.corners;
        if (!near(want.position, got.position))
            fail("position", where + " position: want " + text(want.position) + ", baked " + text(got.position));
        if (want.has_normal != got.has_normal || want.has_tangent != got.has_tangent)
            return fail("attributes", where + ": the attributes differ");
        if (want.has_normal) direction("normal", want.normal, got.normal, direction_tolerance(baked.normal_type), where + " normal");
        if (want.has_tangent && want.tangent) {
            direction("tangent", V3(*want.tangent), got.tangent ? std::optional<V3>(V3(*got.tangent)) : std::nullopt,
                      direction_tolerance(baked.tangent_type), where + " tangent");
            if (got.tangent && want.tangent->w != got.tangent->w)
                fail("handedness", where + " tangent handedness: want " + std::to_string(static_cast<double>(want.tangent->w)) + ", baked " +
                     std::to_string(static_cast<double>(got.tangent->w)));
        }
        if (want.morphed_position.size() != got.morphed_position.size() ||
            want.morphed_normal.size() != got.morphed_normal.size() || want.morphed_tangent.size() != got.morphed_tangent.size())
            return fail("targets", where + ": the morph targets differ");
        for (size_t k = 0; k < want.morphed_position.size(); ++k)
            if (!near(want.morphed_position[k], got.morphed_position[k]))
                fail("target position", where + " target " + std::to_string(k) + " position: want " + text(want.morphed_position[k]) +
                     ", baked " + text(got.morphed_position[k]));
        for (size_t k = 0; k < want.morphed_normal.size(); ++k)
            direction("target normal", want.morphed_normal[k], got.morphed_normal[k], 1e-6L, where + " target " + std::to_string(k) + " normal");
        for (size_t k = 0; k < want.morphed_tangent.size(); ++k)
            direction("target tangent", want.morphed_tangent[k], got.morphed_tangent[k], 1e-6L, where + " target " + std::to_string(k) + " tangent");
    }

    // Each corner's normal on the same side of its face as in the input, where the face
    // and the normal's offset from its plane are clear of rounding.
    void faces(const std::array<Corner, 3>& want, const std::array<Corner, 3>& got, const std::string& where) {
        auto face = [](const std::array<Corner, 3>& t) {
            return glm::cross(t[1].position - t[0].position, t[2].position - t[0].position);
        };
        const V3 fw = face(want), fg = face(got);
        const real edges = glm::length(want[1].position - want[0].position) * glm::length(want[2].position - want[0].position);
        if (!(glm::length(fw) > 1e-6L * edges)) return;
        for (int c = 0; c < 3; ++c) {
            if (!want[c].normal || !got[c].normal) continue;
            const real before = glm::dot(glm::normalize(fw), *want[c].normal);
            if (std::abs(before) < 1e-3L) continue;  // the normal lies in the face's plane
            ++counts.faces_judged;
            const real after = glm::dot(fg, *got[c].normal);
            if ((before > 0) != (after > 0))
                fail("face", where + " corner " + std::to_string(c) + ": its normal " + text(*got[c].normal) +
                     (before > 0 ? " faces away from" : " faces toward") + " the front of the baked face " + text(fg) +
                     ", unlike the input's");
        }
    }
};

std::optional<std::vector<size_t>> index_list(const std::string& text) {
    std::vector<size_t> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
        out.push_back(std::stoul(item));
    }
    return out;
}

// The promise `kind` for each listed node of `baked` (`input` for --unchanged).
void judge_nodes(Judge& judge, const std::string& kind, const std::vector<size_t>& list, const tinygltf::Model& input,
                 const tinygltf::Model& baked, const std::string& file) {
    for (size_t i : list) {
        const std::string at = file + ": nodes[" + std::to_string(i) + "]";
        if (i >= baked.nodes.size() || (kind == "--unchanged" && i >= input.nodes.size())) {
            judge.fail("node", at + ": no such node");
            continue;
        }
        const tinygltf::Node& n = baked.nodes[i];
        const M4 m = local_matrix(n);
        const M3 a(m);
        bool kept = true;
        if (kind == "--identity") {
            kept = m == M4(1.0L);
        } else if (kind == "--translation") {
            kept = a == M3(1.0L);
        } else if (kind == "--root") {
            bool in_scene = false;
            for (const tinygltf::Scene& scene : baked.scenes)
                in_scene = in_scene || std::find(scene.nodes.begin(), scene.nodes.end(), static_cast<int>(i)) != scene.nodes.end();
            bool has_parent = false;
            for (const tinygltf::Node& other : baked.nodes)
                has_parent = has_parent || std::find(other.children.begin(), other.children.end(), static_cast<int>(i)) != other.children.end();
            kept = in_scene && !has_parent;
        } else if (kind == "--rigid") {
            const M3 off = glm::transpose(a) * a - M3(1.0L);
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r) kept = kept && std::abs(off[c][r]) <= 1e-12L;
            kept = kept && glm::determinant(a) > 0;
        } else {
            const tinygltf::Node& was = input.nodes[i];
            kept = n.matrix == was.matrix && n.translation == was.translation && n.rotation == was.rotation &&
                   n.scale == was.scale;
        }
        ++judge.counts.nodes_judged;
        if (!kept) judge.fail("node", at + ": its transform is not as " + kind.substr(2) + " promises");
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::pair<std::string, std::vector<size_t>>> promises;
    std::map<size_t, size_t> paired;  // --map
    bool usage = argc < 3 || (argc - 3) % 2 != 0;
    for (int k = 3; !usage && k + 1 < argc; k += 2) {
        const std::string kind = argv[k];
        if (kind == "--map") {
            std::stringstream in(argv[k + 1]);
            std::string item;
            while (!usage && std::getline(in, item, ',')) {
                const size_t colon = item.find(':');
                const std::optional<std::vector<size_t>> from = index_list(item.substr(0, colon));
                const std::optional<std::vector<size_t>> to =
                    colon == std::string::npos ? std::nullopt : index_list(item.substr(colon + 1));
                usage = !from || !to || from->size() != 1 || to->size() != 1;
                if (!usage) paired[from->front()] = to->front();
            }
            continue;
        }
        const std::optional<std::vector<size_t>> list = index_list(argv[k + 1]);
        usage = !list || (kind != "--identity" && kind != "--translation" && kind != "--rigid" &&
                          kind != "--unchanged" && kind != "--root");
        if (!usage) promises.emplace_back(kind, *list);
    }
    if (usage) {
        std::cerr << "usage: bake_oracle INPUT BAKED [--identity|--translation|--rigid|--unchanged|--root LIST]... "
                     "[--map I:J,...]\n";
        return 2;
    }
    std::map<size_t, std::vector<Primitive>> want, got;
    tinygltf::Model input, baked;
    try {
        input = load(argv[1]);
        baked = load(argv[2]);
        want = draw(input);
        got = draw(baked);
    } catch (const Failure& f) {
        std::cerr << "bake_oracle: " << f.what << "\n";
        return 3;
    }
    Judge judge;
    for (const auto& [kind, list] : promises) judge_nodes(judge, kind, list, input, baked, argv[2]);
    for (const auto& [node, prims] : want) {
        const size_t to = paired.count(node) ? paired[node] : node;
        const std::string at = std::string(argv[2]) + ": nodes[" + std::to_string(to) + "]";
        auto it = got.find(to);
        if (it == got.end() || it->second.size() != prims.size()) {
 judge.fail("primitives", at + ": draws " + std::to_string(it == got.end() ? 0 : it->second.size()) + " primitives, the input " +
                       std::to_string(prims.size()));
            continue;
        }
        for (size_t p = 0; p < prims.size(); ++p) {
            const Primitive &w = prims[p], &g = it->second[p];
            const std::string where = at + " primitive " + std::to_string(p);
            if (w.triangles.size() != g.triangles.size() || w.points.size() != g.points.size() || (w.mode < 4) != (g.mode < 4)) {
 judge.fail("primitives", where + ": draws " + std::to_string(g.triangles.size()) + " triangles and " +
                           std::to_string(g.points.size()) + " points or line vertices, the input " +
                           std::to_string(w.triangles.size()) + " and " + std::to_string(w.points.size()));
                continue;
            }
            for (size_t k = 0; k < w.points.size(); ++k) judge.corner(w.points[k], g.points[k], g, where + " vertex " + std::to_string(k));
            for (size_t k = 0; k < w.triangles.size(); ++k) {
                const std::string t = where + " triangle " + std::to_string(k);
                ++judge.counts.triangles;
                for (int c = 0; c < 3; ++c) judge.corner(w.triangles[k][c], g.triangles[k][c], g, t + " corner " + std::to_string(c));
                judge.faces(w.triangles[k], g.triangles[k], t);
            }
        }
    }
    if (got.size() != want.size()) judge.fail("primitives", std::string(argv[2]) + ": " + std::to_string(got.size()) + " nodes draw, in the input " + std::to_string(want.size()));
    if (!judge.first_mismatch.empty()) {
        for (const auto& [kind, what] : judge.first_mismatch) std::cout << "bake_oracle: " << kind << ": " << what << "\n";
        return 1;
    }
    std::cout << argv[2] << ": " << want.size() << " nodes draw " << judge.counts.triangles << " triangles and "
              << judge.counts.corners << " corners as the input does; " << judge.counts.faces_judged
              << " normals judged against their face, " << judge.counts.normals_not_judged
              << " directions not judged (a singular transform)";
    if (judge.counts.nodes_judged) std::cout << "; " << judge.counts.nodes_judged << " nodes as promised";
    std::cout << "\n";
    return 0;
}
