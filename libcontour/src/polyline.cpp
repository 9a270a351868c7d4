#include "contour/polyline.hpp"

namespace contour {
namespace {

template <class Points>
double polyline_length(const Points& points, bool closed)
{
    double length = 0.0;
    for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
    if (closed && points.size() > 2) length += (points.front() - points.back()).norm();
    return length;
}

}  // namespace

double Polyline2::length() const { return polyline_length(points, closed); }
double Polyline3::length() const { return polyline_length(points, closed); }

}  // namespace contour
