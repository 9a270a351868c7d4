#include "worker_priority.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>

namespace contour::tablet {

bool lower_this_thread_priority(int nice)
{
    sched_param param{};
    param.sched_priority = 0;  // the only priority SCHED_BATCH has
    const bool batch = pthread_setschedparam(pthread_self(), SCHED_BATCH, &param) == 0;
    // PRIO_PROCESS with a thread id sets that one thread's nice value on Linux.
    const bool niced =
        nice == 0 || setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), this_thread_nice() + nice) == 0;
    return batch && niced;
}

int this_thread_nice()
{
    errno = 0;  // -1 is a valid nice value: only errno tells a failure
    const int value = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
    return errno == 0 ? value : 0;
}

}  // namespace contour::tablet
