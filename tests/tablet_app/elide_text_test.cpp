#include "elide_text.hpp"

#include <gtest/gtest.h>

namespace contour::tablet {
namespace {

// Ten pixels a byte, as a monospaced font would measure ASCII.
float ten_a_byte(std::string_view s) { return 10.0f * static_cast<float>(s.size()); }

TEST(ElideText, TextThatFitsIsKept)
{
    EXPECT_EQ(elide_middle("model version 1 saved", 210.0f, ten_a_byte), "model version 1 saved");
}

TEST(ElideText, ALongLineKeepsItsStartAndItsEnd)
{
    const std::string line = "wrote the normals to /work/main/build/tests/tmp/normals_restored.csv";
    const std::string shown = elide_middle(line, 300.0f, ten_a_byte);
    EXPECT_LE(ten_a_byte(shown), 300.0f);
    EXPECT_EQ(shown.size(), 29u);  // 13 + "..." + 13: the most that fits in 30 bytes, equal from each end
    EXPECT_EQ(shown.substr(0, 13), line.substr(0, 13));
    EXPECT_EQ(shown.substr(16), line.substr(line.size() - 13));
    EXPECT_EQ(shown.substr(13, 3), "...");
}

TEST(ElideText, NoRoomLeavesTheEllipsisAlone)
{
    EXPECT_EQ(elide_middle("abcdefgh", 35.0f, ten_a_byte), "...");
    EXPECT_EQ(elide_middle("abcdefgh", 0.0f, ten_a_byte), "...");
}

TEST(ElideText, AMultiByteCharacterIsNeverSplit)
{
    // "é" is two bytes; each cut must land between characters.
    const std::string line = "ééééééééééééééééééééé";
    for (float width = 30.0f; width < 420.0f; width += 10.0f) {
        const std::string shown = elide_middle(line, width, ten_a_byte);
        ASSERT_EQ(shown.size() % 2, 1u) << width;  // "..." plus whole two-byte characters
        EXPECT_LE(ten_a_byte(shown), width);
    }
}

}  // namespace
}  // namespace contour::tablet
