// The streaming OBJ rewriter on strings: what each statement becomes, what is kept byte for
// byte, errors with their line numbers, and the same bytes whatever the chunking.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "math/compose.hpp"
#include "math/quaternion.hpp"
#include "obj/apply_obj.hpp"
#include "text/printable.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

struct Applied {
    std::string out;
    ObjApplyResult result;
};

Applied run(std::string_view input, const mat4& m, int precision = 0, size_t chunk = 1 << 20, unsigned threads = 2,
        size_t max_line = 1 << 20) {
    StringStream in(input);
    StringSink sink;
    ObjApplyOptions o;
    o.transform = m;
    o.precision = precision;
    o.chunks.chunk_bytes = chunk;
    o.chunks.threads = threads;
    o.chunks.max_line = max_line;
    Applied r;
    r.result = apply_obj(in, sink, o);
    r.out = sink.bytes();
    return r;
}

std::string apply_ok(std::string_view input, const mat4& m, int precision = 0) {
    Applied r = run(input, m, precision);
    EXPECT_TRUE(r.result.run.ok()) << r.result.run.line << ": " << r.result.run.error;
    return r.out;
}

mat4 translate(double x, double y, double z) { return compose(vec3(x, y, z), mat3(1.0), Shear{}, vec3(1.0)); }
mat4 scale(double x, double y, double z) { return compose(vec3(0.0), mat3(1.0), Shear{}, vec3(x, y, z)); }

TEST(ApplyObj, VerticesMoveAndEverythingElseIsCopied) {
    const std::string in =
        "# made by hand\n"
        "mtllib  scene.mtl\n"
        "o Box\n"
        "v 1 2 3\n"
        "vt\t0.5   0.25\n"
        "vp 0.1 0.2 0.3\n"
        "vn 0 0 1\n"
        "g side  top\n"
        "usemtl Red\n"
        "s off\n"
        "f 1/1/1 2/2/1 3/3/1\n"
        "l 1 2 3\n"
        "p 1\n"
        "curv2 1 2\n"
        "\n"
        "   \n";
    std::string want = in;
    want.replace(want.find("v 1 2 3"), 7, "v 2 2 3");
    EXPECT_EQ(apply_ok(in, translate(1, 0, 0)), want);
}

TEST(ApplyObj, EmptyFileGivesEmptyOutput) {
    Applied r = run("", scale(2, 2, 2));
    EXPECT_TRUE(r.result.run.ok());
    EXPECT_EQ(r.out, "");
}

TEST(ApplyObj, LineEndingsAndAMissingFinalNewlineAreKept) {
    EXPECT_EQ(apply_ok("v 1 2 3\r\nvt 0 1\r\nv 1 1 1\nv 0 0 0", translate(0, 1, 0)),
              "v 1 3 3\r\nvt 0 1\r\nv 1 2 1\nv 0 1 0");
    EXPECT_EQ(apply_ok("v 1 2 3\r", translate(0, 1, 0)), "v 1 3 3\r");
}

TEST(ApplyObj, SeparatorsCommentsAndLeadingBlanksOfRewrittenLinesStay) {
    EXPECT_EQ(apply_ok("  v\t1   2 \t3   # corner\n", scale(2, 2, 2)), "  v\t2   4 \t6   # corner\n");
    EXPECT_EQ(apply_ok("v 1 2 3#x\n", scale(2, 2, 2)), "v 2 4 6#x\n");
    EXPECT_EQ(apply_ok("vn 0 0 2 # up\r\n", scale(2, 2, 2)), "vn 0 0 1 # up\r\n");
}

TEST(ApplyObj, ScientificNotationAndSignsParse) {
    EXPECT_EQ(apply_ok("v 1e2 -2.5E-3 +3\n", scale(2, 2, 2)), "v 200 -0.005 6\n");
}

// w is the homogeneous coordinate: M·(x, y, z, w), so the translation is scaled by w and
// w itself stays; colours after xyz or xyzw are kept as written.
TEST(ApplyObj, HomogeneousWAndVertexColours) {
    const mat4 m = translate(1, 0, 0);
    EXPECT_EQ(apply_ok("v 1 2 3 2\n", m), "v 3 2 3 2\n");
    EXPECT_EQ(apply_ok("v 1 2 3 0.5 0.25 1.000\n", m), "v 2 2 3 0.5 0.25 1.000\n");
    EXPECT_EQ(apply_ok("v 1 2 3 0.5 0.9 0.8 0.7\n", m), "v 1.5 2 3 0.5 0.9 0.8 0.7\n");
}

