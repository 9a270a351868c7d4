#include "../../libcontour/src/parallel_jobs.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace contour::detail {
namespace {

TEST(ParallelJobs, EveryJobRunsExactlyOnce)
{
    for (unsigned threads : {1u, 2u, 7u}) {
        std::vector<std::atomic<int>> runs(1000);
        run_parallel_jobs(runs.size(), threads, [&](size_t i) {
            runs[i].fetch_add(1);
            return true;
        });
        for (size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].load(), 1) << "job " << i << ", " << threads << " threads";
    }
}

TEST(ParallelJobs, UsesSeveralThreadsButOnlyTheCallerReportsProgress)
{
    const std::thread::id caller = std::this_thread::get_id();
    std::mutex mutex;
    std::set<std::thread::id> workers;
    std::atomic<int> progress_elsewhere{0};
    run_parallel_jobs(
        64, 4,
        [&](size_t) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));  // long enough for the workers to start
            std::lock_guard<std::mutex> lock(mutex);
            workers.insert(std::this_thread::get_id());
            return true;
        },
        [&] {
            if (std::this_thread::get_id() != caller) progress_elsewhere.fetch_add(1);
            return true;
        });
    EXPECT_GT(workers.size(), 1u);
    EXPECT_EQ(progress_elsewhere.load(), 0);
}

TEST(ParallelJobs, OneThreadRunsInOrderOnTheCaller)
{
    const std::thread::id caller = std::this_thread::get_id();
    std::vector<size_t> order;
    bool elsewhere = false;
    run_parallel_jobs(50, 1, [&](size_t i) {
        order.push_back(i);
        elsewhere |= std::this_thread::get_id() != caller;
        return true;
    });
    ASSERT_EQ(order.size(), 50u);
    for (size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
    EXPECT_FALSE(elsewhere);
}

TEST(ParallelJobs, AStoppingJobSkipsTheRestButNothingBeforeIt)
{
    for (unsigned threads : {1u, 3u}) {
        std::vector<std::atomic<int>> runs(500);
        run_parallel_jobs(runs.size(), threads, [&](size_t i) {
            runs[i].fetch_add(1);
            return i != 100;
        });
        for (size_t i = 0; i <= 100; ++i) ASSERT_EQ(runs[i].load(), 1) << i;
        int after = 0;
        for (size_t i = 101; i < runs.size(); ++i) after += runs[i].load();
        EXPECT_LT(after, 400) << threads << " threads";  // the hand-out stopped
        if (threads == 1) {
            EXPECT_EQ(after, 0);
        }
    }
}

TEST(ParallelJobs, TheCallerCanStopTheHandOut)
{
    std::atomic<int> ran{0};
    int reports = 0;
    run_parallel_jobs(
        1000, 1,
        [&](size_t) {
            ran.fetch_add(1);
            return true;
        },
        [&] { return ++reports < 10; });
    EXPECT_EQ(ran.load(), 10);
}

TEST(ParallelJobs, ThreadCountIsBoundedByTheJobs)
{
    EXPECT_EQ(thread_count(8, 3), 3u);
    EXPECT_EQ(thread_count(2, 100), 2u);
    EXPECT_EQ(thread_count(0, 100), std::min<unsigned>(hardware_threads(), 100));
    EXPECT_EQ(thread_count(4, 0), 1u);
    EXPECT_GE(hardware_threads(), 1u);
    run_parallel_jobs(0, 4, [](size_t) { return true; });  // nothing to do, nothing happens
}

}  // namespace
}  // namespace contour::detail
