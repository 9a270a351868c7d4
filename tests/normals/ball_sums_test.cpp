#include "normals/ball_sums.hpp"

#include <gtest/gtest.h>

#include <random>
#include <tuple>

namespace contour::normals {
namespace {

// Points along random curves (the tree must be exact where curves cross a
// ball's surface) plus a clump of duplicates, as digitised data has. Twelve
// curves of 400 points take the tree over runs in Morton order, of 100 the
// tree in polyline order.
std::vector<WorkingPolyline> random_curves(uint32_t seed, const Vec3& offset, int per_curve = 400)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<WorkingPolyline> lines(12);
    for (WorkingPolyline& w : lines) {
        Vec3 p = offset + 40.0 * Vec3(unit(random), unit(random), unit(random));
        const Vec3 step = Vec3(unit(random), unit(random), unit(random)).normalized();
        for (int i = 0; i < per_curve; ++i) {
            p += step + 0.3 * Vec3(unit(random), unit(random), unit(random));
            w.points.push_back(p);
        }
    }
    lines.front().points.insert(lines.front().points.end(), 50, lines.front().points.front());
    return lines;
}

BallSum scan(const std::vector<WorkingPolyline>& lines, const Vec3& centre, double radius)
{
    BallSum out;
    for (const WorkingPolyline& w : lines)
        for (const Vec3& q : w.points)
            if ((q - centre).squaredNorm() <= radius * radius) {
                out.sum += q;
                ++out.count;
            }
    return out;
}

class BallSumsTest : public ::testing::TestWithParam<std::tuple<Vec3, int>> {};

TEST_P(BallSumsTest, AgreesWithAScanOfEveryPoint)
{
    const Vec3 offset = std::get<0>(GetParam());
    const auto lines = random_curves(7, offset, std::get<1>(GetParam()));
    const BallSums sums(lines);
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 400; ++trial) {
        const Vec3 centre = offset + 60.0 * Vec3(unit(random), unit(random), unit(random));
        const double radius = trial % 10 == 0 ? 500.0 : 30.0 * (1.0 + unit(random));
        const BallSum fast = sums.within(centre, radius);
        const BallSum slow = scan(lines, centre, radius);
        ASSERT_EQ(fast.count, slow.count) << "trial " << trial;
        if (slow.count > 0) {
            const Vec3 fast_mean = fast.sum / static_cast<double>(fast.count);
            const Vec3 slow_mean = slow.sum / static_cast<double>(slow.count);
            EXPECT_LT((fast_mean - slow_mean).norm(), 1e-6) << "trial " << trial;
        }
    }
}

TEST_P(BallSumsTest, ABallThroughAPointCountsIt)
{
    const auto lines = random_curves(3, std::get<0>(GetParam()), std::get<1>(GetParam()));
    const BallSums sums(lines);
    const Vec3 q = lines[4].points[100];
    const Vec3 centre = q + Vec3(3.0, 4.0, 0.0);
    EXPECT_EQ(sums.within(centre, 5.0).count, scan(lines, centre, 5.0).count);
    EXPECT_EQ(sums.within(q, 0.0).count, scan(lines, q, 0.0).count);
}

// Local coordinates, and a mine-grid location where the sums must not lose
// the metres; with the tree and with the scan of small networks.
INSTANTIATE_TEST_SUITE_P(Locations, BallSumsTest,
                         ::testing::Combine(::testing::Values(Vec3(0.0, 0.0, 0.0), Vec3(520000.0, 6700000.0, 1000.0)),
                                            ::testing::Values(400, 100)));

TEST(BallSums, NoPointsAndNegativeRadiiFindNothing)
{
    const BallSums empty(std::vector<WorkingPolyline>{});
    EXPECT_EQ(empty.within(Vec3::Zero(), 10.0).count, 0);
    const auto lines = random_curves(5, Vec3::Zero());
    const BallSums sums(lines);
    EXPECT_EQ(sums.within(Vec3::Zero(), -1.0).count, 0);
    EXPECT_EQ(sums.within(Vec3::Constant(1e6), 10.0).count, 0);
}

TEST(BallMeans, RemembersWhatItWasAsked)
{
    const auto lines = random_curves(9, Vec3::Zero());
    const BallSums sums(lines);
    BallMeans means;
    const Vec3 fallback(1.0, 2.0, 3.0);
    const Vec3 first = means.mean_within(sums, Vec3(5.0, 0.0, 0.0), 25.0, fallback);
    const BallSum direct = sums.within(Vec3(5.0, 0.0, 0.0), 25.0);
    ASSERT_GT(direct.count, 0);
    EXPECT_EQ(first, Vec3(direct.sum / static_cast<double>(direct.count)));
    EXPECT_EQ(means.mean_within(sums, Vec3(5.0, 0.0, 0.0), 25.0, fallback), first);
    EXPECT_EQ(means.mean_within(sums, Vec3::Constant(1e6), 1.0, fallback), fallback);
}

}  // namespace
}  // namespace contour::normals