TEST(ApplyObj, NumbersAreShortestAtFloatPrecisionByDefault) {
    const mat4 identity(1.0);
    EXPECT_EQ(apply_ok("v 0.1 0.123456789 -0\n", identity), "v 0.1 0.12345679 0\n");
    // 1/3 as a double prints 17 digits; as the float it reads back as, 9 or fewer.
    EXPECT_EQ(apply_ok("v 1 0 0\n", scale(1.0 / 3.0, 1, 1)), "v 0.33333334 0 0\n");
    // Outside float range the double is written, not "inf".
    EXPECT_EQ(apply_ok("v 1e39 0 0\n", identity), "v 1e+39 0 0\n");
}

TEST(ApplyObj, PrecisionGivesSignificantDigitsOfTheDouble) {
    EXPECT_EQ(apply_ok("v 1 0 0\n", scale(1.0 / 3.0, 1, 1), 3), "v 0.333 0 0\n");
    EXPECT_EQ(apply_ok("v 1 0 0\n", scale(1.0 / 3.0, 1, 1), 17), "v 0.33333333333333331 0 0\n");
    EXPECT_EQ(apply_ok("v 0.00001 0 0\n", mat4(1.0), 3), "v 1e-05 0 0\n");
}

// Under diag(2, 1, 1) the normal matrix is cof = diag(1, 2, 2): (1, 1, 0) → (1, 2, 0)/√5.
TEST(ApplyObj, NormalUnderNonUniformScaleExactly) {
    EXPECT_EQ(apply_ok("vn 1 1 0\n", scale(2, 1, 1)), "vn 0.4472136 0.8944272 0\n");
    EXPECT_EQ(apply_ok("vn 1 1 0\n", scale(2, 1, 1), 17), "vn 0.44721359549995793 0.89442719099991586 0\n");
    // A translation leaves normals alone; they are normalised.
    EXPECT_EQ(apply_ok("vn 0 3 4\n", translate(5, 6, 7)), "vn 0 0.6 0.8\n");
}

TEST(ApplyObj, ZeroScaleLeavesANormalThatVanishesAndCountsIt) {
    Applied r = run("v 1 2 3\nvn 0 1 0\nvn 1 0 0\nvn 3 4 0\n", scale(1, 0, 1));
    ASSERT_TRUE(r.result.run.ok());
    // cof(diag(1, 0, 1)) = diag(0, 1, 0): only the y part of a normal survives.
    EXPECT_EQ(r.out, "v 1 0 3\nvn 0 1 0\nvn 1 0 0\nvn 0 1 0\n");
    EXPECT_EQ(r.result.counts.zero_normals, 1u);
    EXPECT_EQ(r.result.counts.normals, 2u);
    EXPECT_EQ(r.result.counts.vertices, 1u);
    EXPECT_EQ(r.result.counts.faces_reversed, 0u);  // det 0 is no mirror
}

TEST(ApplyObj, MirrorReversesFacesKeepingGroupsAndSeparators) {
    const std::string in =
        "v 1 2 3\n"
        "vn 1 0 0\n"
        "f 1 2 3 4\n"
        "f 1/1/1 2/2/2 3/3/3\n"
        "f 1//1  2//2\t3//3 # tri\r\n"
        "f -4 -3 -2 -1\n"
        "f 7/-1 8/-2 9/-3 10/-4 11/-5\n"
        "l 1 2 3\n";
    const std::string want =
        "v -1 2 3\n"
        "vn -1 0 0\n"
        "f 1 4 3 2\n"
        "f 1/1/1 3/3/3 2/2/2\n"
        "f 1//1  3//3\t2//2 # tri\r\n"
        "f -4 -1 -2 -3\n"
        "f 7/-1 11/-5 10/-4 9/-3 8/-2\n"
        "l 1 2 3\n";
    Applied r = run(in, scale(-1, 1, 1));
    ASSERT_TRUE(r.result.run.ok());
    EXPECT_EQ(r.out, want);
    EXPECT_EQ(r.result.counts.faces_reversed, 5u);
    // Without a mirror faces are copied.
    EXPECT_EQ(apply_ok("f 1 2 3 4\n", scale(1, 2, 3)), "f 1 2 3 4\n");
    // A mirror twice over is none.
    EXPECT_EQ(apply_ok("f 1 2 3 4\n", scale(-1, -1, 1)), "f 1 2 3 4\n");
}

