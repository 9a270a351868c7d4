// Digitisation noise: the error of tracing a sketch, as an in-plane jitter of
// every vertex, reproducible from a seed on every platform.
#pragma once

#include "contour/status.hpp"
#include "contour/synth/section.hpp"

#include <cstdint>
#include <vector>

namespace contour::synth {

// Moves every vertex by a Gaussian offset of standard deviation sigma_m along
// each of its plane's u and v, so vertices stay on their section plane. The
// true normals are left as they were (the truth at the unperturbed point).
// The Gaussians come from std::mt19937_64 by Box-Muller, which the standard
// fixes bit for bit, unlike std::normal_distribution.
// Errors: invalid_argument for a negative or non-finite sigma, or a line whose
// plane has no orthonormal u, v (nothing is changed then).
Status add_digitisation_noise(std::vector<SampledPolyline>& lines, double sigma_m, uint64_t seed);

}  // namespace contour::synth
