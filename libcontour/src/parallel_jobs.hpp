// Independent jobs spread over the machine's cores, for the heavy loops of the
// model (local solves, field evaluation). Jobs are handed out in increasing
// index order from a shared counter, so uneven jobs balance themselves.
//
// Never fails: a worker thread that cannot be started (no memory, a thread
// limit) leaves its share to the others, and the calling thread always works
// too, so with no extra thread at all the jobs simply run in order on it.
// Threads are POSIX threads rather than std::thread, whose constructor reports
// failure by throwing.
#pragma once

#include <cstddef>
#include <functional>

namespace contour::detail {

// The hardware's thread count, at least 1.
unsigned hardware_threads();

// `requested` threads, with 0 meaning hardware_threads(), and never more than `jobs`.
unsigned thread_count(unsigned requested, size_t jobs);

// Runs job(i) for i in [0, count) on up to `threads` threads (the caller's among them); returns
// once all started jobs have finished. A job returning false stops the hand-out: jobs not yet
// started are skipped (jobs already running finish). Every job with an index below that of the
// first one skipped has run. `on_caller`, if set, runs on the calling thread after each job it
// ran (for progress callbacks, which must not be called from other threads); returning false
// stops the hand-out the same way.
void run_parallel_jobs(size_t count, unsigned threads, const std::function<bool(size_t)>& job,
                       const std::function<bool()>& on_caller = {});

}  // namespace contour::detail
