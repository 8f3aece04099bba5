// The bytes shrt reads and writes under a German locale (decimal comma), set in the process
// itself: main() sets the global C and C++ locales to de_DE.UTF-8 before any test runs, so
// a number written or read through printf, strtod, iostreams or anything else that follows
// the locale would have a comma here where these tests expect a point. One test sets
// LC_NUMERIC alone, as a program might that wants only the locale's numbers.
// (tests/cli/locale.sh runs the shrt binary under LC_ALL=de_DE.UTF-8, but shrt never calls
// setlocale, so there every run is in the C locale whatever the environment says.)
#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <locale>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "gltf/node_table.hpp"
#include "math/compose.hpp"
#include "obj/transform_lines.hpp"
#include "report/inspect_output.hpp"
#include "text/transform_json.hpp"
#include "text/json_parse.hpp"
#include "text/json_text.hpp"
#include "text/matrix_text.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

constexpr const char* kGerman = "de_DE.UTF-8";

// Why main() could not set the German locale; empty when it did.
std::string& locale_error() {
    static std::string error;
    return error;
}

using json = nlohmann::ordered_json;

// What the locale does to numbers written the usual ways: the proof that a test in this
// state would see a comma, were shrt to write one.
std::string printf_text(double value) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", value);
    return buf;
}

// One node with numbers that need a decimal point in every output.
InspectedFile one_node_file() {
    json doc = {{"asset", {{"version", "2.0"}}},
                {"nodes",
                 {{{"name", "n"},
                   {"translation", {1.5, 0.25, -2.75}},
                   {"rotation", {0, 0, 0.6, 0.8}},
                   {"scale", {2.5, 0.5, 1.25}}}}}};
    InspectOptions options;
    options.world = true;
    std::string error;
    InspectedFile f;
    f.file = "n.gltf";
    f.format = "gltf";
    f.result = inspect_nodes(node_table_from_json(doc), options, error);
    EXPECT_TRUE(f.result) << error;
    return f;
}

std::string inspect_text(InspectFormat format) {
    InspectOutput settings;
    settings.format = format;
    settings.world = true;
    InspectedFile f = one_node_file();
    OutputBuffer out;
    InspectReport report(settings, out);
    report.begin();
    EXPECT_TRUE(report.fits(f));
    report.add(f);
    report.finish();
    return out.text();
}

