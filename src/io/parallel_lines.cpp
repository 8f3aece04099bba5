#include "io/parallel_lines.hpp"

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <mutex>
#include <new>
#include <optional>
#include <string_view>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "io/memory_reserve.hpp"

namespace shrt {
namespace {

using Failure = LinePipelineResult::Failure;

struct Slot {
    enum class State { free, reading, filled, working, done };
    State state = State::free;
    uint64_t sequence = 0;
    std::string in;  // sized to its capacity; `used` bytes are the chunk
    size_t used = 0;
    std::string out;
    // Filled in by the reader (read failure, overlong line) or the worker.
    Failure failure = Failure::none;
    uint64_t line = 0;  // within the chunk
    std::string error;
    uint64_t newlines = 0;
};

std::string too_long(size_t limit) {
    return limit % (1 << 20) == 0 ? "line longer than " + std::to_string(limit >> 20) + " MiB"
                                  : "line longer than " + std::to_string(limit) + " bytes";
}

class Pipeline {
public:
    Pipeline(ByteStream& in, ByteSink& out, const LineChunkOptions& o, const ChunkTransform& t)
        : in_(in), out_(out), options_(o), transform_(t), slots_(std::max(1u, o.threads) + 2) {
        options_.threads = std::max(1u, o.threads);
        options_.chunk_bytes = std::max<size_t>(1, o.chunk_bytes);
    }

    LinePipelineResult run() {
        std::vector<std::thread> workers;
        workers.reserve(options_.threads);
        std::exception_ptr error;
        for (unsigned w = 0; w < options_.threads; ++w) {
            try {
                workers.emplace_back([this, w] { work(w); });
            } catch (const std::system_error& e) {  // no thread to be had: those started do its share
                if (!workers.empty()) break;
                result_.failure = Failure::read;
                result_.error = std::string("cannot start a thread: ") + e.what();
                return result_;
            }
        }
        try {
            io_loop();
        } catch (...) {  // out of memory: the workers are stopped first
            error = std::current_exception();
        }
        {
            std::lock_guard lock(mutex_);
            shutdown_ = true;
        }
        work_ready_.notify_all();
        for (std::thread& t : workers) t.join();
        if (error) std::rethrow_exception(error);
        return result_;
    }

private:
    // The calling thread reads chunks into free slots and writes finished ones in order.
    void io_loop() {
        std::unique_lock lock(mutex_);
        for (;;) {
            if (Slot* s = find(Slot::State::done, next_write_)) {
                lock.unlock();
                bool go_on = finish(*s);
                lock.lock();
                s->state = Slot::State::free;
                ++next_write_;
                if (!go_on) return;
                continue;
            }
            if (!end_of_input_) {
                if (Slot* s = find(Slot::State::free)) {
                    s->state = Slot::State::reading;
                    s->sequence = next_read_++;
                    lock.unlock();
                    fill(*s);
                    lock.lock();
                    s->state = s->failure == Failure::none ? Slot::State::filled : Slot::State::done;
                    work_ready_.notify_one();
                    continue;
                }
            } else if (next_write_ == next_read_) {
                return;
            }
            io_ready_.wait(lock);
        }
    }

    Slot* find(Slot::State state, std::optional<uint64_t> sequence = std::nullopt) {
        Slot* best = nullptr;
        for (Slot& s : slots_)
            if (s.state == state && (!sequence || s.sequence == *sequence) && (!best || s.sequence < best->sequence))
                best = &s;
        return best;
    }

