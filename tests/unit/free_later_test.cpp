// free_later: objects are freed off the caller's thread, at most two wait, and
// free_all_now leaves nothing waiting.
#include "cli/free_later.hpp"

#include <atomic>
#include <memory>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

namespace shrt {
namespace {

// Records which thread destroyed it; optionally blocks its destruction until released.
struct Gate {
    std::mutex mutex;
    std::condition_variable changed;
    bool open = true;
    int entered = 0;

    void enter_and_wait() {
        std::unique_lock lock(mutex);
        ++entered;
        changed.notify_all();
        changed.wait(lock, [&] { return open; });
    }
    void wait_entered(int n) {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return entered >= n; });
    }
    void release() {
        std::lock_guard lock(mutex);
        open = true;
        changed.notify_all();
    }
};

struct Tracked {
    std::atomic<int>* destroyed;
    std::thread::id* by;
    Gate* gate = nullptr;
    ~Tracked() {
        if (gate) gate->enter_and_wait();
        *by = std::this_thread::get_id();
        ++*destroyed;
    }
};

TEST(FreeLater, FreesOnAnotherThreadAndFreeAllNowWaitsForIt) {
    std::atomic<int> destroyed = 0;
    std::thread::id by;
    free_later(std::make_shared<Tracked>(&destroyed, &by));
    free_all_now();
    EXPECT_EQ(destroyed, 1);
    EXPECT_NE(by, std::this_thread::get_id());
}

TEST(FreeLater, AThirdWaitingObjectIsFreedByTheCaller) {
    Gate gate;
    gate.open = false;
    std::atomic<int> destroyed = 0;
    std::thread::id by_first, by_second, by_third, by_fourth;
    // The first is taken by the worker, which then blocks in its destructor; two more wait.
    free_later(std::make_shared<Tracked>(&destroyed, &by_first, &gate));
    gate.wait_entered(1);
    free_later(std::make_shared<Tracked>(&destroyed, &by_second));
    free_later(std::make_shared<Tracked>(&destroyed, &by_third));
    EXPECT_EQ(destroyed, 0);
    free_later(std::make_shared<Tracked>(&destroyed, &by_fourth));
    EXPECT_EQ(destroyed, 1);
    EXPECT_EQ(by_fourth, std::this_thread::get_id());
    gate.release();
    free_all_now();
    EXPECT_EQ(destroyed, 4);
    EXPECT_NE(by_first, std::this_thread::get_id());
    EXPECT_NE(by_third, std::this_thread::get_id());
}

TEST(FreeLater, TakesAMoveOnlyValue) {
    std::atomic<int> destroyed = 0;
    std::thread::id by;
    auto value = std::make_unique<Tracked>(&destroyed, &by);
    free_later_value(std::move(value));  // compiles only if the value is moved, not copied
    free_all_now();
    EXPECT_EQ(destroyed, 1);
    EXPECT_NE(by, std::this_thread::get_id());
}

}  // namespace
}  // namespace shrt
