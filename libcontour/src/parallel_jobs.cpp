#include "parallel_jobs.hpp"

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace contour::detail {
namespace {

struct SharedQueue {
    size_t count = 0;
    const std::function<bool(size_t)>* job = nullptr;
    std::atomic<size_t> next{0};
    std::atomic<bool> stopped{false};

    // Runs jobs until none are left; after each, `after` (if any) may stop the others.
    void drain(const std::function<bool()>* after)
    {
        while (!stopped.load(std::memory_order_relaxed)) {
            const size_t index = next.fetch_add(1, std::memory_order_relaxed);
            if (index >= count) return;
            bool go_on = (*job)(index);
            if (go_on && after != nullptr && *after) go_on = (*after)();
            if (!go_on) {
                // Claim every index not yet handed out, so none starts after this one stops.
                next.store(count, std::memory_order_relaxed);
                stopped.store(true, std::memory_order_relaxed);
            }
        }
    }
};

void* worker_main(void* argument)
{
    static_cast<SharedQueue*>(argument)->drain(nullptr);
    return nullptr;
}

}  // namespace

unsigned hardware_threads()
{
    return std::max(1u, std::thread::hardware_concurrency());
}

unsigned thread_count(unsigned requested, size_t jobs)
{
    const unsigned wanted = requested == 0 ? hardware_threads() : requested;
    return static_cast<unsigned>(std::max<size_t>(1, std::min<size_t>(wanted, jobs)));
}

void run_parallel_jobs(size_t count, unsigned threads, const std::function<bool(size_t)>& job,
                       const std::function<bool()>& on_caller)
{
    if (count == 0) return;
    SharedQueue queue;
    queue.count = count;
    queue.job = &job;
    std::vector<pthread_t> workers;
    const unsigned extra = thread_count(threads, count) - 1;
    workers.reserve(extra);
    for (unsigned t = 0; t < extra; ++t) {
        pthread_t thread;
        if (pthread_create(&thread, nullptr, worker_main, &queue) != 0) break;  // the others take its share
        workers.push_back(thread);
    }
    queue.drain(on_caller ? &on_caller : nullptr);
    for (pthread_t thread : workers) pthread_join(thread, nullptr);
}

}  // namespace contour::detail