TEST(ApplyObj, BadNumbersAndCountsAreErrorsWithTheirLine) {
    struct Case {
        std::string in;
        uint64_t line;
        std::string error;
    } cases[] = {
        {"v 1 2 3\nv 1 x 3\n", 2, "v: 'x' is not a number"},
        {"# a\n\nv 1 2\n", 3, "v: expected 3, 4, 6 or 7 numbers, got 2"},
        {"v 1 2 3 4 5\n", 1, "v: expected 3, 4, 6 or 7 numbers, got 5"},
        {"v 1 2 3 4 5 6 7 8\n", 1, "v: expected 3, 4, 6 or 7 numbers, got more than 7"},
        {"vn 1 0\r\n", 1, "vn: expected 3 numbers, got 2"},
        {"vn 1 0 0 0\n", 1, "vn: expected 3 numbers, got 4"},
        {"v 1 2 3 w\n", 1, "v: 'w' is not a number"},
        {"v 1,5 2 3\n", 1, "v: '1,5' is not a number"},
        {"v 1 2 \\\n3\n", 1, "v: line continuations ('\\') are not supported here"},
    };
    for (const Case& c : cases) {
        Applied r = run(c.in, mat4(1.0));
        EXPECT_EQ(r.result.run.failure, LinePipelineResult::Failure::line) << c.in;
        EXPECT_EQ(r.result.run.line, c.line) << c.in;
        EXPECT_EQ(r.result.run.error, c.error) << c.in;
        EXPECT_EQ(r.out, "") << c.in;  // one chunk: nothing of it is written
    }
}

// UTF-16 and binary data hold no statement apply_obj would recognise: copied, their
// vertices would come out untransformed. They are refused as inspect and lint refuse them.
TEST(ApplyObj, TextThatIsNotObjIsRefused) {
    using namespace std::string_literals;
    struct Case {
        std::string in;
        uint64_t line;  // 0: the file as a whole
        std::string error;
    } cases[] = {
        {"\xFF\xFEv\0 \0001\0 \0002\0 \0003\0\n\0"s, 0, "UTF-16 text (byte-order mark FF FE); OBJ must be ASCII or UTF-8"},
        {"\xFE\xFF\0v\0 \0001\0 \0002\0 \0003\0\n"s, 0, "UTF-16 text (byte-order mark FE FF); OBJ must be ASCII or UTF-8"},
        {"v\0 \0001\0 \0002\0 \0003\0\n\0"s, 1, "NUL byte: binary data, not OBJ text"},  // UTF-16 without a mark
        {"v 1 2 3\nv 1 0\0 0\n"s, 2, "NUL byte: binary data, not OBJ text"},
    };
    for (const Case& c : cases) {
        Applied r = run(c.in, scale(2, 2, 2));
        EXPECT_EQ(r.result.run.failure, LinePipelineResult::Failure::line) << printable(c.in);
        EXPECT_EQ(r.result.run.line, c.line) << printable(c.in);
        EXPECT_EQ(r.result.run.error, c.error) << printable(c.in);
        EXPECT_EQ(r.out, "") << printable(c.in);
    }
    // A NUL byte in a later chunk: the line counts on from the chunks before it.
    Applied later = run("v 1 2 3\nv 4 5 6\n# x\0\n"s, scale(2, 2, 2), 0, 8, 2);
    EXPECT_EQ(later.result.run.line, 3u);
    EXPECT_EQ(later.result.run.error, "NUL byte: binary data, not OBJ text");
    // A byte-order mark is one only where the file starts: FF FE later is a NUL-free
    // comment, copied as written (it is not UTF-8, but neither is it a statement).
    EXPECT_EQ(apply_ok("v 1 2 3\n# \xFF\xFE\n", scale(2, 2, 2)), "v 2 4 6\n# \xFF\xFE\n");
}

// A UTF-8 byte-order mark is not part of the first statement: its vertex moves too (inspect
// and lint count it as a vertex).
TEST(ApplyObj, Utf8ByteOrderMarkIsKeptAndTheFirstLineRewritten) {
    EXPECT_EQ(apply_ok("\xEF\xBB\xBFv 1 2 3\nv 1 1 1\n", scale(2, 2, 2)), "\xEF\xBB\xBFv 2 4 6\nv 2 2 2\n");
    // Only where the file starts: later it is a byte sequence like any other.
    Applied later = run("v 1 2 3\n\xEF\xBB\xBFv 1 1 1\n", scale(2, 2, 2), 0, 8, 2);
    EXPECT_TRUE(later.result.run.ok());
    EXPECT_EQ(later.out, "v 2 4 6\n\xEF\xBB\xBFv 1 1 1\n");
}

TEST(ApplyObj, LinesOverTheLimitAreErrorsWithTheirLine) {
    std::string long_comment = "#" + std::string(100, 'x') + "\n";
    for (size_t chunk : {size_t(7), size_t(64), size_t(1) << 20}) {
        Applied r = run("v 1 2 3\nvt 0 0\n" + long_comment + "v 1 2 3\n", mat4(1.0), 0, chunk, 2, 64);
        EXPECT_EQ(r.result.run.failure, LinePipelineResult::Failure::line) << chunk;
        EXPECT_EQ(r.result.run.line, 3u) << chunk;
        EXPECT_EQ(r.result.run.error, "line longer than 64 bytes") << chunk;
    }
    // The default limit is 1 MiB before the '\n' ('\r' included): exactly that passes.
    std::string at_limit = "#" + std::string((1 << 20) - 1, 'y');
    EXPECT_EQ(apply_ok(at_limit + "\n", mat4(1.0)).size(), (1u << 20) + 1);
    EXPECT_EQ(run(at_limit + "\r\n", mat4(1.0)).result.run.line, 1u);
    Applied over = run("v 0 0 0\n" + at_limit + "y", mat4(1.0));
    EXPECT_EQ(over.result.run.line, 2u);
    EXPECT_EQ(over.result.run.error, "line longer than 1 MiB");
}

