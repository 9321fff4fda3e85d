#include "model/parallel.h"

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace pl {

int resolveThreadCount(int requested) {
    if (requested > 0) return requested;
    unsigned cores = std::thread::hardware_concurrency();
    return cores == 0 ? 1 : int(cores);
}

namespace {

// Worker threads 1, 2, … started on first use and kept until the program
// exits, each asleep until a batch of jobs is handed out.
struct WorkerPool {
    std::mutex busy;  // held by the one caller whose batch is running
    std::mutex m;
    std::condition_variable wake, finished;
    std::vector<std::thread> workers;
    uint64_t generation = 0;  // one per batch
    const std::function<void(int, int)>* job = nullptr;
    int count = 0;
    int participants = 0;     // workers 0 .. participants−1 take part
    std::atomic<int> next{0};
    int running = 0;          // participating workers not yet done
    bool stopping = false;

    void workerLoop(int worker) {
        uint64_t seen = 0;
        std::unique_lock<std::mutex> lock(m);
        for (;;) {
            wake.wait(lock, [&] { return stopping || generation != seen; });
            if (stopping) return;
            seen = generation;
            if (worker >= participants) continue;
            lock.unlock();
            for (int i = next.fetch_add(1); i < count; i = next.fetch_add(1)) (*job)(i, worker);
            lock.lock();
            if (--running == 0) finished.notify_one();
        }
    }

    ~WorkerPool() {
        {
            std::lock_guard<std::mutex> lock(m);
            stopping = true;
        }
        wake.notify_all();
        for (std::thread& t : workers) t.join();
    }
};

WorkerPool& workerPool() {
    static WorkerPool pool;
    return pool;
}

}  // namespace

void parallelForJobs(int count, int threads, const std::function<void(int, int)>& job) {
    WorkerPool& pool = workerPool();
    // Another render is using the workers (two renders on two threads): this
    // one runs on its caller's thread alone, which gives the same result.
    std::unique_lock<std::mutex> busy(pool.busy, std::try_to_lock);
    if (!busy.owns_lock()) {
        for (int i = 0; i < count; ++i) job(i, 0);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(pool.m);
        while (int(pool.workers.size()) < threads - 1) {
            const int worker = int(pool.workers.size()) + 1;
            pool.workers.emplace_back([&pool, worker] { pool.workerLoop(worker); });
        }
        pool.job = &job;
        pool.count = count;
        pool.participants = threads;
        pool.next = 0;
        pool.running = threads - 1;
        ++pool.generation;
    }
    pool.wake.notify_all();
    for (int i = pool.next.fetch_add(1); i < count; i = pool.next.fetch_add(1)) job(i, 0);
    std::unique_lock<std::mutex> lock(pool.m);
    pool.finished.wait(lock, [&] { return pool.running == 0; });
}

}  // namespace pl
