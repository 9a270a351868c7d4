// The real shape of logging data: on every level an ore drive along strike and
// cross-cuts across it, advanced round by round; where a round is in or near
// ore the geologist maps both ribs, the back and the new face. Each sketch is
// a small window, so the contact arrives as many short open arcs that meet at
// the windows' shared edges, in clusters along the drives.
#pragma once

#include "contour/status.hpp"
#include "contour/synth/section.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace contour::synth {

struct DriftLayout {
    double drift_azimuth_deg = 30.0;  // ore drives run along this (the strike); cross-cuts at right angles
    double level_spacing = 20.0;      // floors at RL = k * level_spacing (mines: 15-30 m)
    double drift_width = 5.0;
    double drift_height = 5.0;
    double advance = 3.5;             // metres per round: one face sketch each (3-4 m)
    double cross_cut_spacing = 15.0;  // along strike, from the bounds' centre (10-25 m)
    double ore_margin = 3.0;          // a round is mapped when the contact comes within this distance of it
    bool ore_drives = true;           // one per level, along strike where the level holds the most ore
    bool cross_cuts = true;           // across the whole bounds; rounds inside the ore drive are left out
};

// Which surface of the drift a window maps. Left and right as seen facing the
// direction of advance.
enum class DriftSurface : int32_t { left_rib = 0, right_rib = 1, back = 2, face = 3 };

// A rib is the vertical plane along the drift at +- half the width (u along
// the drift, v up); the back the horizontal plane at the back's RL (u along,
// v to the left); a face the vertical plane across the drift at the end of its
// round (u to the left, v up). The plane's name says all: "L1000-XC03 R05 back".
struct DriftWindow {
    SectionPlane plane;
    DriftSurface surface = DriftSurface::face;
    std::string station;  // the drift's survey station, "L1000-XC03" or "L1000-OD"
};

// Levels bottom to top; per level the ore drive, then the cross-cuts along
// strike; per drift its mapped rounds in the order of advance, each as left
// rib, right rib, back, face. Errors: invalid_argument for non-positive sizes,
// a negative margin, non-finite values; out_of_memory if the layout could
// produce more than 10^6 rounds.
Result<std::vector<DriftWindow>> drift_windows(const Body& body, const DriftLayout& layout = {});

// Slices every window: ids continue from options.first_id, sketch_id = window
// index, station = the window's station.
Result<std::vector<SampledPolyline>> slice_drift_windows(const Body& body, std::span<const DriftWindow> windows,
                                                         const SliceOptions& options = {});

}  // namespace contour::synth
