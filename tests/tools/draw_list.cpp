// What a glTF file draws, as a list of triangles that two files can be compared by, so
// that a test can tell whether a file another tool rewrote (welded, reordered, merged,
// quantized, compressed) and shrt then baked still draws what the original draws.
//
//   draw_list FILE
//     prints every triangle the default scene draws (TRIANGLES; strips and fans expanded;
//     indexed or not), one a line: its three corners in world space, each as
//     `p X Y Z` and, where the primitive has them, `n X Y Z` (the normal) and `t X Y Z`
//     (the tangent's xyz), the corners separated by ` | `. Node transforms, morph target
//     weights (the node's, else the mesh's) and skins (joint world · inverse bind matrix,
//     weighted) are applied; normals go through the inverse transpose, and normals and
//     tangents are normalised as a renderer does. Under a mirroring transform (negative
//     determinant) the corners are listed in the order that keeps the face's front, as
//     glTF §3.7.4 draws it. Each triangle starts at its smallest corner (the winding
//     kept), and the list is sorted.
//
//   draw_list --compare A B --tolerance T [--direction-tolerance U]
//     matches the two multisets of triangles: a position component may differ by T times
//     the diagonal of A's bounds, a normal or tangent component by U (default T). Triangles
//     whose height is below the position tolerance (degenerate ones, which tools drop) are
//     left out of both sides first. Prints the counts, the largest differences met, and the
//     first triangle of either side without a match; exits 0 when every triangle has one.
//
// Exit status: 0 success (and a match), 1 no match, 2 usage, 3 a file that cannot be read.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gltf/accessor.hpp"
#include "gltf/document.hpp"
#include "gltf/node_transform.hpp"
#include "math/types.hpp"

namespace {

using json = nlohmann::ordered_json;
using shrt::mat3;
using shrt::mat4;
using shrt::vec3;
using shrt::vec4;

struct Corner {
    std::array<double, 9> v{};  // position, normal, tangent xyz
    bool has_normal = false, has_tangent = false;
    int size() const { return 3 + (has_normal ? 3 : 0) + (has_tangent ? 3 : 0); }
};
bool operator<(const Corner& a, const Corner& b) {
    if (a.has_normal != b.has_normal) return a.has_normal < b.has_normal;
    if (a.has_tangent != b.has_tangent) return a.has_tangent < b.has_tangent;
    return a.v < b.v;
}
using Triangle = std::array<Corner, 3>;

// The same triangle starting at its smallest corner, winding kept.
Triangle canonical(Triangle t) {
    int first = 0;
    for (int k = 1; k < 3; ++k)
        if (t[k] < t[first]) first = k;
    std::rotate(t.begin(), t.begin() + first, t.end());
    return t;
}

struct Failure {
    std::string what;
};

struct Reader {
    const shrt::Document& doc;
    shrt::BufferCache buffers;
    explicit Reader(const shrt::Document& d) : doc(d), buffers(d) {}

