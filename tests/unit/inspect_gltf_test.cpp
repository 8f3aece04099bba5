// inspect's nodes kept as an outline of the scanned text (each node read again as it is
// written) against the same nodes kept as records of a parsed document: the same report,
// errors and warnings, on one thread or two, with and without --world and --scene.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "io/byte_source.hpp"
#include "ops/inspect_nodes.hpp"
#include "report/inspect_output.hpp"
#include "report/inspect_writer.hpp"
#include "resident_memory.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// A random document: names (some escaped), matrices, TRS, both, members that cannot be
// read, nodes that are no objects, children that make cycles or second parents, scenes.
std::string random_document(uint64_t seed) {
    uint64_t state = seed;
    auto next = [&state] { return (state = state * 6364136223846793005ull + 1442695040888963407ull) >> 33; };
    auto number = [&] {
        const char* forms[] = {"1", "-0", "0.5", "2", "-2.25E-3", "3.0", "0.6", "0.8", "-1"};
        return std::string(forms[next() % 9]);
    };
    auto numbers = [&](int n) {
        std::string a = "[";
        for (int i = 0; i < n; ++i) a += (i ? ", " : "") + number();
        return a + "]";
    };
    auto matrix = [&] {  // affine but now and then: its bottom row (3, 7, 11, 15) 0, 0, 0, 1
        std::string a = "[";
        for (int i = 0; i < 16; ++i) a += (i ? ", " : "") + (i % 4 == 3 && next() % 8 ? (i == 15 ? "1" : "0") : number());
        return a + "]";
    };
    const size_t count = 30 + next() % 200;
    std::string text = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0, 1]}, {"nodes": [2]}], "nodes": [)";
    for (size_t i = 0; i < count; ++i) {
        if (i) text += ", ";
        if (next() % 40 == 0) {
            text += "[]";
            continue;
        }
        std::vector<std::string> members;
        if (next() % 4) members.push_back(R"("name": ")" + std::string(next() % 5 ? "n" : "\\u00e9\\\"") +
                                          std::to_string(i) + "\"");
        if (next() % 3 == 0 && i + 1 < count) {
            std::string c = "[" + std::to_string(i + 1 + next() % std::min<size_t>(3, count - i - 1));
            if (next() % 10 == 0) c += ", " + std::to_string(next() % count);  // a cycle or a second parent
            members.push_back("\"children\": " + c + "]");
        }
        switch (next() % 6) {
            case 0: members.push_back("\"matrix\": " + matrix()); break;
            case 1: members.push_back("\"matrix\": " + (next() % 10 ? matrix() : numbers(12))); break;
            case 2: members.push_back("\"translation\": " + numbers(3) + ", \"scale\": " + numbers(3)); break;
            case 3: members.push_back("\"rotation\": [0, 0, 0.6, 0.8]"); break;
            case 4: members.push_back("\"matrix\": " + matrix() + ", \"rotation\": [0, 0.6, 0, 0.8]"); break;
            default: break;
        }
        if (next() % 20 == 0) members.push_back(R"("scale": [1, "x", 1])");
        std::string o = "{";
        for (size_t k = 0; k < members.size(); ++k) o += (k ? ", " : "") + members[k];
        text += o + "}";
    }
    return text + "]}";
}

// Everything inspect says of a result: its errors, warnings and JSON report.
std::string said(const std::optional<InspectResult>& result, const InspectOptions& options, const std::string& error) {
    if (!result) return "error: " + error;
    InspectedFile f;
    f.file = "t.gltf";
    f.format = "gltf";
    f.result = result;
    OutputBuffer out;
    const InspectOutput settings{options.convention, options.world, 17, InspectFormat::json};
    InspectReport report(settings, out);
    report.begin();
    report.add(f);
    report.finish();
    return json{result->errors, result->matrix_and_trs}.dump() + out.text();
}

TEST(InspectGltf, AnOutlineOfTheTextSaysWhatRecordsSay) {
    size_t visited = 0, with_errors = 0;
    for (uint64_t seed = 1; seed <= 120; ++seed) {
        const std::string text = random_document(seed);
        const json doc = json::parse(text);
        for (int variant = 0; variant < 4; ++variant) {
            InspectOptions options;
            options.world = variant & 1;
            if (variant & 2) options.scene = static_cast<int>(seed % 3);  // scene 2 does not exist
            std::string error, outline_error;
            const std::string expected = said(inspect_nodes(node_table_from_json(doc), options, error), options, error);
            for (const ScanOptions& scan : {ScanOptions{1}, ScanOptions{2, 0}}) {
                std::optional<ContainerFormat> format;
                std::optional<InspectResult> r =
                    inspect_gltf(memory_source(text), "t.gltf", LoadOptions{}, scan, options, format, outline_error);
                const std::string got = said(r, options, outline_error);
                if (got != expected) {  // where they part, not two reports of 100 KB
                    const size_t at = std::mismatch(got.begin(), got.end(), expected.begin(), expected.end()).first - got.begin();
                    const size_t from = at < 200 ? 0 : at - 200;
                    FAIL() << "seed " << seed << " variant " << variant << " threads " << scan.threads << ", at " << at
                           << ":\n" << got.substr(from, 400) << "\n-- expected --\n" << expected.substr(from, 400);
                }
                EXPECT_EQ(format, ContainerFormat::gltf);
                visited += r.has_value();
                with_errors += r && !r->errors.empty();
            }
        }
    }
    // The test means something only if most documents were read, many with errors.
    EXPECT_GT(visited, 600u);
    EXPECT_GT(with_errors, 300u);
}

