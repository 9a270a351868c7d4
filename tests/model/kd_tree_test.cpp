#include "kd_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace contour::model_detail {
namespace {

std::vector<Vec3> random_points(size_t n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Vec3> points(n);
    for (auto& p : points) p = Vec3(u(rng), u(rng), 0.2 * u(rng));
    return points;
}

TEST(KdTree, WithinFindsExactlyThePointsOfBruteForce)
{
    const auto points = random_points(3000, 1);
    const KdTree tree(points);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-1.2, 1.2), r(0, 0.5);
    for (int q = 0; q < 200; ++q) {
        const Vec3 centre(u(rng), u(rng), u(rng));
        const double radius = r(rng);
        std::vector<uint32_t> found;
        tree.within(centre, radius, found);
        std::sort(found.begin(), found.end());
        std::vector<uint32_t> expected;
        for (uint32_t i = 0; i < points.size(); ++i)
            if ((points[i] - centre).norm() <= radius) expected.push_back(i);
        ASSERT_EQ(found, expected) << "query " << q;
        EXPECT_EQ(tree.more_than(centre, radius, expected.size()), false);
        if (!expected.empty()) {
            EXPECT_EQ(tree.more_than(centre, radius, expected.size() - 1), true);
        }
    }
}

TEST(KdTree, TwoThreadsBuildTheTreeOneThreadBuilds)
{
    // Large enough that the halves are built in parallel; the point order of the answers (the
    // tree's leaf order) must match too, as callers that do not sort would see it.
    for (size_t n : {4096u, 5000u, 9999u}) {
        const auto points = random_points(n, 3);
        const KdTree serial(points, 1), parallel(points, 2);
        std::mt19937 rng(4);
        std::uniform_real_distribution<double> u(-1.2, 1.2), r(0, 0.4);
        for (int q = 0; q < 100; ++q) {
            const Vec3 centre(u(rng), u(rng), u(rng));
            const double radius = r(rng);
            std::vector<uint32_t> a, b;
            serial.within(centre, radius, a);
            parallel.within(centre, radius, b);
            ASSERT_EQ(a, b) << n << " points, query " << q;
            std::vector<uint32_t> expected;
            for (uint32_t i = 0; i < points.size(); ++i)
                if ((points[i] - centre).norm() <= radius) expected.push_back(i);
            std::sort(b.begin(), b.end());
            ASSERT_EQ(b, expected) << n << " points, query " << q;
        }
    }
}

TEST(KdTree, DuplicatePointsAndZeroRadius)
{
    const std::vector<Vec3> points(50, Vec3(1, 2, 3));
    const KdTree tree(points);
    std::vector<uint32_t> found;
    tree.within(Vec3(1, 2, 3), 0, found);
    EXPECT_EQ(found.size(), 50u);
    found.clear();
    tree.within(Vec3(1, 2, 3.1), 0.05, found);
    EXPECT_TRUE(found.empty());
}

TEST(KdTree, EmptyTreeFindsNothing)
{
    const KdTree tree(std::vector<Vec3>{});
    std::vector<uint32_t> found;
    tree.within(Vec3::Zero(), 10, found);
    EXPECT_TRUE(found.empty());
    EXPECT_FALSE(tree.more_than(Vec3::Zero(), 10, 0));
}

}  // namespace
}  // namespace contour::model_detail
