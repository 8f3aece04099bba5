#include "report/inspect_writer.hpp"

#include <functional>
#include <string>
#include <vector>

#include "parallel/run_in_order.hpp"

namespace shrt {
namespace {

constexpr size_t kBlock = 1024;  // nodes: about 1 MB of JSON, 300 KB of text

// `count` blocks of text made by make(b, text) on several threads and appended to the
// output in order, each freed once written, so that only a few are held at once. Each is
// made in a string of the thread's own and moved in when done: appending to neighbours in
// one vector, two threads rewrote the same cache line at every append (18% of the run).
void write_blocks(size_t count, unsigned threads, OutputBuffer& out,
                  const std::function<void(size_t, std::string&)>& make,
                  const std::function<void(size_t)>& written = {}) {
    std::vector<std::string> text(count);
    run_in_order(
        count, threads,
        [&](size_t b) {
            std::string made;
            make(b, made);
            text[b] = std::move(made);
        },
        [&](size_t b) {
            out.append(text[b]);
            std::string().swap(text[b]);
            if (written) written(b);
        },
        2 * threads);
}

// The rows of blocks before b + 1 are made: the text they were read from can go.
void made_through(const InspectedFile& file, size_t b) {
    file.result->done_before(std::min(file.result->size(), (b + 1) * kBlock));
}

// --format text: every block's cells first (the columns are as wide as the widest of all),
// then the formatting, each on several threads. Past a budget, blocks keep only their
// columns' widths, and their cells are made again as they are written.
void write_text_report(InspectReport& report, const InspectedFile& file, OutputBuffer& out, unsigned threads) {
    const size_t n = file.result->size();
    std::vector<InspectReport::TextBlock> blocks((n + kBlock - 1) / kBlock);
    size_t held = 0;
    run_in_order(
        blocks.size(), threads,
        [&](size_t b) { blocks[b] = report.text_block(file, b * kBlock, std::min(n, (b + 1) * kBlock)); },
        [&](size_t b) {
            report.keep(blocks[b], held);
            made_through(file, b);  // a block let go reads its text again from the file
        },
        2 * threads);
    if (!report.begin_text(file, blocks)) return;
    auto rows = [&](bool world) {
        const std::vector<InspectReport::TextPiece> pieces = report.text_pieces(blocks, world);
        for (const InspectReport::TextPiece& p : pieces)
            if (p.made_again) {
                file.result->again_from(p.first);
                break;
            }
        write_blocks(
            pieces.size(), threads, out,
            [&](size_t p, std::string& text) { report.text_piece(file, blocks, pieces[p], world, text); },
            [&](size_t p) {
                if (pieces[p].made_again) file.result->done_before(pieces[p].last);
            });
    };
    rows(false);
    if (!report.world()) return;
    report.world_header();
    rows(true);
}

}  // namespace

// The text table goes by blocks on one thread too: made whole, its text was held whole.
void write_inspect_report(InspectReport& report, const InspectedFile& file, OutputBuffer& out, unsigned jobs) {
    const unsigned threads = job_count(jobs);
    if (!file.result || file.result->size() < 2 * kBlock) return report.add(file);
    if (report.is_text()) return write_text_report(report, file, out, threads);
    if (threads < 2 || !report.has_rows(file)) return report.add(file);
    const size_t n = file.result->size();
    report.begin_rows(file);
    write_blocks(
        (n + kBlock - 1) / kBlock, threads, out,
        [&](size_t b, std::string& text) { report.rows(file, b * kBlock, std::min(n, (b + 1) * kBlock), text); },
        [&](size_t b) { made_through(file, b); });
    report.end_rows(file);
}

}  // namespace shrt
