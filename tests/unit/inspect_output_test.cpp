// inspect's report written whole (add) and in parts (rows made apart, as the command
// does on several threads for a large file): the same bytes in every format.
#include <gtest/gtest.h>

#include "gltf/node_table.hpp"
#include "report/inspect_output.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// A chain of n nodes, n0 to n<n-1>, the last named `last_name` when it is given.
InspectedFile chain_file(int n, const std::string& last_name = "") {
    json doc = {{"asset", {{"version", "2.0"}}}};
    for (int i = 0; i < n; ++i) {
        json node = {{"name", i + 1 == n && !last_name.empty() ? last_name : "n" + std::to_string(i)}};
        if (i + 1 < n) node["children"] = {i + 1};
        if (i % 3 == 0) node["matrix"] = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, -1, 0, i, 1, 2, 1};
        if (i % 3 == 1) node["rotation"] = {0, 0, 0.6, 0.8};
        doc["nodes"].push_back(node);
    }
    InspectOptions options;
    options.world = true;
    std::string error;
    InspectedFile f;
    f.file = "chain, \"big\".gltf";
    f.format = "gltf";
    f.result = inspect_nodes(node_table_from_json(doc), options, error);
    return f;
}

std::string whole(const InspectOutput& settings, const InspectedFile& f) {
    OutputBuffer out;
    InspectReport report(settings, out);
    report.begin();
    EXPECT_TRUE(report.fits(f));
    report.add(f);
    report.finish();
    return out.text();
}

std::string in_parts(const InspectOutput& settings, const InspectedFile& f, const std::vector<size_t>& cuts) {
    OutputBuffer out;
    InspectReport report(settings, out);
    report.begin();
    EXPECT_TRUE(report.fits(f));
    EXPECT_TRUE(report.has_rows(f));
    report.begin_rows(f);
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
        std::string block;
        report.rows(f, cuts[i], cuts[i + 1], block);
        out.append(block);
    }
    report.end_rows(f);
    report.finish();
    return out.text();
}

TEST(InspectReport, RowsMadeApartGiveTheBytesOfTheWhole) {
    const InspectedFile f = chain_file(700);
    for (InspectFormat format : {InspectFormat::json, InspectFormat::jsonl, InspectFormat::csv}) {
        InspectOutput settings;
        settings.world = true;
        settings.format = format;
        const std::string expected = whole(settings, f);
        EXPECT_EQ(in_parts(settings, f, {0, 1, 2, 300, 699, 700}), expected) << static_cast<int>(format);
        EXPECT_EQ(in_parts(settings, f, {0, 700}), expected) << static_cast<int>(format);
        if (format == InspectFormat::json) {
            json doc = json::parse(expected);
            EXPECT_EQ(doc["files"][0]["nodes"].size(), 700u);
            EXPECT_EQ(doc["files"][0]["nodes"][699]["name"], "n699");
        }
    }
}

std::string text_in_parts(const InspectOutput& settings, const InspectedFile& f, const std::vector<size_t>& cuts) {
    OutputBuffer out;
    InspectReport report(settings, out);
    report.begin();
    std::vector<InspectReport::TextBlock> blocks;
    for (size_t i = 0; i + 1 < cuts.size(); ++i) blocks.push_back(report.text_block(f, cuts[i], cuts[i + 1]));
    if (report.begin_text(f, blocks)) {
        for (const InspectReport::TextBlock& b : blocks) report.text_rows(b, false, out.text());
        if (settings.world) {
            report.world_header();
            for (const InspectReport::TextBlock& b : blocks) report.text_rows(b, true, out.text());
        }
    }
    report.finish();
    return out.text();
}

// The widest name is the last node's, in the last block: every block is formatted with the
// widths of them all.
TEST(InspectReport, TextTableMadeInBlocksGivesTheBytesOfTheWhole) {
    const InspectedFile f = chain_file(700, "the last node of the chain");
    for (bool world : {false, true}) {
        InspectOutput settings;
        settings.world = world;
        const std::string expected = whole(settings, f);
        EXPECT_EQ(text_in_parts(settings, f, {0, 1, 2, 300, 699, 700}), expected) << world;
        EXPECT_EQ(text_in_parts(settings, f, {0, 700}), expected) << world;
        // name 26 wide, then two spaces, then parent right-aligned in 6
        EXPECT_NE(expected.find("\n     0  n0" + std::string(24 + 2 + 5, ' ') + "-  matrix  0 1 2 "), std::string::npos);
        EXPECT_NE(expected.find("\n   699  the last node of the chain" + std::string(2 + 3, ' ') + "698  matrix  699 1 2 "),
                  std::string::npos);
        EXPECT_EQ(expected.find("world transforms:") != std::string::npos, world);
    }
    const InspectedFile none = chain_file(0);
    EXPECT_EQ(text_in_parts(InspectOutput{}, none, {0, 0}), whole(InspectOutput{}, none));
    EXPECT_EQ(whole(InspectOutput{}, none), "chain, \"big\".gltf (gltf): 0 nodes, 0 with matrices, 0 with shear, 0 mirrored\n");
}

// A block's rows written in pieces (of 1, 2 and 7 rows) give the same bytes; pieces are
// bounded in bytes: a name of 300,000 bytes pads every row to it, so a piece is a few rows,
// and of a table of plain rows a piece is more rows than a block.
TEST(InspectReport, TextRowsInPiecesGiveTheBytesOfTheBlock) {
    const InspectedFile f = chain_file(60, std::string(300000, 'L'));
    for (bool world : {false, true}) {
        InspectOutput settings;
        settings.world = world;
        OutputBuffer out;
        InspectReport report(settings, out);
        report.begin();
        const std::vector<InspectReport::TextBlock> blocks{report.text_block(f, 0, 60)};
        ASSERT_TRUE(report.begin_text(f, blocks));
        std::string whole_block;
        report.text_rows(blocks[0], world, whole_block);
        for (size_t step : {1, 2, 7}) {
            std::string pieces;
            for (size_t r = 0; r < 60; r += step) report.text_rows(blocks[0], world, pieces, r, r + step);
            EXPECT_EQ(pieces, whole_block) << step;
        }
        const size_t rows = report.text_piece_rows(world);
        EXPECT_GE(rows, 1u);
        EXPECT_LE(rows * 300000, size_t{4} << 20);
    }
    OutputBuffer out;
    const InspectOutput defaults;
    InspectReport plain(defaults, out);
    const InspectedFile small = chain_file(10);
    const std::vector<InspectReport::TextBlock> blocks{plain.text_block(small, 0, 10)};
    ASSERT_TRUE(plain.begin_text(small, blocks));
    EXPECT_GT(plain.text_piece_rows(false), 1024u);
}

TEST(InspectReport, TextAndUnreadableFilesHaveNoRowParts) {
    InspectOutput text, csv;
    csv.format = InspectFormat::csv;
    OutputBuffer out;
    EXPECT_FALSE(InspectReport(text, out).has_rows(chain_file(2)));
    EXPECT_TRUE(InspectReport(csv, out).has_rows(chain_file(2)));
    EXPECT_FALSE(InspectReport(csv, out).has_rows(InspectedFile{"x.gltf", "", std::nullopt, std::nullopt, "gone"}));
}

}  // namespace
}  // namespace shrt