// A text the scanner leaves to the parser (a child index of 1.0) is inspected from the
// parsed records, with the same report.
TEST(InspectGltf, ATextLeftToTheParserIsInspectedFromItsRecords) {
    const std::string text =
        R"({"asset": {"version": "2.0"}, "nodes": [{"name": "a", "children": [1.0], "matrix": [2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1]}, {"name": "b"}]})";
    InspectOptions options;
    options.world = true;
    std::string error;
    std::optional<ContainerFormat> format;
    std::optional<InspectResult> r = inspect_gltf(memory_source(text), "t.gltf", LoadOptions{}, {}, options, format, error);
    ASSERT_TRUE(r) << error;
    const std::string report = said(r, options, error);
    EXPECT_EQ(r->errors, std::vector<std::string>{"node-graph: nodes[0].children[0]: 1.0 is not a node index"});
    EXPECT_NE(report.find(R"("name": "b")"), std::string::npos) << report;
    EXPECT_NE(report.find(R"("translation": [1, 2, 3])"), std::string::npos) << report;
}

// A .gltf of `count` nodes, node i {"name": "node i", <members>}.
std::string gltf_of_nodes(int count, const std::string& members) {
    std::string text = R"({"asset": {"version": "2.0"}, "nodes": [)";
    for (int i = 0; i < count; ++i)
        text += std::string(i ? ", " : "") + R"({"name": "node )" + std::to_string(i) + "\", " + members + "}";
    return text + "]}";
}

// A path for a temporary file of this test process.
std::filesystem::path temporary(const std::string& name) {
    return std::filesystem::temp_directory_path() / ("shrt-" + std::to_string(::getpid()) + "-" + name);
}

// `bytes` written to `path` and opened as a source.
std::shared_ptr<ByteSource> written_and_opened(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
    std::string error;
    std::shared_ptr<ByteSource> source = open_file_source(path.string(), error);
    EXPECT_TRUE(source) << error;
    return source;
}

// Inspect of a mapped file gives its pages back as it goes: the scan those it has read,
// the report those of the nodes it has written (done_before), and again when they are
// made again. Either way the file is never held whole once read through.
TEST(InspectGltf, TheTextOfAMappedFileIsGivenBackOnceUsed) {
    SHRT_SKIP_WITHOUT_RESIDENT_MEMORY();
    const auto path = temporary("given-back.gltf");
    const std::string text =
        gltf_of_nodes(120000, R"("translation": [1.25, 2.5, 3], "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476])");
    std::shared_ptr<ByteSource> source = written_and_opened(path, text);
    std::filesystem::remove(path);
    ASSERT_TRUE(source);
    std::string error;
    const std::string_view mapped = *source->view(0, text.size());  // some 13 MB
    const long whole = static_cast<long>(text.size() >> 10);
    std::optional<ContainerFormat> format;
    std::optional<InspectResult> r = inspect_gltf(source, "t.gltf", LoadOptions{}, {}, InspectOptions{}, format, error);
    ASSERT_TRUE(r) << error;
    EXPECT_LT(test::resident_kb(mapped.data()), whole / 4);
    // The second time through as the text table's rows made again past its budget are.
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) r->again_from(0);
        NodeEntry e;
        long most = 0;
        for (size_t k = 0; k < r->size(); ++k) {
            r->entry(k, e);
            if (k % 1024 == 1023) {
                r->done_before(k + 1);
                most = std::max(most, test::resident_kb(mapped.data()));
            }
        }
        EXPECT_EQ(e.name, "node 119999");
        EXPECT_LT(most, whole / 2) << pass;
        r->done_before(r->size());
        EXPECT_LT(test::resident_kb(mapped.data()), whole / 4) << pass;
    }
}

