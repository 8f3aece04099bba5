// Depfile text as Make and Ninja read it, and the names it is given on Windows.
#include "text/depfile.hpp"

#include <gtest/gtest.h>

#include "io/file_path.hpp"

namespace shrt {
namespace {

std::string depfile_of(const std::vector<DepRule>& rules) {
    std::string text, error;
    EXPECT_TRUE(make_depfile(rules, text, error)) << error;
    return text;
}

TEST(Depfile, OneRuleALineWithSpacesHashesAndDollarsEscaped) {
    EXPECT_EQ(depfile_of({{"out/a b.glb", {"in/a b.gltf", "in/#1.bin", "in/$x.png"}}, {"c.glb", {"c.gltf"}}}),
              "out/a\\ b.glb: in/a\\ b.gltf in/\\#1.bin in/$$x.png\nc.glb: c.gltf\n");
}

TEST(Depfile, BackslashesBeforeASpaceAreDoubledOthersStay) {
    // Make reads "\\\ " as a backslash and a space; a backslash before a letter is itself.
    EXPECT_EQ(depfile_of({{"a\\ b", {"c\\d"}}}), "a\\\\\\ b: c\\d\n");
}

TEST(Depfile, ADriveLetterNeedsNoEscape) {
    // Ninja and GNU Make both take "C:" followed by a name as part of the name; only a colon
    // followed by a space ends the target.
    EXPECT_EQ(depfile_of({{"C:/out/a.glb", {"C:/in dir/a.gltf"}}}), "C:/out/a.glb: C:/in\\ dir/a.gltf\n");
}

TEST(Depfile, ANewlineInANameIsRefused) {
    std::string text, error;
    EXPECT_FALSE(make_depfile({{"out.glb", {"a\nb.gltf"}}}, text, error));
    EXPECT_EQ(error, "'a\nb.gltf' cannot be named in a depfile");
}

TEST(Depfile, WindowsSeparatorsBecomeForwardSlashesAndOnlyThere) {
#ifdef _WIN32
    EXPECT_EQ(with_forward_slashes("C:\\in dir\\a.gltf"), "C:/in dir/a.gltf");
#else
    EXPECT_EQ(with_forward_slashes("odd\\name.gltf"), "odd\\name.gltf");  // a character of the name
#endif
}

}  // namespace
}  // namespace shrt
