// Work split across threads for the model engine. Every job writes only its own
// output slot, so the result never depends on how many threads ran it.
#pragma once
#include <algorithm>
#include <atomic>
#include <functional>

namespace pl {

// Threads to use for a setting of 0 (one per core) or N.
int resolveThreadCount(int requested);

// Run job(index, worker) for index in [0, count), handing indices out one at a
// time to `threads` workers (worker in [0, threads)); the calling thread is
// worker 0. Returns when all are done.
//
// The other workers are threads kept from call to call (parallel.cpp): a frame
// makes three of these calls, and starting a thread for each cost more than the
// work of a small scene (measured, cube at 1280×720 after 40 ms idle: 5.96 ms
// with a new thread per call, 4.74 ms with kept threads; 5.77 ms on one thread).
void parallelForJobs(int count, int threads, const std::function<void(int, int)>& job);

template <class Job>
void parallelFor(int count, int threads, Job&& job) {
    threads = std::max(1, std::min(threads, count));
    if (threads == 1) {
        for (int i = 0; i < count; ++i) job(i, 0);
        return;
    }
    parallelForJobs(count, threads, job);
}

}  // namespace pl
