// Checks on option values, answered with invalid_argument naming the option.
#pragma once

#include "contour/polyline.hpp"
#include "contour/status.hpp"

#include <cmath>
#include <string>

namespace contour::synth::detail {

inline Status require_positive(double value, const char* what)
{
    if (std::isfinite(value) && value > 0.0) return Status::success();
    return Status::error(Errc::invalid_argument,
                         std::string(what) + " must be positive and finite, got " + std::to_string(value));
}

inline Status require_finite(double value, const char* what)
{
    if (std::isfinite(value)) return Status::success();
    return Status::error(Errc::invalid_argument, std::string(what) + " must be finite");
}

inline Status require_finite(const Vec3& value, const char* what)
{
    if (value.allFinite()) return Status::success();
    return Status::error(Errc::invalid_argument, std::string(what) + " must be finite");
}

}  // namespace contour::synth::detail
