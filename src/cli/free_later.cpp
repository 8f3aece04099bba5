#include "cli/free_later.hpp"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <system_error>
#include <thread>

namespace shrt {
namespace {

constexpr size_t max_waiting = 2;

class Freer {
public:
    void add(std::shared_ptr<void> object) {
        std::unique_lock lock(mutex_);
        if (waiting_.size() >= max_waiting || !start_worker()) {
            lock.unlock();
            object.reset();
            return;
        }
        waiting_.push_back(std::move(object));
        wake_.notify_one();
    }

    void drain() {
        std::unique_lock lock(mutex_);
        done_.wait(lock, [&] { return waiting_.empty() && !busy_; });
    }

private:
    bool start_worker() {
        if (worker_.joinable()) return true;
        try {
            worker_ = std::thread([this] { run(); });
            return true;
        } catch (const std::system_error&) {
            return false;  // no thread to be had: the caller frees
        }
    }

    void run() {
        std::unique_lock lock(mutex_);
        for (;;) {
            wake_.wait(lock, [&] { return !waiting_.empty(); });
            std::shared_ptr<void> object = std::move(waiting_.front());
            waiting_.pop_front();
            busy_ = true;
            lock.unlock();
            object.reset();
            lock.lock();
            busy_ = false;
            done_.notify_all();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::deque<std::shared_ptr<void>> waiting_;
    bool busy_ = false;
    std::thread worker_;
};

// Never destroyed: its thread may still be freeing when the process ends, and must not
// be joined then (that is the point).
Freer& freer() {
    static Freer* instance = new Freer;
    return *instance;
}

}  // namespace

void free_later(std::shared_ptr<void> object) {
    if (object) freer().add(std::move(object));
}

void free_all_now() { freer().drain(); }

}  // namespace shrt