// Every text path that writes or reads a number, with the bytes it must give.
void check_numbers_and_outputs() {
    // number_text
    EXPECT_EQ(format_shortest(1.5), "1.5");
    EXPECT_EQ(format_shortest(-0.1), "-0.1");
    EXPECT_EQ(format_shortest(1e-7), "1e-07");
    EXPECT_EQ(format_significant(3.14159265, 4), "3.142");
    EXPECT_EQ(join_significant({0.5, -2.25, 1e21}, 6), "0.5 -2.25 1e+21");
    std::string appended;
    append_shortest(appended, 0.125);
    appended += ' ';
    append_significant(appended, 2.0 / 3, 3);
    appended += ' ';
    append_integer(appended, -1234567);
    EXPECT_EQ(appended, "0.125 0.667 -1234567");  // no thousands separator either
    EXPECT_EQ(parse_double("1.5"), 1.5);
    EXPECT_EQ(parse_double("-2.5e-3"), -2.5e-3);
    EXPECT_EQ(parse_double("1,5"), std::nullopt);

    // JSON: shrt's writer, its quick parser, and nlohmann's own parser and serializer
    const json doc = {{"a", 1.5}, {"b", {0.25, -1e-5, 3}}};
    EXPECT_EQ(dump_json(doc), R"({"a":1.5,"b":[0.25,-1e-05,3]})");
    EXPECT_EQ(dump_json(doc, 2), "{\n  \"a\": 1.5,\n  \"b\": [0.25, -1e-05, 3]\n}");
    EXPECT_EQ(doc.dump(), R"({"a":1.5,"b":[0.25,-1e-05,3]})");
    const std::string text = R"({"a": 1.5, "b": [0.25, -1e-5, 3]})";
    std::optional<json> quick = parse_json_quickly(text);
    ASSERT_TRUE(quick);
    EXPECT_EQ((*quick)["a"].get<double>(), 1.5);
    EXPECT_EQ((*quick)["b"][1].get<double>(), -1e-5);
    json slow = json::parse(text);
    EXPECT_EQ(slow["a"].get<double>(), 1.5);
    EXPECT_EQ(slow["b"][1].get<double>(), -1e-5);

    // matrix text
    MatrixParse parsed = parse_matrix("1.5 0 0 0  0 2.25 0 0  0 0 -0.5 0  0.125 2 3 1", Layout::column_major);
    ASSERT_TRUE(parsed.matrix) << parsed.error;
    EXPECT_EQ((*parsed.matrix)[0][0], 1.5);
    EXPECT_EQ((*parsed.matrix)[3][0], 0.125);
    EXPECT_EQ(format_matrix(*parsed.matrix, Layout::column_major), "1.5 0 0 0 0 2.25 0 0 0 0 -0.5 0 0.125 2 3 1");
    EXPECT_EQ(format_matrix(*parsed.matrix, Layout::row_major), "1.5 0 0 0.125 0 2.25 0 2 0 0 -0.5 3 0 0 0 1");
    EXPECT_FALSE(parse_matrix("1,5 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1", Layout::column_major).matrix);  // 17 numbers

    // OBJ numbers, read and written: shortest float32 text, and 9 digits of the double
    const mat4 move = compose(vec3(0.25, -0.5, 1.0), mat3(1.0), Shear{}, vec3(2.0, 1.0, 1.0));
    const std::string obj = "v 1.5 2.25 -0.5\nvn 0.6 0.8 0\nvt 0.5 0.5\n";
    for (auto [precision, expected] :
         {std::pair{0, "v 3.25 1.75 0.5\nvn 0.35112345 0.9363292 0\nvt 0.5 0.5\n"},
          std::pair{9, "v 3.25 1.75 0.5\nvn 0.351123442 0.936329178 0\nvt 0.5 0.5\n"}}) {
        std::string out;
        ObjCounts counts;
        ChunkOutcome outcome = ObjLineTransform(move, precision).rewrite(obj, out, counts);
        EXPECT_TRUE(outcome.ok) << outcome.error;
        EXPECT_EQ(out, expected) << "precision " << precision;
    }

    // decompose's text and JSON; the stream is made here, so it has the German global locale
    const mat4 m = compose(vec3(0.1, 0.2, 0.3), mat3(1.0), Shear{0.5, 0, 0}, vec3(1.5, 2.25, -0.5));
    Convention convention;
    TransformReport report = report_transform(m, convention);
    std::ostringstream decompose_text;
    write_transform_text(decompose_text, report, convention, 6);
    EXPECT_EQ(decompose_text.str(),
              "translation           0.1 0.2 0.3\n"
              "quaternion xyzw       0 0 0 1\n"
              "euler xyz (deg)       0 0 0\n"
              "scale                 1.5 2.25 -0.5\n"
              "shear xy xz yz        0.5 0 0\n"
              "determinant           -1.6875\n"
              "reconstruction error  0\n"
              "flags                 shear reflection non_uniform_scale\n");
    EXPECT_EQ(dump_json(transform_json(report, convention)),
              R"({"translation":[0.1,0.2,0.3],"rotation":{"quaternion":[0,0,0,1],"euler":{"xyz":[0,0,0]}},)"
              R"("scale":[1.5,2.25,-0.5],"shear":{"xy":0.5,"xz":0,"yz":0},"determinant":-1.6875,)"
              R"("reconstruction_error":0,"flags":["shear","reflection","non_uniform_scale"]})");

    // inspect's text, JSON and CSV
    EXPECT_EQ(inspect_text(InspectFormat::text),
              "n.gltf (gltf): 1 node, 0 with matrices, 0 with shear, 0 mirrored\n"
              "  node  name  parent  source  translation     quaternion xyzw  euler xyz (deg)  scale         "
              "shear xy xz yz  det     error  flags\n"
              "     0  n          -  trs     1.5 0.25 -2.75  0 0 0.6 0.8      0 0 73.7398      2.5 0.5 1.25  "
              "0 0 0           1.5625  0      non_uniform_scale\n"
              "  world transforms:\n"
              "  node  name  parent  source  translation     quaternion xyzw  euler xyz (deg)  scale         "
              "shear xy xz yz  det     error        flags\n"
              "     0  n          -  trs     1.5 0.25 -2.75  0 0 0.6 0.8      0 0 73.7398      2.5 0.5 1.25  "
              "0 0 0           1.5625  1.61487e-16  non_uniform_scale\n");
    EXPECT_EQ(inspect_text(InspectFormat::json), R"({
  "shrt": ")" SHRT_VERSION R"(",
  "files": [
    {
      "file": "n.gltf",
      "format": "gltf",
      "convention": {
        "order": ["xyz"],
        "frame": "extrinsic",
        "unit": "deg",
        "reflection": "auto"
      },
      "nodes": [
        {
          "index": 0,
          "name": "n",
          "parent": null,
          "source": "trs",
          "translation": [1.5, 0.25, -2.75],
          "rotation": {
            "quaternion": [0, 0, 0.6, 0.8],
            "euler": {
              "xyz": [0, 0, 73.73979529168804]
            }
          },
          "scale": [2.5, 0.5, 1.25],
          "shear": {
            "xy": 0,
            "xz": 0,
            "yz": 0
          },
          "determinant": 1.5625,
          "reconstruction_error": 0,
          "flags": ["non_uniform_scale"],
          "world": {
            "translation": [1.5, 0.25, -2.75],
            "rotation": {
              "quaternion": [0, 0, 0.6, 0.7999999999999999],
              "euler": {
                "xyz": [0, 0, 73.73979529168804]
              }
            },
            "scale": [2.5, 0.5, 1.25],
            "shear": {
              "xy": 0,
              "xz": 0,
              "yz": 0
            },
            "determinant": 1.5625,
            "reconstruction_error": 1.6148698540002277e-16,
            "flags": ["non_uniform_scale"]
          }
        }
      ]
    }
  ]
}
)");
    EXPECT_EQ(inspect_text(InspectFormat::csv),
              "file,index,name,parent,source,tx,ty,tz,qx,qy,qz,qw,euler_xyz_1,euler_xyz_2,euler_xyz_3,sx,sy,sz,"
              "shear_xy,shear_xz,shear_yz,determinant,reconstruction_error,flags,"
              "world_tx,world_ty,world_tz,world_qx,world_qy,world_qz,world_qw,"
              "world_euler_xyz_1,world_euler_xyz_2,world_euler_xyz_3,world_sx,world_sy,world_sz,"
              "world_shear_xy,world_shear_xz,world_shear_yz,world_determinant,world_reconstruction_error,world_flags\n"
              "n.gltf,0,n,,trs,1.5,0.25,-2.75,0,0,0.6,0.8,0,0,73.73979529168804,2.5,0.5,1.25,0,0,0,1.5625,0,"
              "non_uniform_scale,1.5,0.25,-2.75,0,0,0.6,0.7999999999999999,0,0,73.73979529168804,2.5,0.5,1.25,"
              "0,0,0,1.5625,1.6148698540002277e-16,non_uniform_scale\n");
}

