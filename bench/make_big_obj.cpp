// Writes a large Wavefront OBJ file for whole-run benchmarks (bench/obj_apply):
//
//   make_big_obj --mb M [--seed S] OUT
//
// About M MB (1 MB = 1,000,000 bytes; at least that, ending on a whole object) of the mix
// an exporter writes for triangulated meshes: objects of 32×32-vertex grid patches, each
// with its `v` lines (6 decimals, as Blender writes them), `vt` (6 decimals), `vn` (4
// decimals, unit length), then `usemtl`, `s` and two triangles per grid cell as
// `f v/vt/vn v/vt/vn v/vt/vn`, with indices that grow through the file. The bytes depend
// only on the arguments (bench/bench_random.hpp; values from + - * / and sqrt only).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_random.hpp"

namespace {

[[noreturn]] void usage(const char* message) {
    if (message) std::fprintf(stderr, "make_big_obj: %s\n", message);
    std::fprintf(stderr, "usage: make_big_obj --mb M [--seed S] OUT\n");
    std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
    double mb = -1;
    uint64_t seed = 20240611;
    const char* out_path = nullptr;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if ((a == "--mb" || a == "--seed") && i + 1 >= argc) usage("option needs a value");
        if (a == "--mb") mb = std::atof(argv[++i]);
        else if (a == "--seed") seed = std::strtoull(argv[++i], nullptr, 10);
        else if (!a.empty() && a[0] == '-') usage("unknown option");
        else if (!out_path) out_path = argv[i];
        else usage("one OUT only");
    }
    if (!out_path || !(mb >= 0)) usage(nullptr);
    std::FILE* out = std::fopen(out_path, "wb");
    if (!out) usage("cannot open OUT");
    std::setvbuf(out, nullptr, _IOFBF, 1 << 20);

    constexpr int kSide = 32;  // vertices per patch side
    const auto target = static_cast<uint64_t>(mb * 1e6);
    bench::Random rng(seed);
    uint64_t written = 0, base = 0, objects = 0;
    char line[160];
    auto put = [&](int n) {
        std::fwrite(line, 1, static_cast<size_t>(n), out);
        written += static_cast<uint64_t>(n);
    };
    put(std::snprintf(line, sizeof line, "# make_big_obj --mb %g --seed %llu\nmtllib scene.mtl\n", mb,
                      static_cast<unsigned long long>(seed)));
    while (written < target) {
        put(std::snprintf(line, sizeof line, "o Patch.%llu\n", static_cast<unsigned long long>(objects++)));
        const double ox = rng.uniform(-100, 100), oy = rng.uniform(-100, 100), oz = rng.uniform(-10, 10);
        for (int r = 0; r < kSide; ++r)
            for (int c = 0; c < kSide; ++c)
                put(std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", ox + c * 0.25, oy + r * 0.25,
                                  oz + rng.uniform(-1, 1)));
        for (int r = 0; r < kSide; ++r)
            for (int c = 0; c < kSide; ++c)
                put(std::snprintf(line, sizeof line, "vt %.6f %.6f\n", c / (kSide - 1.0), r / (kSide - 1.0)));
        for (int k = 0; k < kSide * kSide; ++k) {
            double x = rng.uniform(-0.3, 0.3), y = rng.uniform(-0.3, 0.3), z = 1.0;
            double n = std::sqrt(x * x + y * y + z * z);
            put(std::snprintf(line, sizeof line, "vn %.4f %.4f %.4f\n", x / n, y / n, z / n));
        }
        put(std::snprintf(line, sizeof line, "usemtl Material.%llu\ns 1\n", static_cast<unsigned long long>(objects % 8)));
        for (int r = 0; r + 1 < kSide; ++r)
            for (int c = 0; c + 1 < kSide; ++c) {
                unsigned long long a = base + static_cast<uint64_t>(r * kSide + c) + 1, b = a + 1, d = a + kSide,
                                   e = d + 1;
                put(std::snprintf(line, sizeof line, "f %llu/%llu/%llu %llu/%llu/%llu %llu/%llu/%llu\n", a, a, a, b, b,
                                  b, e, e, e));
                put(std::snprintf(line, sizeof line, "f %llu/%llu/%llu %llu/%llu/%llu %llu/%llu/%llu\n", a, a, a, e, e,
                                  e, d, d, d));
            }
        base += kSide * kSide;
    }
    if (std::fclose(out) != 0) usage("cannot write OUT");
    std::fprintf(stderr, "make_big_obj: %s: %llu bytes, %llu objects, %llu vertices\n", out_path,
                 static_cast<unsigned long long>(written), static_cast<unsigned long long>(objects),
                 static_cast<unsigned long long>(base));
    return 0;
}
