#include <contour/polyline.hpp>
#include <contour/version.hpp>

#include <cstdio>

int main()
{
    contour::Polyline3 square;
    square.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    square.closed = true;
    std::printf("contour %s segments %zu\n", contour::version_string(), square.segment_count());
    return square.length() == 4.0 ? 0 : 1;
}
