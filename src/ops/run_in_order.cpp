#include "ops/run_in_order.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace shrt {

unsigned job_count(unsigned jobs) { return jobs ? jobs : std::max(1u, std::thread::hardware_concurrency()); }

void run_in_order(size_t n, unsigned jobs, const std::function<void(size_t)>& work,
                  const std::function<void(size_t)>& done, size_t ahead) {
    jobs = static_cast<unsigned>(std::min<size_t>(job_count(jobs), n));
    if (jobs <= 1) {
        for (size_t i = 0; i < n; ++i) work(i), done(i);
        return;
    }
    std::mutex mutex;
    std::condition_variable finished_one;
    std::condition_variable done_one;
    std::vector<char> finished(n, 0);
    size_t emitted = 0;  // done(i) has returned for every i below
    std::atomic<size_t> next{0};
    auto worker = [&] {
        for (size_t i = next++; i < n; i = next++) {
            if (ahead > 0) {
                std::unique_lock<std::mutex> lock(mutex);
                done_one.wait(lock, [&] { return i < emitted + ahead; });
            }
            work(i);
            std::lock_guard<std::mutex> lock(mutex);
            finished[i] = 1;
            finished_one.notify_all();
        }
    };
    std::vector<std::thread> threads;
    for (unsigned t = 0; t < jobs; ++t) threads.emplace_back(worker);
    for (size_t i = 0; i < n; ++i) {
        {
            std::unique_lock<std::mutex> lock(mutex);
            finished_one.wait(lock, [&] { return finished[i] != 0; });
        }
        done(i);
        std::lock_guard<std::mutex> lock(mutex);
        emitted = i + 1;
        done_one.notify_all();
    }
    for (std::thread& t : threads) t.join();
}

}  // namespace shrt
