// How far the model lies from the true surface of the synthetic body: the
// demo's report card, computed after the run (the run never sees the body).
#pragma once

#include "contour/mesh.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"
#include "contour/synth/body.hpp"

#include <span>

namespace contour::demo {

struct TruthError {
    double model_rms = 0.0;  // model vertices to the true surface, metres
    double model_max = 0.0;
    // The true surface (meshed at `cell`) to the model, over the part of it
    // within `reach` of a mapped contact: no model knows the ore nobody mapped.
    double truth_max = 0.0;
    double truth_rms = 0.0;
    double covered_share = 0.0;  // of the true surface's area, that part
    double body_diagonal = 0.0;  // of the body's bounds, for percentages
};

// Errc::invalid_argument for an empty mesh, a non-positive cell or reach, or
// no true surface within reach of the contacts; errors of meshing the body and
// of the distance computation.
Result<TruthError> error_against_truth(const Mesh& model, const synth::Body& body, double cell,
                                       std::span<const Polyline3> contacts, double reach = 10.0);

}  // namespace contour::demo