// The global C and C++ locales, put back as they were when a test is done.
class LocaleTest : public ::testing::Test {
protected:
    void SetUp() override {
#ifdef _WIN32
        GTEST_SKIP() << "the C runtime of Windows names its locales otherwise (de-DE), and has no de_DE.UTF-8";
#endif
        ASSERT_TRUE(locale_error().empty()) << locale_error();
        saved_c_ = std::setlocale(LC_ALL, nullptr);
        saved_cpp_ = std::locale();
    }
    void TearDown() override {
        std::locale::global(saved_cpp_);
        std::setlocale(LC_ALL, saved_c_.c_str());
    }

private:
    std::string saved_c_;
    std::locale saved_cpp_;
};

TEST_F(LocaleTest, GermanCAndCppLocales) {
    // The locales main() set are in force: printf, strtod and a new stream use the comma.
    EXPECT_STREQ(std::localeconv()->decimal_point, ",");
    EXPECT_EQ(printf_text(1.5), "1,50");
    EXPECT_EQ(std::strtod("1,5", nullptr), 1.5);
    std::ostringstream stream;
    stream << 1.5 << ' ' << 1234567;
    EXPECT_EQ(stream.str(), "1,5 1.234.567");
    check_numbers_and_outputs();
}

TEST_F(LocaleTest, GermanNumbersAlone) {
    std::locale::global(std::locale::classic());  // also sets the C locale to "C"
    ASSERT_NE(std::setlocale(LC_NUMERIC, kGerman), nullptr);
    EXPECT_STREQ(std::localeconv()->decimal_point, ",");
    EXPECT_EQ(printf_text(1.5), "1,50");
    EXPECT_EQ(std::strtod("1,5", nullptr), 1.5);
    check_numbers_and_outputs();
}

}  // namespace
}  // namespace shrt

// The German locales first, before anything (a serializer, a stream) can read the locale.
// If they cannot be set, every test fails saying so: a run in the C locale would prove
// nothing.
int main(int argc, char** argv) {
    if (std::setlocale(LC_ALL, shrt::kGerman) == nullptr) {
        shrt::locale_error() = std::string("the ") + shrt::kGerman +
                               " locale is not installed (setlocale failed): .ci/deps generates it";
    } else {
        try {
            std::locale::global(std::locale(shrt::kGerman));
        } catch (const std::exception& e) {
            shrt::locale_error() = std::string("std::locale(\"") + shrt::kGerman + "\") failed: " + e.what() +
                                   "; .ci/deps generates the locale";
        }
    }
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
