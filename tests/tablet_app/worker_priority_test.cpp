// The model update's threads run below the UI: lowering a thread changes only
// that thread, and the threads it starts (as the core's thread pool does) inherit it.
#include "model_worker.hpp"
#include "worker_priority.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <thread>

using namespace contour::tablet;

namespace {

int this_thread_policy()
{
    int policy = -1;
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
    return policy;
}

}  // namespace

TEST(WorkerPriority, ALoweredThreadAndItsChildrenRunBelowTheOthers)
{
    const int ui_nice = this_thread_nice();
    if (ui_nice + 5 > 19) GTEST_SKIP() << "already at nice " << ui_nice;
    const int ui_policy = this_thread_policy();
    int worker_nice = 0, worker_policy = -1, child_nice = 0, child_policy = -1;
    bool lowered = false;
    std::thread worker([&] {
        lowered = lower_this_thread_priority(5);
        worker_nice = this_thread_nice();
        worker_policy = this_thread_policy();
        std::thread child([&] {
            child_nice = this_thread_nice();
            child_policy = this_thread_policy();
        });
        child.join();
    });
    worker.join();
    EXPECT_TRUE(lowered);
    EXPECT_EQ(worker_nice, ui_nice + 5);
    EXPECT_EQ(worker_policy, SCHED_BATCH);
    EXPECT_EQ(child_nice, worker_nice);
    EXPECT_EQ(child_policy, SCHED_BATCH);
    // The calling thread (the UI) is untouched.
    EXPECT_EQ(this_thread_nice(), ui_nice);
    EXPECT_EQ(this_thread_policy(), ui_policy);
}

TEST(WorkerPriority, TheModelUpdateRunsAsItsSettingsSay)
{
    const int ui_nice = this_thread_nice();
    if (ui_nice + 7 > 19) GTEST_SKIP() << "already at nice " << ui_nice;
    ModelWorker worker;
    worker.set_settings({1, 7});
    // No sketches: the update fails at once, after the worker has lowered itself.
    ASSERT_TRUE(worker.start(ModelInput{}));
    worker.wait();
    EXPECT_EQ(worker.state(), ModelWorker::State::failed);
    EXPECT_EQ(worker.threads_used(), 1);
    EXPECT_EQ(worker.nice_used(), ui_nice + 7);
    EXPECT_EQ(this_thread_nice(), ui_nice);
    // By default: every hardware thread, 10 below the UI.
    worker.set_settings({});
    ASSERT_TRUE(worker.start(ModelInput{}));
    worker.wait();
    EXPECT_EQ(worker.threads_used(), static_cast<int32_t>(std::max(1u, std::thread::hardware_concurrency())));
    EXPECT_EQ(worker.nice_used(), std::min(19, ui_nice + 10));
}
