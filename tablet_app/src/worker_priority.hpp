// The model update's threads run below the UI: on a 2-core tablet the update
// would otherwise take the cores the UI needs to draw its next frame in time.
// Linux keeps the scheduling policy and the nice value per thread, and a
// thread starts with its creator's, so lowering the worker thread before it
// calls ct_model_update also lowers the threads the core starts for it.
#pragma once

namespace contour::tablet {

// SCHED_BATCH (no wakeup preemption of the UI) and `nice` added to the calling
// thread's nice value. Lowering needs no privilege; false when the system refused.
bool lower_this_thread_priority(int nice);

// The calling thread's nice value.
int this_thread_nice();

}  // namespace contour::tablet
