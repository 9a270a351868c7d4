// The plane sets a mine samples an orebody with, laid over a body's bounds:
// horizontal levels, vertical cross-cuts across strike, a longitudinal section
// along strike and an inclined raise. Windows cover the bounds plus a margin,
// so the sections mostly come out as closed loops.
#pragma once

#include "contour/status.hpp"
#include "contour/synth/section.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace contour::synth {

struct MineSectionOptions {
    double strike_azimuth_deg = 30.0;  // the drives' direction, clockwise from grid north

    bool levels = true;
    double level_spacing = 12.0;  // planes at RL = k * level_spacing, named "L<RL>"
    bool cross_cuts = true;
    double cross_cut_spacing = 15.0;  // vertical planes normal to strike every spacing from the centre, "XC01", ...
    bool longitudinal = true;         // one vertical plane along strike through the centre, "LONG"
    bool raise = true;                // one plane through the centre containing the across-strike horizontal,
    double raise_dip_deg = 60.0;      // inclined this much along strike, "RAISE60"

    double margin = 5.0;  // how far the windows reach beyond the bounds
};

// Levels (bottom to top), cross-cuts (along strike), longitudinal, raise. Only
// planes that cut the bounds. Errors: invalid_argument for non-positive spacings,
// a negative margin, a raise dip outside (0, 90], or empty or non-finite bounds;
// out_of_memory if the spacings ask for more than 100 000 planes.
Result<std::vector<SectionPlane>> mine_sections(const Eigen::AlignedBox3d& bounds,
                                                const MineSectionOptions& options = {});

// All of them sliced through the body (slice_planes): ids unique across planes,
// sketch_id = plane index, station = plane name.
Result<std::vector<SampledPolyline>> mine_sections_of(const Body& body, const MineSectionOptions& options = {},
                                                      const SliceOptions& slice = {});

}  // namespace contour::synth