// A report written whole (InspectReport::add, as inspect -j 1 writes JSON) gives the text
// back as it goes too.
TEST(InspectGltf, AReportWrittenWholeGivesTheTextBack) {
    SHRT_SKIP_WITHOUT_RESIDENT_MEMORY();
    const auto path = temporary("whole.gltf");
    const std::string text = gltf_of_nodes(60000, R"("scale": [1, 2, 3])");
    std::shared_ptr<ByteSource> source = written_and_opened(path, text);
    std::filesystem::remove(path);
    ASSERT_TRUE(source);
    std::string error;
    const std::string_view mapped = *source->view(0, text.size());  // some 3 MB
    std::optional<ContainerFormat> format;
    InspectedFile f;
    f.file = "t.gltf";
    f.result = inspect_gltf(source, "t.gltf", LoadOptions{}, {}, InspectOptions{}, format, error);
    ASSERT_TRUE(f.result) << error;
    OutputBuffer out;
    const InspectOutput settings{Convention{}, false, 6, InspectFormat::json};
    InspectReport report(settings, out);
    report.begin();
    report.add(f);
    report.finish();
    EXPECT_NE(out.text().find(R"("name": "node 59999")"), std::string::npos);
    EXPECT_LT(test::resident_kb(mapped.data()), static_cast<long>(text.size() >> 10) / 4);
}

// The command's writer past the text table's budget (none here: every block lets its
// cells go, and its rows are made again as they are written) writes the bytes it writes
// within it, on one thread and three, with and without --world, and gives the mapped
// file's pages back as it reads them again.
TEST(InspectGltf, TextRowsMadeAgainPastTheBudgetAreTheSameBytes) {
    SHRT_SKIP_WITHOUT_RESIDENT_MEMORY();
    const auto path = temporary("budget.gltf");
    const std::string text = gltf_of_nodes(60000, R"("translation": [1.25, 2.5, 3], "scale": [1, 2, 3])");
    std::shared_ptr<ByteSource> source = written_and_opened(path, text);
    std::filesystem::remove(path);
    ASSERT_TRUE(source);
    const std::string_view mapped = *source->view(0, text.size());  // some 5 MB
    const long whole = static_cast<long>(text.size() >> 10);
    for (bool world : {false, true}) {
        InspectOptions options;
        options.world = world;
        std::string error;
        std::optional<ContainerFormat> format;
        InspectedFile f{"t.gltf", "gltf", inspect_gltf(source, "t.gltf", LoadOptions{}, {}, options, format, error), {}, {}};
        ASSERT_TRUE(f.result) << error;
        auto written = [&](size_t budget, unsigned jobs) {
            InspectOutput settings;
            settings.world = world;
            settings.text_cells_held = budget;
            std::ostringstream stream;
            {
                OutputBuffer out(&stream);
                InspectReport report(settings, out);
                report.begin();
                write_inspect_report(report, f, out, jobs);
                report.finish();
            }
            return stream.str();
        };
        const std::string held = written(SIZE_MAX, 1);
        EXPECT_NE(held.find("\n  59999  node 59999  "), std::string::npos);
        for (unsigned jobs : {1u, 3u}) {
            EXPECT_EQ(written(0, jobs), held) << world << " " << jobs;
            EXPECT_LT(test::resident_kb(mapped.data()), whole / 4) << world << " " << jobs;
        }
    }
}

// A file written to while its rows are read again says so (the command then reports it);
// a small JSON text is copied, not viewed (a GLB of 20 nodes and a 3 MB BIN), so what is
// written to the file afterwards cannot reach its rows.
TEST(InspectGltf, AFileChangedAfterItsScanIsToldOf) {
    const std::string text = gltf_of_nodes(40000, R"("scale": [1, 2, 3])");  // some 2 MB
    std::string json = R"({"asset": {"version": "2.0"}, "nodes": [{"scale": [1, 2, 3]}], "buffers": [{"byteLength": 3145728}]})";
    json.resize((json.size() + 3) / 4 * 4, ' ');
    auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::string glb = "glTF" + u32(2) + u32(static_cast<uint32_t>(12 + 8 + json.size() + 8 + (3 << 20))) +
                            u32(static_cast<uint32_t>(json.size())) + "JSON" + json + u32(3 << 20) + std::string("BIN\0", 4) +
                            std::string(3 << 20, '\0');
    for (const auto& [path, bytes, viewed] :
         {std::tuple{temporary("changed.gltf"), text, true}, std::tuple{temporary("changed.glb"), glb, false}}) {
        std::shared_ptr<ByteSource> source = written_and_opened(path, bytes);
        ASSERT_TRUE(source);
        std::string error;
        std::optional<ContainerFormat> format;
        std::optional<InspectResult> r = inspect_gltf(source, path.string(), LoadOptions{}, {}, InspectOptions{}, format, error);
        ASSERT_TRUE(r) << error;
        EXPECT_FALSE(r->source_changed());
        {
            std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
            f.seekp(static_cast<std::streamoff>(bytes.size() - 10));
            f.put(' ');
        }
        EXPECT_EQ(r->source_changed(), viewed) << path;
        std::filesystem::remove(path);
    }
}

}  // namespace
}  // namespace shrt
