#include "contour/synth/noise.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace contour::synth {
namespace {

// A uniform double in (0, 1): 53 random bits, offset by half a step so that
// log() never sees zero.
double open_unit(std::mt19937_64& engine)
{
    return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53;
}

bool orthonormal(const SectionPlane& plane)
{
    constexpr double tolerance = 1e-9;
    return std::abs(plane.u.norm() - 1.0) <= tolerance && std::abs(plane.v.norm() - 1.0) <= tolerance &&
           std::abs(plane.u.dot(plane.v)) <= tolerance;
}

}  // namespace

Status add_digitisation_noise(std::vector<SampledPolyline>& lines, double sigma_m, uint64_t seed)
{
    if (!(std::isfinite(sigma_m) && sigma_m >= 0.0)) {
        return Status::error(Errc::invalid_argument, "sigma_m must be finite and not negative");
    }
    for (const SampledPolyline& line : lines) {
        if (!orthonormal(line.plane)) {
            return Status::error(Errc::invalid_argument, "polyline " + std::to_string(line.line.id) +
                                                             ": its plane's u and v are not orthonormal");
        }
    }
    std::mt19937_64 engine(seed);
    for (SampledPolyline& line : lines) {
        for (Vec3& point : line.line.points) {
            const double radius = sigma_m * std::sqrt(-2.0 * std::log(open_unit(engine)));
            const double angle = 2.0 * std::numbers::pi * open_unit(engine);
            point += radius * (std::cos(angle) * line.plane.u + std::sin(angle) * line.plane.v);
        }
    }
    return Status::success();
}

}  // namespace contour::synth
