#include "kd_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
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

// What within() must find, by brute force: the indices of the points within radius of centre
// that `counts` takes, ascending; and what it found, ascending.
std::vector<uint32_t> within_by_brute_force(const std::vector<Vec3>& points, const Vec3& centre, double radius,
                                            const std::function<bool(uint32_t)>& counts)
{
    std::vector<uint32_t> expected;
    for (uint32_t i = 0; i < points.size(); ++i)
        if (counts(i) && (points[i] - centre).norm() <= radius) expected.push_back(i);
    return expected;
}
std::vector<uint32_t> sorted_within(const KdTree& tree, const Vec3& centre, double radius)
{
    std::vector<uint32_t> found;
    tree.within(centre, radius, found);
    std::sort(found.begin(), found.end());
    return found;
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
        const std::vector<uint32_t> expected = within_by_brute_force(points, centre, radius, [](uint32_t) { return true; });
        ASSERT_EQ(sorted_within(tree, centre, radius), expected) << "query " << q;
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
            std::sort(b.begin(), b.end());
            ASSERT_EQ(b, within_by_brute_force(points, centre, radius, [](uint32_t) { return true; }))
                << n << " points, query " << q;
        }
    }
}

// The brute-force answer nearest() must give: ordered by squared distance, then index.
std::vector<uint32_t> nearest_by_brute_force(const std::vector<Vec3>& points, const Vec3& centre, size_t count,
                                             const std::function<bool(uint32_t)>& accept)
{
    std::vector<std::pair<double, uint32_t>> keyed;
    for (uint32_t i = 0; i < points.size(); ++i)
        if (accept(i)) keyed.emplace_back((points[i] - centre).squaredNorm(), i);
    std::sort(keyed.begin(), keyed.end());
    std::vector<uint32_t> order;
    for (size_t k = 0; k < std::min(count, keyed.size()); ++k) order.push_back(keyed[k].second);
    return order;
}

TEST(KdTree, NearestFindsTheNearestOfBruteForceTiesByIndex)
{
    // Points on a coarse lattice, each twice: many exact ties in distance, and duplicates.
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> cell(-6, 6);
    std::vector<Vec3> points;
    for (int i = 0; i < 1500; ++i) points.emplace_back(0.1 * cell(rng), 0.1 * cell(rng), 0.05 * cell(rng));
    const std::vector<Vec3> twice = points;
    points.insert(points.end(), twice.begin(), twice.end());
    const KdTree tree(points);
    std::uniform_int_distribution<int> centre_cell(-8, 8);
    for (int q = 0; q < 200; ++q) {
        const Vec3 centre(0.1 * centre_cell(rng), 0.1 * centre_cell(rng), 0.05 * centre_cell(rng));
        const size_t count = std::uniform_int_distribution<size_t>(1, 400)(rng);
        // Every point, and those above a plane (as the partition asks for points off a section).
        const std::function<bool(uint32_t)> all = [](uint32_t) { return true; };
        const std::function<bool(uint32_t)> above = [&](uint32_t i) { return points[i].z() > 0.1; };
        for (const auto* accept : {&all, &above}) {
            std::vector<uint32_t> found = {7};  // appended to, not replaced
            tree.nearest(centre, count, [&](uint32_t i, double d2) {
                EXPECT_EQ(d2, (points[i] - centre).squaredNorm());
                return (*accept)(i);
            }, found);
            ASSERT_FALSE(found.empty());
            EXPECT_EQ(found.front(), 7u);
            found.erase(found.begin());
            ASSERT_EQ(found, nearest_by_brute_force(points, centre, count, *accept)) << "query " << q;
        }
    }
    // More wanted than there are: all of them.
    std::vector<uint32_t> everything;
    tree.nearest(Vec3::Zero(), points.size() + 10, [](uint32_t, double) { return true; }, everything);
    EXPECT_EQ(everything.size(), points.size());
    std::vector<uint32_t> none;
    tree.nearest(Vec3::Zero(), 0, [](uint32_t, double) { return true; }, none);
    KdTree(std::vector<Vec3>{}).nearest(Vec3::Zero(), 5, [](uint32_t, double) { return true; }, none);
    EXPECT_TRUE(none.empty());
}

TEST(KdTree, ATreeOfSomePointsAnswersTheirIndicesInTheWhole)
{
    const auto points = random_points(2000, 6);
    std::vector<Vec3> some;
    std::vector<uint32_t> indices;
    for (uint32_t i = 0; i < points.size(); i += 3) some.push_back(points[i]), indices.push_back(i);
    const KdTree tree(some, indices);
    EXPECT_EQ(tree.size(), some.size());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.2, 1.2), r(0, 0.4);
    for (int q = 0; q < 100; ++q) {
        const Vec3 centre(u(rng), u(rng), u(rng));
        const double radius = r(rng);
        const auto every_third = [](uint32_t i) { return i % 3 == 0; };
        ASSERT_EQ(sorted_within(tree, centre, radius), within_by_brute_force(points, centre, radius, every_third))
            << "query " << q;
        std::vector<uint32_t> nearest;
        tree.nearest(centre, 20, [](uint32_t, double) { return true; }, nearest);
        ASSERT_EQ(nearest, nearest_by_brute_force(points, centre, 20, every_third)) << "query " << q;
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
