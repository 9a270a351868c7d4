#include "frame_times.hpp"

#include "contour/atomic_file.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>

namespace contour::tablet {

namespace {

double ms(FrameTimes::Clock::duration d)
{
    return std::chrono::duration<double, std::milli>(d).count();
}

double thread_cpu_ms()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// Nearest-rank percentile: a value that was measured, never an interpolation.
double percentile(std::vector<double> values, double p)
{
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const size_t rank = static_cast<size_t>(p / 100.0 * static_cast<double>(values.size()) + 0.999999);
    return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

std::string summary(const std::vector<double>& values)
{
    char text[160];
    std::snprintf(text, sizeof text, "{\"median\": %.3f, \"p95\": %.3f, \"max\": %.3f, \"each\": [",
                  percentile(values, 50), percentile(values, 95), percentile(values, 100));
    std::string out = text;
    for (size_t i = 0; i < values.size(); ++i) {
        std::snprintf(text, sizeof text, "%s%.3f", i ? ", " : "", values[i]);
        out += text;
    }
    return out + "]}";
}

}  // namespace

void FrameTimes::begin_frame()
{
    const Clock::time_point now = Clock::now();
    if (!frame_ms_.empty()) interval_ms_.push_back(ms(now - start_));
    start_ = now;
    start_cpu_ms_ = thread_cpu_ms();
}

void FrameTimes::end_frame()
{
    frame_ms_.push_back(ms(Clock::now() - start_));
    cpu_ms_.push_back(thread_cpu_ms() - start_cpu_ms_);
}

void FrameTimes::set_update(Clock::time_point start, Clock::time_point end, int threads, int nice)
{
    update_seconds_ = std::chrono::duration<double>(end - start).count();
    update_threads_ = threads;
    worker_nice_ = nice;
}

std::string FrameTimes::json() const
{
    char head[160];
    std::snprintf(head, sizeof head, "{\"frames\": %zu, \"update_seconds\": %.3f, \"update_threads\": %d, \"worker_nice\": %d, ",
                  frame_ms_.size(), update_seconds_, update_threads_, worker_nice_);
    return std::string(head) + "\"frame_ms\": " + summary(frame_ms_) + ", \"ui_cpu_ms\": " + summary(cpu_ms_) +
           ", \"interval_ms\": " + summary(interval_ms_) + "}\n";
}

Status FrameTimes::write(const std::string& path) const
{
    return write_file_atomically(path, json());
}

}  // namespace contour::tablet