// A random file of every kind of line, CRLF and LF mixed, no final newline: the bytes do
// not depend on the number of threads or on where chunks are cut.
TEST(ApplyObj, SameBytesWhateverTheThreadsAndChunks) {
    const uint64_t seed = 20240901;
    test::Random rng(seed);
    std::string in;
    for (int i = 0; i < 3000; ++i) {
        int kind = rng.integer(0, 9);
        auto num = [&] { return std::to_string(rng.uniform(-100, 100)); };
        if (kind <= 2) in += "v " + num() + " " + num() + " " + num();
        else if (kind == 3) in += "vn " + num() + "  " + num() + "\t" + num() + " # n";
        else if (kind == 4) in += "vt " + num() + " " + num();
        else if (kind <= 6) in += "f " + std::to_string(i) + "/1/2 -1/-1/-1 3//4 5";
        else if (kind == 7) in += "# " + std::string(static_cast<size_t>(rng.integer(0, 200)), 'c');
        else if (kind == 8) in += "v " + num() + " " + num() + " " + num() + " 0.5 0.5 0.5";
        in += rng.coin() ? "\r\n" : "\n";
    }
    in += "v 1 2 3";
    const mat4 m = compose(vec3(1, -2, 3), matrix_from_quaternion(rng.rotation()), Shear{0.3, 0, -0.2}, vec3(-2, 1, 0.5));
    Applied base = run(in, m, 0, 1 << 20, 1);
    ASSERT_TRUE(base.result.run.ok()) << test::seed_note(seed);
    EXPECT_GT(base.result.counts.faces_reversed, 0u);
    for (size_t chunk : {size_t(1), size_t(7), size_t(100), size_t(4096)}) {
        for (unsigned threads : {1u, 2u, 3u}) {
            Applied r = run(in, m, 0, chunk, threads);
            ASSERT_TRUE(r.result.run.ok()) << chunk << " " << threads;
            EXPECT_EQ(r.out, base.out) << "chunk " << chunk << ", threads " << threads << ", " << test::seed_note(seed);
            EXPECT_EQ(r.result.counts.vertices, base.result.counts.vertices);
            EXPECT_EQ(r.result.counts.normals, base.result.counts.normals);
            EXPECT_EQ(r.result.counts.faces_reversed, base.result.counts.faces_reversed);
        }
    }
    // The line number of an error far into the file is the same too.
    std::string bad = in + "\nv 1 2 oops\n";
    const uint64_t bad_line = static_cast<uint64_t>(std::count(in.begin(), in.end(), '\n')) + 2;
    for (size_t chunk : {size_t(1), size_t(7), size_t(100), size_t(1) << 20}) {
        Applied r = run(bad, m, 0, chunk, 2);
        EXPECT_EQ(r.result.run.line, bad_line) << chunk;
        EXPECT_EQ(r.result.run.error, "v: 'oops' is not a number");
    }
}

class FailingSink final : public ByteSink {
public:
    bool write(std::string_view, std::string& error) override {
        error = "write failed: No space left on device";
        return false;
    }
};

class FailingStream final : public ByteStream {
public:
    bool read(char* buffer, size_t capacity, size_t& got, std::string& error) override {
        if (calls_++ == 0) {
            got = std::min<size_t>(capacity, 8);
            std::memcpy(buffer, "v 1 2 3\n", got);
            return true;
        }
        error = "read failed: Input/output error";
        return false;
    }

private:
    int calls_ = 0;
};

TEST(ApplyObj, ReadAndWriteFailuresAreReported) {
    StringStream in("v 1 2 3\n");
    FailingSink sink;
    ObjApplyResult w = apply_obj(in, sink, ObjApplyOptions{});
    EXPECT_EQ(w.run.failure, LinePipelineResult::Failure::write);
    EXPECT_EQ(w.run.error, "write failed: No space left on device");

    FailingStream failing;
    StringSink out;
    ObjApplyOptions o;
    o.chunks.chunk_bytes = 4;
    ObjApplyResult r = apply_obj(failing, out, o);
    EXPECT_EQ(r.run.failure, LinePipelineResult::Failure::read);
    EXPECT_EQ(r.run.error, "read failed: Input/output error");
}

}  // namespace
}  // namespace shrt
