#include <gtest/gtest.h>

#include "io/line_scanner.hpp"
#include "ops/inspect_obj.hpp"

namespace shrt {
namespace {

ObjInspection inspect(const std::string& text) {
    std::string error;
    std::optional<ObjInspection> r = inspect_obj(*memory_source(text), error);
    EXPECT_TRUE(r) << error;
    return r.value_or(ObjInspection{});
}

TEST(InspectObj, CountsWhatEachEntryListsAndMergesANameMetAgain) {
    ObjInspection r = inspect(
        "o A\nv 0 0 0\nv 2 -1 5\nvn 0 0 1\ng a1\nf 1 2 1\ng a2\nvn 0.5 0 0\nf 1 2 1\nf 2 1 2\ng a1\nv -3 4 1\nf 3 2 1\n");
    ASSERT_EQ(r.entries.size(), 3u);
    const ObjEntry& a = r.entries[0];
    EXPECT_EQ(a.statement, "o");
    EXPECT_EQ(a.name, "A");
    EXPECT_EQ(a.vertices, 2u);
    EXPECT_EQ(a.normals, 1u);
    EXPECT_EQ(a.faces, 0u);
    EXPECT_EQ(a.min, vec3(0, -1, 0));
    EXPECT_EQ(a.max, vec3(2, 0, 5));
    const ObjEntry& a1 = r.entries[1];
    EXPECT_EQ(a1.name, "a1");
    EXPECT_EQ(a1.faces, 2u);  // the second "g a1" continues it
    EXPECT_EQ(a1.vertices, 1u);
    EXPECT_EQ(a1.min, vec3(-3, 4, 1));
    EXPECT_EQ(a1.max, vec3(-3, 4, 1));
    const ObjEntry& a2 = r.entries[2];
    EXPECT_EQ(a2.faces, 2u);
    EXPECT_EQ(a2.non_unit_normals, 1u);
    EXPECT_FALSE(a2.has_bounds);
    EXPECT_TRUE(r.errors.empty());
}

TEST(InspectObj, LinesBeforeTheFirstObjectFormAnUnnamedEntryOnlyWhenThereAreAny) {
    EXPECT_TRUE(inspect("").entries.empty());
    EXPECT_EQ(inspect("# only a comment\nmtllib x.mtl\no A\n").entries.size(), 1u);
    ObjInspection r = inspect("v 1 1 1\ng\ng two names\n");
    ASSERT_EQ(r.entries.size(), 3u);
    EXPECT_EQ(r.entries[0].statement, "");
    EXPECT_EQ(r.entries[0].vertices, 1u);
    EXPECT_EQ(r.entries[1].statement, "g");
    EXPECT_EQ(r.entries[1].name, "");
    EXPECT_EQ(r.entries[2].name, "two names");
}

TEST(InspectObj, NormalsOffUnitLengthByMoreThanTheTolerance) {
    ObjInspection r = inspect("vn 1.0009 0 0\nvn 0.9991 0 0\nvn 1.0011 0 0\nvn 0 0.9989 0\nvn 0.6 0.8 0\n");
    EXPECT_EQ(r.entries.at(0).normals, 5u);
    EXPECT_EQ(r.entries.at(0).non_unit_normals, 2u);
}

TEST(InspectObj, MalformedLinesAreErrorsButStillCounted) {
    ObjInspection r = inspect("v 1 x 2\nv 1 2\nv 1 2 3 4 5 6 7 8\nvn 0 0\nvn inf 0 1\nf 1 2\nv 4 5 6 1 q\nv 7 8 9\n");
    EXPECT_EQ(r.errors, (std::vector<std::string>{"line 1: v: 'x' is not a number", "line 2: v: wrong number of values",
                                                  "line 3: v: wrong number of values",
                                                  "line 4: vn: wrong number of values", "line 5: vn holds inf",
                                                  "line 6: f: too few vertices", "line 7: v: 'q' is not a number"}));
    const ObjEntry& e = r.entries.at(0);
    EXPECT_EQ(e.vertices, 5u);
    EXPECT_EQ(e.normals, 2u);
    EXPECT_EQ(e.faces, 0u);
    EXPECT_EQ(e.min, vec3(7, 8, 9));
    EXPECT_EQ(e.max, vec3(7, 8, 9));
}

TEST(InspectObj, ListsTwentyErrorsThenCountsTheRest) {
    std::string text;
    for (int i = 0; i < 25; ++i) text += "v bad 0 0\n";
    ObjInspection r = inspect(text);
    ASSERT_EQ(r.errors.size(), 21u);
    EXPECT_EQ(r.errors[19], "line 20: v: 'bad' is not a number");
    EXPECT_EQ(r.errors[20], "5 more malformed lines");
}

TEST(InspectObj, AnOverlongLineIsAnErrorNotHeldInMemory) {
    ObjInspection r = inspect("o A\n# " + std::string(kMaxLineLength, 'x') + "\nv 1 2 3");
    EXPECT_EQ(r.errors, std::vector<std::string>{"line 2: longer than 16 MiB"});
    EXPECT_EQ(r.entries.at(0).vertices, 1u);  // the last line has no '\n'
}

}  // namespace
}  // namespace shrt
