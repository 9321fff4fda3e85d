// Work split across threads for the model engine. Every job writes only its own
// output slot, so the result never depends on how many threads ran it.
#pragma once
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace pl {

// Threads to use for a setting of 0 (one per core) or N.
inline int resolveThreadCount(int requested) {
    if (requested > 0) return requested;
    unsigned cores = std::thread::hardware_concurrency();
    return cores == 0 ? 1 : int(cores);
}

// Run job(index, worker) for index in [0, count), handing indices out one at a
// time to `threads` workers (worker in [0, threads)). Returns when all are done.
template <class Job>
void parallelFor(int count, int threads, Job&& job) {
    threads = std::max(1, std::min(threads, count));
    if (threads == 1) {
        for (int i = 0; i < count; ++i) job(i, 0);
        return;
    }
    std::atomic<int> next{0};
    auto work = [&](int worker) {
        for (int i = next.fetch_add(1); i < count; i = next.fetch_add(1)) job(i, worker);
    };
    std::vector<std::thread> pool;
    for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
    work(0);
    for (std::thread& t : pool) t.join();
}

}  // namespace pl
