// run_in_order: results handed on in order whatever the threads do, and what work or done
// throws thrown again on the calling thread, after the threads are joined.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "parallel/run_in_order.hpp"

namespace shrt {
namespace {

TEST(RunInOrder, DoneInOrderOfIndexOnAnyNumberOfThreads) {
    for (unsigned jobs : {1u, 2u, 3u, 8u}) {
        for (size_t ahead : {size_t{0}, size_t{1}, size_t{3}}) {
            std::vector<size_t> order;
            std::vector<int> made(50, 0);
            run_in_order(
                made.size(), jobs,
                [&](size_t i) {
                    if (i % 7 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));  // out of turn
                    made[i] = static_cast<int>(i) * 2;
                },
                [&](size_t i) {
                    EXPECT_EQ(made[i], static_cast<int>(i) * 2);
                    order.push_back(i);
                },
                ahead);
            std::vector<size_t> expected(made.size());
            for (size_t i = 0; i < expected.size(); ++i) expected[i] = i;
            EXPECT_EQ(order, expected) << "jobs " << jobs << ", ahead " << ahead;
        }
    }
}

// Work that throws: everything before it is done, and the exception reaches the caller
// instead of ending the program. With `ahead` 2, work past 11 is never begun (done stops
// at 9), whatever the timing.
TEST(RunInOrder, WhatWorkThrowsIsThrownAgainAfterTheOnesBeforeAreDone) {
    for (unsigned jobs : {1u, 2u, 4u}) {
        for (size_t ahead : {size_t{0}, size_t{2}}) {
            std::vector<size_t> done;
            std::atomic<size_t> last_begun{0};
            try {
                run_in_order(
                    40, jobs,
                    [&](size_t i) {
                        for (size_t seen = last_begun; seen < i && !last_begun.compare_exchange_weak(seen, i);) {
                        }
                        if (i == 10) throw std::runtime_error("ten");
                    },
                    [&](size_t i) { done.push_back(i); }, ahead);
                ADD_FAILURE() << "no exception, jobs " << jobs;
            } catch (const std::runtime_error& e) {
                EXPECT_STREQ(e.what(), "ten");
            }
            EXPECT_EQ(done.size(), 10u) << "jobs " << jobs << ", ahead " << ahead;
            for (size_t i = 0; i < done.size(); ++i) EXPECT_EQ(done[i], i);
            if (ahead == 2) {
                EXPECT_LE(last_begun.load(), 11u) << "jobs " << jobs;
            }
            if (jobs == 1) {
                EXPECT_EQ(last_begun.load(), 10u);
            }
        }
    }
}

TEST(RunInOrder, WhatDoneThrowsStopsTheWorkAndIsThrownAgain) {
    for (unsigned jobs : {1u, 2u, 4u}) {
        std::atomic<size_t> worked{0};
        size_t done = 0;
        EXPECT_THROW(run_in_order(
                         1000, jobs,
                         [&](size_t) {
                             ++worked;
                         },
                         [&](size_t i) {
                             if (i == 3) throw std::length_error("three");
                             ++done;
                         },
                         4),
                     std::length_error);
        EXPECT_EQ(done, 3u);
        // Work begins only below emitted + ahead = 3 + 4: seven at most, not all 1,000.
        EXPECT_LE(worked.load(), 7u) << "jobs " << jobs;
    }
}

}  // namespace
}  // namespace shrt
