#include "hartley_normalisation.hpp"

#include <cmath>

namespace contour::georef::detail {

Normalised hartley_normalise(std::span<const Vec2> points)
{
    Vec2 centroid = Vec2::Zero();
    for (const Vec2& p : points) centroid += p;
    centroid /= static_cast<double>(points.size());
    double mean_distance = 0.0;
    for (const Vec2& p : points) mean_distance += (p - centroid).norm();
    mean_distance /= static_cast<double>(points.size());
    const double scale = std::sqrt(2.0) / mean_distance;

    Normalised out;
    out.transform << scale, 0.0, -scale * centroid.x(), 0.0, scale, -scale * centroid.y(), 0.0, 0.0, 1.0;
    out.points.reserve(points.size());
    for (const Vec2& p : points) out.points.push_back(scale * (p - centroid));
    return out;
}

}  // namespace contour::georef::detail
