#include "ops/made_later.hpp"

#include <algorithm>
#include <new>

#include "io/memory_reserve.hpp"
#include "parallel/run_in_order.hpp"

namespace shrt {

class MadeLater::Late final : public LateBytes {
public:
    Late(std::shared_ptr<MadeLater> owner, size_t i) : owner_(std::move(owner)), i_(i) {}
    std::optional<std::string_view> wait(std::string& error) override { return owner_->wait(i_, error); }
    void release() override { owner_->release(i_); }
    uint64_t size() const override { return owner_->sizes_[i_]; }

private:
    std::shared_ptr<MadeLater> owner_;
    size_t i_;
};

MadeLater::MadeLater(std::vector<uint64_t> sizes, Make make)
    : sizes_(std::move(sizes)),
      make_(std::move(make)),
      pieces_(sizes_.size()),
      states_(sizes_.size(), State::waiting),
      stop_at_(sizes_.size()) {}

std::shared_ptr<MadeLater> MadeLater::start(std::vector<uint64_t> sizes, unsigned threads, Make make) {
    std::shared_ptr<MadeLater> later(new MadeLater(std::move(sizes), std::move(make)));
    MadeLater* p = later.get();
    p->runner_ = std::thread([p, threads] {
        try {
            run_in_order(
                p->size(), threads, [p](size_t i) { p->make(i); },
                [p](size_t i) {  // in order: piece i and every one before it are made
                    std::lock_guard<std::mutex> lock(p->mutex_);
                    if (p->stopped_) return;
                    p->states_[i] = State::made;
                    p->changed_.notify_all();
                });
        } catch (const Failed&) {  // recorded by make(), or stopped; nothing past it was begun
        }
    });
    return later;
}

MadeLater::~MadeLater() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopped_ = true;
        stop_at_ = 0;
    }
    if (runner_.joinable()) runner_.join();
}

void MadeLater::make(size_t i) {
    if (stopped_) throw Failed{};  // run_in_order then begins nothing more
    Piece& p = pieces_[i];
    try {
        make_(i, p);
    } catch (const std::bad_alloc&) {  // a failed piece, reported by the writer; not an abort
        p.bytes.reset();
        p.error = kOutOfMemory;
        keep_memory_reserve();
    }
    const bool ok = p.error.empty() && (p.bytes || sizes_[i] == 0);
    if (ok) return;
    if (p.error.empty()) p.error = "internal: a piece made later was not made";
    std::lock_guard<std::mutex> lock(mutex_);
    states_[i] = State::failed;
    stop_at_ = std::min(stop_at_, i + 1);
    changed_.notify_all();
    throw Failed{};
}

std::optional<std::string_view> MadeLater::wait(size_t i, std::string& error) {
    std::unique_lock<std::mutex> lock(mutex_);
    // A piece at or past a failure is never made: the failure is what the writer reports.
    changed_.wait(lock, [&] { return states_[i] != State::waiting || i >= stop_at_; });
    switch (states_[i]) {
        case State::made: return std::string_view(pieces_[i].bytes.get(), sizes_[i]);
        case State::released: error = "internal: a piece made later was asked for after it was written"; break;
        case State::failed: error = pieces_[i].error; break;
        case State::waiting: {
            auto failed = std::find(states_.begin(), states_.end(), State::failed);
            error = failed != states_.end() ? pieces_[static_cast<size_t>(failed - states_.begin())].error
                                            : "internal: a piece made later was stopped";
            break;
        }
    }
    return std::nullopt;
}

void MadeLater::release(size_t i) {
    std::shared_ptr<char[]> bytes;  // freed outside the lock
    std::lock_guard<std::mutex> lock(mutex_);
    if (states_[i] != State::made) return;
    bytes = std::move(pieces_[i].bytes);
    states_[i] = State::released;
}

std::shared_ptr<LateBytes> MadeLater::piece(size_t i) { return std::make_shared<Late>(shared_from_this(), i); }

void MadeLater::finish() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] {
        for (size_t i = 0; i < std::min(stop_at_, states_.size()); ++i)
            if (states_[i] == State::waiting) return false;
        return true;
    });
}

std::optional<size_t> MadeLater::first_failure() const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto failed = std::find(states_.begin(), states_.end(), State::failed);
    if (failed == states_.end()) return std::nullopt;
    return static_cast<size_t>(failed - states_.begin());
}

}  // namespace shrt
