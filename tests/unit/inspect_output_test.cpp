// inspect's report written whole (add) and in parts (rows made apart, as the command
// does on several threads for a large file): the same bytes in every format.
#include <gtest/gtest.h>

#include "gltf/node_table.hpp"
#include "report/inspect_output.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

InspectedFile chain_file(int n) {
    json doc = {{"asset", {{"version", "2.0"}}}};
    for (int i = 0; i < n; ++i) {
        json node = {{"name", "n" + std::to_string(i)}};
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
