// Validation of a Placement shared by the body factories.
#pragma once

#include "contour/synth/body.hpp"
#include "validation.hpp"

namespace contour::synth::detail {

inline Status check_placement(const Placement& placement)
{
    CT_RETURN_IF_ERROR(require_finite(placement.origin, "placement.origin"));
    CT_RETURN_IF_ERROR(require_finite(placement.strike_azimuth_deg, "placement.strike_azimuth_deg"));
    return require_finite(placement.dip_deg, "placement.dip_deg");
}

}  // namespace contour::synth::detail
