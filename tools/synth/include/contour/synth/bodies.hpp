// The five analytic orebodies of the test, benchmark and demo cases, each about
// 150 m long by default and placed at E 520 000, N 6 700 000, RL 1 000.
// Dimensions are in the body's local axes (see Placement): strike, dip, thickness.
// Every value() is C1 near the surface, so the true normals are well defined.
#pragma once

#include "contour/status.hpp"
#include "contour/synth/body.hpp"

#include <memory>
#include <vector>

namespace contour::synth {

// An ellipsoid: the plain lens.
struct EllipsoidLensOptions {
    Vec3 semi_axes = Vec3(75.0, 25.0, 12.0);  // along strike, down dip, across
    Placement placement{.dip_deg = 40.0};
};
Result<std::unique_ptr<Body>> make_ellipsoidal_lens(const EllipsoidLensOptions& options = {});

// A tabular vein of even thickness whose mid-surface is folded about axes that
// run down dip (z = amplitude * sin(2 pi x / wavelength)) over an elliptical
// outline; the rim is a half-round of half the thickness around the outline.
struct FoldedVeinOptions {
    double half_strike = 71.0;  // the outline's semi-axes; the rim adds half the thickness
    double half_dip = 41.0;
    double thickness = 8.0;  // measured across the unfolded plane
    double fold_amplitude = 8.0;
    double fold_wavelength = 70.0;
    Placement placement{.dip_deg = 60.0};
};
Result<std::unique_ptr<Body>> make_folded_vein(const FoldedVeinOptions& options = {});

// Two overlapping ellipsoidal lenses joined by a smooth union: a crease, a
// waist and two lobes. The lenses sit at -/+ half of `offset` from the origin.
struct MergedLensesOptions {
    Vec3 first_semi_axes = Vec3(50.0, 22.0, 11.0);
    Vec3 second_semi_axes = Vec3(45.0, 20.0, 10.0);
    Vec3 offset = Vec3(60.0, 4.0, 3.0);  // second centre minus first centre, local
    double second_yaw_deg = 20.0;        // the second lens turned about the local z axis
    double blend = 6.0;                  // metres over which the union is rounded
    Placement placement{.dip_deg = 45.0};
};
Result<std::unique_ptr<Body>> make_merged_lenses(const MergedLensesOptions& options = {});

// A thin steep plate: flat faces, a half-round rim of half the thickness, and
// corners rounded in plan.
struct TabularBodyOptions {
    double length = 100.0;  // along strike, rim included
    double height = 60.0;   // down dip, rim included
    double thickness = 4.0;
    double corner_radius = 10.0;  // of the outline's corners in plan, at the mid-plane
    Placement placement{.dip_deg = 75.0};
};
Result<std::unique_ptr<Body>> make_thin_steep_tabular(const TabularBodyOptions& options = {});

// An ellipsoidal lens bent along a circular arc in its strike-thickness plane
// (a banana): both ends curve towards the hanging wall.
struct BentLensOptions {
    double semi_arc_length = 70.0;  // half the length along the arc
    double semi_width = 15.0;       // down dip
    double semi_thickness = 10.0;
    double bend_radius = 90.0;  // of the arc through the lens' mid-surface; must exceed semi_thickness
    Placement placement{.dip_deg = 50.0};
};
Result<std::unique_ptr<Body>> make_bent_lens(const BentLensOptions& options = {});

// The five bodies above with their default options, in that order.
std::vector<std::unique_ptr<Body>> standard_bodies();

}  // namespace contour::synth