    // Whole lines into the slot: what was left of the last line, then reads until the
    // chunk size is reached and a line ends, or the input ends.
    void fill(Slot& s) {
        s.failure = Failure::none;
        s.error.clear();
        s.line = 0;
        const size_t target = options_.chunk_bytes;
        if (s.in.size() < std::max(target, carry_.size() + 1)) s.in.resize(std::max(target, carry_.size() + target));
        if (!carry_.empty()) std::memcpy(s.in.data(), carry_.data(), carry_.size());
        s.used = carry_.size();
        carry_.clear();
        size_t scanned = s.used;  // no line ends before this (the carry holds none)
        for (;;) {
            if (s.used == s.in.size()) s.in.resize(s.in.size() + target);
            size_t got = 0;
            if (!in_.read(s.in.data() + s.used, s.in.size() - s.used, got, s.error)) {
                s.failure = Failure::read;
                end_of_input_ = true;
                return;
            }
            if (got == 0) {
                end_of_input_ = true;
                return;
            }
            s.used += got;
            if (s.used < target) continue;
            const size_t nl = std::string_view(s.in).substr(scanned, s.used - scanned).rfind('\n');
            const size_t from = scanned;
            scanned = s.used;
            if (nl != std::string_view::npos) {
                const size_t end = from + nl + 1;
                carry_.assign(s.in, end, s.used - end);
                s.used = end;
                return;
            }
            if (s.used > options_.max_line) {
                s.failure = Failure::line;
                s.line = 1;
                s.error = too_long(options_.max_line);
                end_of_input_ = true;
                return;
            }
        }
    }

    void work(unsigned worker) {
        std::unique_lock lock(mutex_);
        for (;;) {
            Slot* s = nullptr;
            work_ready_.wait(lock, [&] { return shutdown_ || (s = find(Slot::State::filled)) != nullptr; });
            if (shutdown_) return;
            s->state = Slot::State::working;
            lock.unlock();
            try {
                process(*s, worker);
            } catch (const std::bad_alloc&) {  // a failed chunk, reported in order; not an abort
                s->failure = Failure::read;
                s->error = kOutOfMemory;
                keep_memory_reserve();
            }
            lock.lock();
            s->state = Slot::State::done;
            io_ready_.notify_one();
        }
    }

    void process(Slot& s, unsigned worker) {
        std::string_view chunk(s.in.data(), s.used);
        s.newlines = 0;
        for (size_t at = 0; at < chunk.size();) {
            const void* nl = std::memchr(chunk.data() + at, '\n', chunk.size() - at);
            size_t end = nl ? static_cast<const char*>(nl) - chunk.data() : chunk.size();
            if (end - at > options_.max_line) {
                s.failure = Failure::line;
                s.line = s.newlines + 1;
                s.error = too_long(options_.max_line);
                return;
            }
            if (nl) ++s.newlines;
            at = end + 1;
        }
        s.out.clear();
        ChunkOutcome outcome = transform_(chunk, s.sequence == 0, s.out, worker);
        if (!outcome.ok) {
            s.failure = Failure::line;
            s.line = outcome.line;
            s.error = std::move(outcome.error);
        }
    }

    // Writes a finished chunk; false when the run must stop.
    bool finish(Slot& s) {
        if (s.failure != Failure::none) {
            result_.failure = s.failure;
            result_.error = s.error;
            if (s.failure == Failure::line) result_.line = lines_before_ + s.line;
            return false;
        }
        if (!s.out.empty() && !out_.write(s.out, result_.error)) {
            result_.failure = Failure::write;
            return false;
        }
        lines_before_ += s.newlines;
        return true;
    }

    ByteStream& in_;
    ByteSink& out_;
    LineChunkOptions options_;
    const ChunkTransform& transform_;

    std::mutex mutex_;
    std::condition_variable work_ready_, io_ready_;
    std::vector<Slot> slots_;
    uint64_t next_read_ = 0, next_write_ = 0;
    bool end_of_input_ = false, shutdown_ = false;

    std::string carry_;  // the start of a line the last chunk cut off (I/O thread only)
    uint64_t lines_before_ = 0;  // lines of the chunks written so far
    LinePipelineResult result_;
};

}  // namespace

LinePipelineResult rewrite_lines(ByteStream& in, ByteSink& out, const LineChunkOptions& options,
                                 const ChunkTransform& transform) {
    return Pipeline(in, out, options, transform).run();
}

}  // namespace shrt
