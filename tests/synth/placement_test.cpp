#include "contour/synth/body.hpp"

#include <gtest/gtest.h>

namespace contour::synth {
namespace {

TEST(Placement, RotationIsProperAndOrthonormal)
{
    for (const double dip : {0.0, 40.0, 75.0, 90.0}) {
        const Eigen::Matrix3d rotation = placement_rotation({.strike_azimuth_deg = 30.0, .dip_deg = dip});
        EXPECT_TRUE((rotation.transpose() * rotation).isIdentity(1e-14)) << "dip " << dip;
        EXPECT_NEAR(rotation.determinant(), 1.0, 1e-14) << "dip " << dip;
    }
}

TEST(Placement, StrikeIsClockwiseFromNorthAndDipTiltsTheNormal)
{
    // Azimuth 0: strike due north. Azimuth 90: due east.
    EXPECT_TRUE(placement_rotation({.strike_azimuth_deg = 0.0, .dip_deg = 0.0}).col(0).isApprox(Vec3::UnitY()));
    EXPECT_TRUE(placement_rotation({.strike_azimuth_deg = 90.0, .dip_deg = 0.0}).col(0).isApprox(Vec3::UnitX()));
    // Flat: the body's normal is up. Vertical: the normal is horizontal, towards the dip direction.
    const Eigen::Matrix3d flat = placement_rotation({.strike_azimuth_deg = 0.0, .dip_deg = 0.0});
    EXPECT_TRUE(flat.col(2).isApprox(Vec3::UnitZ()));
    const Eigen::Matrix3d steep = placement_rotation({.strike_azimuth_deg = 0.0, .dip_deg = 90.0});
    EXPECT_TRUE(steep.col(2).isApprox(Vec3::UnitX()));  // strike north, dips east
    // Dip 60 to the east: down the dip (-y local) descends at 60 degrees towards the east.
    const Vec3 down_dip = -placement_rotation({.strike_azimuth_deg = 0.0, .dip_deg = 60.0}).col(1);
    EXPECT_NEAR(std::atan2(-down_dip.z(), down_dip.x()) * 180.0 / 3.14159265358979323846, 60.0, 1e-12);
}

TEST(Placement, LargeGridCoordinatesRoundTripToTheNanometre)
{
    const Placement placement;  // E 520 000, N 6 700 000, RL 1 000
    ASSERT_GT(placement.origin.y(), 6e6);
    for (const Vec3& local :
         {Vec3(37.123456789, -12.987654321, 3.25), Vec3(-74.9999, 24.5, -11.875), Vec3(0.000123, 1e-7, -2e-6)}) {
        const Vec3 grid = to_grid(placement, local);
        EXPECT_LT((to_local(placement, grid) - local).norm(), 1e-9);
        EXPECT_LT((grid - placement.origin - placement_rotation(placement) * local).norm(), 1e-9);
    }
}

}  // namespace
}  // namespace contour::synth
