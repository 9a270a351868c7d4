// Short contacts meeting no other are set aside; long ones and connected ones stay.
#include "contour/demo/isolated_contacts.hpp"

#include <gtest/gtest.h>

#include "../core/test_support.hpp"

namespace contour {
namespace {

Polyline3 segment(int64_t id, const Vec3& a, const Vec3& b)
{
    Polyline3 line;
    line.id = id;
    line.points = {a, 0.5 * (a + b), b};
    return line;
}

TEST(IsolatedContacts, OnlyShortLinesThatMeetNoOtherGo)
{
    const Vec3 o(520000.0, 6700000.0, 1000.0);
    std::vector<Polyline3> contacts = {
        segment(1, o, o + Vec3(10, 0, 0)),                       // long
        segment(2, o + Vec3(10.5, 0, 0), o + Vec3(11.0, 0, 0)),  // short, 0.5 m from line 1's end
        segment(3, o + Vec3(0, 20, 0), o + Vec3(0, 20.6, 0)),    // short and alone
        segment(4, o + Vec3(0, 40, 0), o + Vec3(0, 45, 0)),      // long and alone
    };
    EXPECT_EQ(demo::remove_isolated_short_contacts(contacts), 1);
    ASSERT_EQ(contacts.size(), 3u);
    EXPECT_EQ(contacts[0].id, 1);
    EXPECT_EQ(contacts[1].id, 2);
    EXPECT_EQ(contacts[2].id, 4);
}

}  // namespace
}  // namespace contour
