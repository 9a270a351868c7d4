// Maps the progress of one phase of a long operation onto [0, 1] and turns a callback's
// "stop" into Errc::cancelled. What the callback sees never decreases, even when a phase
// runs more passes than it planned for.
#pragma once

#include "contour/status.hpp"

#include <algorithm>
#include <functional>

namespace contour::detail {

class ProgressReporter {
public:
    explicit ProgressReporter(const std::function<bool(double)>& callback) : callback_(callback) {}

    void begin_phase(double begin, double end)
    {
        begin_ = begin;
        end_ = end;
    }

    // `fraction` of the current phase is done.
    Status report(double fraction) const
    {
        if (!callback_) return Status::success();
        last_ = std::max(last_, begin_ + (end_ - begin_) * std::clamp(fraction, 0.0, 1.0));
        if (!callback_(last_)) return Status::error(Errc::cancelled, "cancelled by the progress callback");
        return Status::success();
    }

private:
    const std::function<bool(double)>& callback_;
    double begin_ = 0;
    double end_ = 1;
    mutable double last_ = 0;
};

}  // namespace contour::detail
