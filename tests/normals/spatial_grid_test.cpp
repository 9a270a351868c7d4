#include "normals/spatial_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace contour::normals {
namespace {

// The nearest point strictly within the radius, the lowest index among equally near ones.
int32_t nearest_by_scan(const std::vector<Vec3>& points, const Vec3& p, double radius)
{
    int32_t best = -1;
    double best_distance = radius;
    for (size_t i = 0; i < points.size(); ++i) {
        const double d = (points[i] - p).norm();
        if (d < best_distance) {
            best_distance = d;
            best = static_cast<int32_t>(i);
        }
    }
    return best;
}

TEST(PointGrid, FindsWhatAScanFindsAtAnyOffset)
{
    for (const Vec3& offset : {Vec3(0.0, 0.0, 0.0), Vec3(-2500.0, 4000.0, -300.0)}) {
        std::mt19937 random(17);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        const double radius = 0.5;
        PointGrid grid(radius, 16);  // grows as points come
        std::vector<Vec3> points;
        for (int i = 0; i < 3000; ++i) {
            points.push_back(offset + 12.0 * Vec3(unit(random), unit(random), unit(random)));
            grid.insert(points.back(), static_cast<int32_t>(points.size()) - 1);
        }
        for (int trial = 0; trial < 5000; ++trial) {
            // Half the queries just around a point, where the radius decides.
            const Vec3 p = trial % 2 == 0 ? offset + 12.0 * Vec3(unit(random), unit(random), unit(random))
                                          : points[static_cast<size_t>(trial) % points.size()] +
                                                radius * Vec3(unit(random), unit(random), unit(random));
            const double r = trial % 3 == 0 ? 0.2 : radius;
            ASSERT_EQ(grid.nearest_within(p, r, points), nearest_by_scan(points, p, r)) << "trial " << trial;
        }
    }
}

TEST(PointGrid, EmptyFindsNothing)
{
    const PointGrid grid(1.0, 0);
    EXPECT_EQ(grid.nearest_within(Vec3::Zero(), 1.0, {}), -1);
}

// Every size and key range picks its own digits (or a comparison sort): each
// must give std::sort's order, ties kept in index order.
TEST(RadixSortByKey, SortsAsStdSortDoesForEverySizeAndKeyRange)
{
    std::mt19937_64 random(11);
    for (const uint64_t key_count : {uint64_t{1}, uint64_t{2}, uint64_t{37}, uint64_t{1} << 10, uint64_t{562500},
                                     uint64_t{1} << 24, uint64_t{1} << 40}) {
        for (const size_t size : {size_t{0}, size_t{1}, size_t{2}, size_t{17}, size_t{120}, size_t{240}, size_t{511},
                                  size_t{513}, size_t{3000}}) {
            std::uniform_int_distribution<uint64_t> key(0, key_count - 1);
            std::vector<std::pair<uint64_t, int32_t>> entries(size);
            for (size_t i = 0; i < size; ++i) entries[i] = {key(random), static_cast<int32_t>(i)};
            std::vector<std::pair<uint64_t, int32_t>> expected = entries;
            std::sort(expected.begin(), expected.end());
            radix_sort_by_key(entries, key_count);
            ASSERT_EQ(entries, expected) << "keys below " << key_count << ", " << size << " entries";
        }
    }
}

}  // namespace
}  // namespace contour::normals
