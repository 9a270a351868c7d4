// The 3D view's camera: orbit (yaw about the vertical, pitch), zoom and pan,
// orthographic. Points are relative to the scene's origin (doubles until here).
#pragma once

#include <array>

namespace contour::tablet {

struct ScreenPoint {
    float x = 0, y = 0;
    float depth = 0;  // larger is farther from the viewer
};

struct OrbitView {
    double yaw_deg = 30, pitch_deg = 25;  // pitch: the view looks down by this much
    double zoom = 1.0;
    double pan_x = 0, pan_y = 0;  // screen pixels

    // Onto a viewport at (left, top) of the given size, showing a sphere of `radius` whole at zoom 1.
    // The rotation of project(): rows giving right, up and depth of a point (the GPU's mesh uses it too).
    std::array<double, 9> rows() const;
    // Pixels per scene unit in a viewport of that size.
    double pixels_per_unit(float width, float height, double radius) const;
    ScreenPoint project(double x, double y, double z, float left, float top, float width, float height,
                        double radius) const;

    void orbit(double dx_pixels, double dy_pixels);  // a one-finger drag
    void pinch(double factor);                       // zoom by factor, kept in 0.1..50
};

}  // namespace contour::tablet
