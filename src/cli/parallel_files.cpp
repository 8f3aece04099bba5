#include "cli/parallel_files.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace shrt {

void add_jobs_option(CLI::App& app, unsigned& jobs, const std::string& what) {
    app.add_option("-j,--jobs", jobs, what + " in parallel (default: the number of cores)")
        ->check(CLI::PositiveNumber)
        ->type_name("N");
}

void run_in_order(size_t n, unsigned jobs, const std::function<void(size_t)>& work,
                  const std::function<void(size_t)>& done) {
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    jobs = static_cast<unsigned>(std::min<size_t>(jobs, n));
    if (jobs <= 1) {
        for (size_t i = 0; i < n; ++i) work(i), done(i);
        return;
    }
    std::mutex mutex;
    std::condition_variable finished_one;
    std::vector<char> finished(n, 0);
    std::atomic<size_t> next{0};
    auto worker = [&] {
        for (size_t i = next++; i < n; i = next++) {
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
    }
    for (std::thread& t : threads) t.join();
}

}  // namespace shrt
