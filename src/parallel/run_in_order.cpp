#include "parallel/run_in_order.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace shrt {

unsigned job_count(unsigned jobs) { return jobs ? jobs : std::max(1u, std::thread::hardware_concurrency()); }

void run_in_order(size_t n, unsigned jobs, const std::function<void(size_t)>& work,
                  const std::function<void(size_t)>& done, size_t ahead) {
    jobs = static_cast<unsigned>(std::min<size_t>(job_count(jobs), n));
    auto on_this_thread = [&] {
        for (size_t i = 0; i < n; ++i) work(i), done(i);
    };
    if (jobs <= 1) return on_this_thread();
    std::mutex mutex;
    std::condition_variable finished_one;
    std::condition_variable done_one;
    std::vector<char> finished(n, 0);
    std::vector<std::exception_ptr> failed(n);
    size_t emitted = 0;        // done(i) has returned for every i below
    size_t first_failed = n;   // no work past the first that threw is begun
    bool abandoned = false;    // the calling thread has stopped: no more work is begun
    std::atomic<size_t> next{0};
    // An exception escaping a thread would end the program (std::terminate): what work(i)
    // throws is kept and thrown again on the calling thread, in i's turn.
    auto worker = [&] {
        for (size_t i = next++; i < n; i = next++) {
            bool skip;
            {
                std::unique_lock<std::mutex> lock(mutex);
                if (ahead > 0) done_one.wait(lock, [&] { return abandoned || i < emitted + ahead; });
                skip = abandoned || i > first_failed;
            }
            // Nothing from here on is waited for: the calling thread stops at the first
            // failure, or has stopped.
            if (skip) return;
            std::exception_ptr error;
            try {
                work(i);
            } catch (...) {
                error = std::current_exception();
            }
            std::lock_guard<std::mutex> lock(mutex);
            finished[i] = 1;
            if (error) failed[i] = error, first_failed = std::min(first_failed, i);
            finished_one.notify_all();
        }
    };
    std::vector<std::thread> threads;
    threads.reserve(jobs);
    for (unsigned t = 0; t < jobs; ++t) {
        try {
            threads.emplace_back(worker);
        } catch (...) {  // no thread to be had: the ones started do its share
            break;
        }
    }
    if (threads.empty()) return on_this_thread();
    std::exception_ptr error;
    try {
        for (size_t i = 0; i < n; ++i) {
            {
                std::unique_lock<std::mutex> lock(mutex);
                finished_one.wait(lock, [&] { return finished[i] != 0; });
                if (failed[i]) {
                    error = failed[i];
                    break;
                }
            }
            done(i);
            std::lock_guard<std::mutex> lock(mutex);
            emitted = i + 1;
            done_one.notify_all();
        }
    } catch (...) {  // from done(i): the threads are stopped and joined first
        error = std::current_exception();
    }
    {
        std::lock_guard<std::mutex> lock(mutex);
        abandoned = true;
        done_one.notify_all();
    }
    for (std::thread& t : threads) t.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace shrt
