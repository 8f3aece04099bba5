// inspect's report written whole (add) and in parts (rows made apart, as the command
// does on several threads for a large file): the same bytes in every format.
#include <gtest/gtest.h>

#include <array>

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

// The text table as the command makes it: blocks kept or let go by the budget of
// `settings`, then written piece by piece. `let_go` counts the blocks let go.
std::string text_in_parts(const InspectOutput& settings, const InspectedFile& f, const std::vector<size_t>& cuts,
                          size_t* let_go = nullptr) {
    OutputBuffer out;
    InspectReport report(settings, out);
    report.begin();
    std::vector<InspectReport::TextBlock> blocks;
    size_t held = 0;
    for (size_t i = 0; i + 1 < cuts.size(); ++i) {
        blocks.push_back(report.text_block(f, cuts[i], cuts[i + 1]));
        if (report.keep(blocks.back(), held)) {
            EXPECT_TRUE(blocks.size() == 1 || blocks[blocks.size() - 2].held);  // those held come first
            continue;
        }
        // freed, not emptied (an empty string has room for a few bytes in itself)
        EXPECT_LE(blocks.back().local.bytes() + blocks.back().world.bytes(), 2 * std::string().capacity());
        if (let_go) ++*let_go;
    }
    if (report.begin_text(f, blocks)) {
        for (const InspectReport::TextPiece& p : report.text_pieces(blocks, false))
            report.text_piece(f, blocks, p, false, out.text());
        if (settings.world) {
            report.world_header();
            for (const InspectReport::TextPiece& p : report.text_pieces(blocks, true))
                report.text_piece(f, blocks, p, true, out.text());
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

// Blocks whose cells are let go, past the budget, are made again as they are written: the
// same bytes, whether none, some or all are held. The blocks kept are the first ones whose
// cells (some 16 KB for 100 rows, 40 KB with the world table's) fit in the budget together.
TEST(InspectReport, TextBlocksLetGoGiveTheBytesOfThoseHeld) {
    const InspectedFile f = chain_file(700, "the last node of the chain");
    const std::vector<size_t> cuts = {0, 100, 200, 300, 400, 699, 700};
    for (bool world : {false, true}) {
        InspectOutput settings;
        settings.world = world;
        const std::string expected = whole(settings, f);
        // Each block's cells, as keep() counts them.
        std::vector<size_t> sums;
        {
            OutputBuffer out;
            InspectReport report(settings, out);
            size_t held = 0;
            for (size_t i = 0; i + 1 < cuts.size(); ++i) {
                InspectReport::TextBlock b = report.text_block(f, cuts[i], cuts[i + 1]);
                EXPECT_TRUE(report.keep(b, held));
                sums.push_back(held);
            }
        }
        ASSERT_GT(sums[0], 10000u);
        for (size_t budget : {size_t{0}, sums[0], sums[1] + 1, sums[3], sums.back() - 1, sums.back()}) {
            settings.text_cells_held = budget;
            size_t let_go = 0;
            EXPECT_EQ(text_in_parts(settings, f, cuts, &let_go), expected) << world << " " << budget;
            const size_t kept = static_cast<size_t>(std::upper_bound(sums.begin(), sums.end(), budget) - sums.begin());
            EXPECT_EQ(let_go, sums.size() - kept) << world << " " << budget;
        }
    }
}

// Pieces are bounded in bytes: a name of 300,000 bytes pads every row to it, so a piece is
// a few rows, of a held block or one let go; of a table of plain rows a piece is more rows
// than a block.
TEST(InspectReport, TextPiecesAreBoundedInBytes) {
    const InspectedFile f = chain_file(60, std::string(300000, 'L'));
    for (bool world : {false, true})
        for (size_t budget : {size_t{0}, size_t{1} << 30}) {
            InspectOutput settings;
            settings.world = world;
            settings.text_cells_held = budget;
            OutputBuffer out;
            InspectReport report(settings, out);
            report.begin();
            std::vector<InspectReport::TextBlock> blocks{report.text_block(f, 0, 60)};
            size_t held = 0;
            EXPECT_EQ(report.keep(blocks[0], held), budget != 0);
            ASSERT_TRUE(report.begin_text(f, blocks));
            const std::vector<InspectReport::TextPiece> pieces = report.text_pieces(blocks, world);
            ASSERT_GT(pieces.size(), 4u);
            size_t next = 0;
            for (const InspectReport::TextPiece& p : pieces) {
                EXPECT_EQ(p.first, next);
                EXPECT_GE(p.last, p.first + 1);
                EXPECT_LE((p.last - p.first) * 300000, size_t{4} << 20);
                EXPECT_EQ(p.made_again, budget == 0);
                next = p.last;
            }
            EXPECT_EQ(next, 60u);
        }
    OutputBuffer out;
    const InspectOutput defaults;
    InspectReport plain(defaults, out);
    const InspectedFile plain_file = chain_file(2000);
    const std::vector<InspectReport::TextBlock> blocks{plain.text_block(plain_file, 0, 2000)};
    ASSERT_TRUE(plain.begin_text(plain_file, blocks));
    EXPECT_EQ(plain.text_pieces(blocks, false).size(), 1u);
}

// A row made again asks for one of a node's transforms: the other is left as it was.
TEST(InspectResult, AnEntryOfOneTransformLeavesTheOther) {
    const InspectedFile f = chain_file(5);
    using Transforms = InspectResult::Transforms;
    for (size_t k = 0; k < 5; ++k) {
        NodeEntry both;
        f.result->entry(k, both);
        ASSERT_TRUE(both.has_world);
        for (Transforms one : {Transforms::local, Transforms::world}) {
            NodeEntry e;
            e.local.decomposition.determinant = e.world.decomposition.determinant = 42;
            f.result->entry(k, e, one);
            EXPECT_TRUE(e.has_world);
            EXPECT_EQ(e.local.decomposition.determinant, one == Transforms::local ? both.local.decomposition.determinant : 42);
            EXPECT_EQ(e.world.decomposition.determinant, one == Transforms::world ? both.world.decomposition.determinant : 42);
            EXPECT_EQ(e.name, both.name);
        }
    }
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