    shrt::AccessorData accessor(const json& index, const std::string& what) {
        if (!index.is_number_unsigned()) throw Failure{what + ": not an accessor index"};
        std::string error;
        auto data = shrt::read_accessor(doc, buffers, index.get<size_t>(), error);
        if (!data) throw Failure{what + ": " + error};
        return std::move(*data);
    }
};

const json& member(const json& object, const char* key) {
    static const json none;
    if (!object.is_object()) return none;
    auto it = object.find(key);
    return it == object.end() ? none : *it;
}

std::vector<mat4> world_matrices(const json& doc) {
    const json& nodes = member(doc, "nodes");
    size_t n = nodes.is_array() ? nodes.size() : 0;
    std::vector<int> parent(n, -1);
    for (size_t i = 0; i < n; ++i)
        for (const json& c : member(nodes[i], "children").is_array() ? member(nodes[i], "children") : json::array()) {
            if (!c.is_number_unsigned() || c.get<size_t>() >= n) throw Failure{"nodes[" + std::to_string(i) + "]: bad child"};
            parent[c.get<size_t>()] = static_cast<int>(i);
        }
    std::vector<mat4> world(n);
    for (size_t i = 0; i < n; ++i) {
        mat4 m(1.0);
        size_t steps = 0;
        for (int k = static_cast<int>(i); k >= 0; k = parent[k]) {
            if (++steps > n) throw Failure{"nodes: a cycle"};
            std::string error;
            auto t = shrt::read_node_transform(nodes[k], error);
            if (!t) throw Failure{"nodes[" + std::to_string(k) + "]: " + error};
            m = t->matrix * m;
        }
        world[i] = m;
    }
    return world;
}

vec3 normalised(const vec3& v) {
    double length = glm::length(v);
    return length > 0 ? v / length : v;
}

// Vertex `i`'s corner under `m` (its linear part `a`, normals by `normal_m`).
Corner corner_at(size_t i, const std::vector<double>& pos, const std::vector<double>* nrm, const std::vector<double>* tan,
                 int tan_components, const mat4& m, const mat3& normal_m) {
    Corner c;
    vec3 p = vec3(m * vec4(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0));
    c.v[0] = p.x, c.v[1] = p.y, c.v[2] = p.z;
    if (nrm) {
        vec3 n = normalised(normal_m * vec3((*nrm)[3 * i], (*nrm)[3 * i + 1], (*nrm)[3 * i + 2]));
        c.has_normal = true;
        c.v[3] = n.x, c.v[4] = n.y, c.v[5] = n.z;
    }
    if (tan) {
        size_t at = static_cast<size_t>(tan_components) * i;
        vec3 t = normalised(mat3(m) * vec3((*tan)[at], (*tan)[at + 1], (*tan)[at + 2]));
        c.has_tangent = true;
        int o = nrm ? 6 : 3;
        c.v[o] = t.x, c.v[o + 1] = t.y, c.v[o + 2] = t.z;
    }
    return c;
}

std::vector<Triangle> draw_list_of(const std::string& path);

// The same, a failure naming the file.
std::vector<Triangle> draw_list(const std::string& path) {
    try {
        return draw_list_of(path);
    } catch (const Failure& f) {
        throw Failure{path + ": " + f.what};
    } catch (const std::exception& e) {
        throw Failure{path + ": " + e.what()};
    }
}

std::vector<Triangle> draw_list_of(const std::string& path) {
    std::string error;
    auto doc = shrt::load_document(path, shrt::LoadOptions{}, error);
    if (!doc) throw Failure{error};
    Reader reader(*doc);
    const json& j = doc->json;
    std::vector<mat4> world = world_matrices(j);
    const json& nodes = member(j, "nodes");
    const json& meshes = member(j, "meshes");
    const json& scenes = member(j, "scenes");
    size_t scene = member(j, "scene").is_number_unsigned() ? member(j, "scene").get<size_t>() : 0;
    if (!scenes.is_array() || scene >= scenes.size()) throw Failure{"no default scene"};

    // The nodes of the default scene, parents first.
    std::vector<size_t> drawn;
    std::vector<size_t> stack;
    for (const json& r : member(scenes[scene], "nodes")) stack.push_back(r.get<size_t>());
    while (!stack.empty()) {
        size_t i = stack.back();
        stack.pop_back();
        if (i >= world.size() || drawn.size() > world.size()) throw Failure{"scene: bad node " + std::to_string(i)};
        drawn.push_back(i);
        for (const json& c : member(nodes[i], "children")) stack.push_back(c.get<size_t>());
    }

    std::vector<Triangle> out;
    for (size_t ni : drawn) {
        const json& node = nodes[ni];
        if (!member(node, "mesh").is_number_unsigned()) continue;
        size_t mi = member(node, "mesh").get<size_t>();
        if (!meshes.is_array() || mi >= meshes.size()) throw Failure{"nodes[" + std::to_string(ni) + "]: bad mesh"};
        const json& mesh = meshes[mi];
        std::vector<double> weights;
        for (const json* w : {&member(node, "weights"), &member(mesh, "weights")})
            if (weights.empty() && w->is_array())
                for (const json& x : *w) weights.push_back(x.get<double>());

        // The skin's joint matrices, when the node has one.
        std::vector<mat4> joints;
        if (member(node, "skin").is_number_unsigned()) {
            const json& skin = member(j, "skins")[member(node, "skin").get<size_t>()];
            const json& list = member(skin, "joints");
            std::vector<double> ibm;
            if (!member(skin, "inverseBindMatrices").is_null())
                ibm = reader.accessor(member(skin, "inverseBindMatrices"), "inverseBindMatrices").values;
            for (size_t k = 0; k < list.size(); ++k) {
                mat4 b(1.0);
                if (!ibm.empty())
                    for (int c = 0; c < 16; ++c) b[c / 4][c % 4] = ibm.at(16 * k + c);
                joints.push_back(world.at(list[k].get<size_t>()) * b);
            }
        }
        const mat4& m = world[ni];
        bool mirrored = glm::determinant(mat3(m)) < 0;

        const json& primitives = member(mesh, "primitives");
        for (size_t pi = 0; pi < primitives.size(); ++pi) {
            const json& prim = primitives[pi];
            std::string where = "meshes[" + std::to_string(mi) + "].primitives[" + std::to_string(pi) + "]";
            int mode = member(prim, "mode").is_number() ? member(prim, "mode").get<int>() : 4;
            if (mode < 4 || mode > 6) continue;
            const json& attributes = member(prim, "attributes");
            std::vector<double> pos = reader.accessor(member(attributes, "POSITION"), where + ".POSITION").values;
            std::optional<std::vector<double>> nrm, tan;
            int tan_components = 4;
            if (!member(attributes, "NORMAL").is_null())
                nrm = reader.accessor(member(attributes, "NORMAL"), where + ".NORMAL").values;
            if (!member(attributes, "TANGENT").is_null()) {
                auto t = reader.accessor(member(attributes, "TANGENT"), where + ".TANGENT");
                tan_components = t.components;
                tan = std::move(t.values);
            }
            size_t count = pos.size() / 3;
            // Morph targets at the default weights.
            const json& targets = member(prim, "targets");
            for (size_t ti = 0; ti < targets.size() && ti < weights.size(); ++ti) {
                if (weights[ti] == 0) continue;
                auto add = [&](const char* key, std::vector<double>* to, int stride) {
                    if (!to || member(targets[ti], key).is_null()) return;
                    auto d = reader.accessor(member(targets[ti], key), where + ".targets." + key);
                    for (size_t v = 0; v < count; ++v)
                        for (int c = 0; c < 3; ++c)
                            (*to)[stride * v + c] += weights[ti] * d.values.at(static_cast<size_t>(d.components) * v + c);
                };
                add("POSITION", &pos, 3);
                add("NORMAL", nrm ? &*nrm : nullptr, 3);
                add("TANGENT", tan ? &*tan : nullptr, tan_components);
            }
            // Each vertex's matrix: the node's, or its skin's blend of joint matrices.
            std::vector<double> jv, wv;
            int jc = 4;
            if (!joints.empty() && !member(attributes, "JOINTS_0").is_null()) {
                auto ja = reader.accessor(member(attributes, "JOINTS_0"), where + ".JOINTS_0");
                jc = ja.components;
                jv = std::move(ja.values);
                wv = reader.accessor(member(attributes, "WEIGHTS_0"), where + ".WEIGHTS_0").values;
            }
            auto corner = [&](size_t v) {
                mat4 vm = m;
                if (!jv.empty()) {
                    vm = mat4(0.0);
                    for (int k = 0; k < jc; ++k)
                        vm += wv.at(jc * v + k) * joints.at(static_cast<size_t>(jv.at(jc * v + k)));
                }
                mat3 nm = glm::transpose(glm::inverse(mat3(vm)));
                return corner_at(v, pos, nrm ? &*nrm : nullptr, tan ? &*tan : nullptr, tan_components, vm, nm);
            };

            std::vector<size_t> index;
            if (!member(prim, "indices").is_null()) {
                for (double x : reader.accessor(member(prim, "indices"), where + ".indices").values)
                    index.push_back(static_cast<size_t>(x));
            } else {
                for (size_t v = 0; v < count; ++v) index.push_back(v);
            }
            for (size_t v : index)
                if (v >= count) throw Failure{where + ": index " + std::to_string(v) + " past " + std::to_string(count)};
            std::vector<std::array<size_t, 3>> faces;
            if (mode == 4)
                for (size_t k = 0; k + 2 < index.size(); k += 3) faces.push_back({index[k], index[k + 1], index[k + 2]});
            else if (mode == 5)  // glTF §3.7.2.1: {i, i + (1 + i % 2), i + (2 − i % 2)}
                for (size_t k = 0; k + 2 < index.size(); ++k)
                    faces.push_back({index[k], index[k + 1 + k % 2], index[k + 2 - k % 2]});
            else
                for (size_t k = 1; k + 1 < index.size(); ++k) faces.push_back({index[k], index[k + 1], index[0]});
            for (const auto& f : faces) {
                Triangle t{corner(f[0]), corner(f[1]), corner(f[2])};
                if (mirrored) std::swap(t[1], t[2]);
                out.push_back(canonical(t));
            }
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

void print_corner(std::string& s, const Corner& c) {
    char buf[64];
    auto three = [&](const char* tag, int at) {
        s += tag;
        for (int k = 0; k < 3; ++k) {
            double x = c.v[at + k] == 0 ? 0.0 : c.v[at + k];  // -0 as 0
            std::snprintf(buf, sizeof buf, " %.9g", x);
            s += buf;
        }
    };
    three("p", 0);
    if (c.has_normal) three(" n", 3);
    if (c.has_tangent) three(" t", c.has_normal ? 6 : 3);
}

std::string text(const Triangle& t) {
    std::string s;
    for (int k = 0; k < 3; ++k) {
        if (k) s += " | ";
        print_corner(s, t[k]);
    }
    return s;
}

struct Tolerance {
    double position, direction;
};

// Largest difference between matching components, or nothing when the attributes differ.
std::optional<std::array<double, 2>> difference(const Triangle& a, const Triangle& b) {
    std::array<double, 2> d{0, 0};
    for (int k = 0; k < 3; ++k) {
        if (a[k].has_normal != b[k].has_normal || a[k].has_tangent != b[k].has_tangent) return std::nullopt;
        for (int c = 0; c < a[k].size(); ++c) {
            double e = std::abs(a[k].v[c] - b[k].v[c]);
            d[c < 3 ? 0 : 1] = std::max(d[c < 3 ? 0 : 1], e);
        }
    }
    return d;
}

double height(const Triangle& t) {
    vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = vec3(t[k].v[0], t[k].v[1], t[k].v[2]);
    double longest = std::max({glm::length(p[1] - p[0]), glm::length(p[2] - p[1]), glm::length(p[0] - p[2])});
    return longest > 0 ? glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) / longest : 0;
}

int compare(const std::string& path_a, const std::string& path_b, double tolerance, double direction) {
    std::vector<Triangle> a = draw_list(path_a), b = draw_list(path_b);
    vec3 lo(INFINITY), hi(-INFINITY);
    for (const auto& t : a)
        for (const auto& c : t) lo = glm::min(lo, vec3(c.v[0], c.v[1], c.v[2])), hi = glm::max(hi, vec3(c.v[0], c.v[1], c.v[2]));
    double diagonal = a.empty() ? 1.0 : std::max(glm::length(hi - lo), 1e-30);
    Tolerance tol{tolerance * diagonal, direction};

    size_t dropped_a = 0, dropped_b = 0;
    auto drop = [&](std::vector<Triangle>& list, size_t& dropped) {
        size_t before = list.size();
        std::erase_if(list, [&](const Triangle& t) { return height(t) <= tol.position; });
        dropped = before - list.size();
    };
    drop(a, dropped_a);
    drop(b, dropped_b);

    // Every rotation of each of B's triangles, by its first corner's x, so that a corner
    // that is smallest on one side and not on the other (values within the tolerance)
    // still finds its match.
    struct Entry {
        double x;
        size_t triangle;
        int rotation;
    };
    std::vector<Entry> entries;
    for (size_t i = 0; i < b.size(); ++i)
        for (int r = 0; r < 3; ++r) entries.push_back({b[i][r].v[0], i, r});
    std::sort(entries.begin(), entries.end(), [](const Entry& l, const Entry& r) { return l.x < r.x; });
    std::vector<bool> used(b.size(), false);
    std::array<double, 2> largest{0, 0};
    std::optional<size_t> unmatched_a;
    size_t missing = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        const Triangle& t = a[i];
        auto it = std::lower_bound(entries.begin(), entries.end(), t[0].v[0] - tol.position,
                                   [](const Entry& e, double x) { return e.x < x; });
        bool found = false;
        for (; it != entries.end() && it->x <= t[0].v[0] + tol.position; ++it) {
            if (used[it->triangle]) continue;
            Triangle u = b[it->triangle];
            std::rotate(u.begin(), u.begin() + it->rotation, u.end());
            auto d = difference(t, u);
            if (d && (*d)[0] <= tol.position && (*d)[1] <= tol.direction) {
                used[it->triangle] = true;
                largest = {std::max(largest[0], (*d)[0]), std::max(largest[1], (*d)[1])};
                found = true;
                break;
            }
        }
        if (!found) {
            ++missing;
            if (!unmatched_a) unmatched_a = i;
        }
    }
    size_t extra = static_cast<size_t>(std::count(used.begin(), used.end(), false));
    std::printf("%zu and %zu triangles (%zu and %zu degenerate ones left out), %zu matched; "
                "largest differences %.3g in position (tolerance %.3g), %.3g in direction (tolerance %.3g)\n",
                a.size() + dropped_a, b.size() + dropped_b, dropped_a, dropped_b, a.size() - missing, largest[0],
                tol.position, largest[1], tol.direction);
    if (unmatched_a) std::printf("first of %s without a match: %s\n", path_a.c_str(), text(a[*unmatched_a]).c_str());
    for (size_t i = 0; i < b.size(); ++i)
        if (!used[i]) {
            std::printf("first of %s without a match: %s\n", path_b.c_str(), text(b[i]).c_str());
            break;
        }
    return missing == 0 && extra == 0 ? 0 : 1;
}

int usage() {
    std::cerr << "usage: draw_list FILE\n"
                 "       draw_list --compare A B --tolerance T [--direction-tolerance U]\n";
    return 2;
}

std::optional<double> number(const std::string& s) {
    try {
        size_t used = 0;
        double v = std::stod(s, &used);
        if (used == s.size() && v >= 0) return v;
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.size() == 1 && args[0].rfind("--", 0) != 0) {
            std::string s;
            for (const auto& t : draw_list(args[0])) {
                s = text(t);
                std::puts(s.c_str());
            }
            return 0;
        }
        if (args.empty() || args[0] != "--compare" || (args.size() != 5 && args.size() != 7) || args[3] != "--tolerance")
            return usage();
        auto t = number(args[4]);
        std::optional<double> u = t;
        if (args.size() == 7) {
            if (args[5] != "--direction-tolerance") return usage();
            u = number(args[6]);
        }
        if (!t || !u) return usage();
        return compare(args[1], args[2], *t, *u);
    } catch (const Failure& f) {
        std::cerr << "draw_list: " << f.what << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "draw_list: " << e.what() << "\n";
        return 3;
    }
}
