#include "id_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace contour::model_detail {
namespace {

TEST(IdTable, FindsTheIndexOfEveryIdAndNothingElse)
{
    // Ids as a model holds them: runs of consecutive ones with gaps where constraints were replaced.
    std::vector<uint64_t> ids;
    std::mt19937_64 rng(7);
    uint64_t next = 1;
    for (int run = 0; run < 300; ++run) {
        const uint64_t length = 1 + rng() % 40;
        for (uint64_t i = 0; i < length; ++i) ids.push_back(next++);
        next += rng() % 25;
    }
    std::shuffle(ids.begin(), ids.end(), rng);
    const IdTable table(ids);
    for (size_t i = 0; i < ids.size(); ++i) ASSERT_EQ(table.find(ids[i]), static_cast<int64_t>(i));
    std::vector<uint64_t> sorted(ids);
    std::sort(sorted.begin(), sorted.end());
    for (uint64_t id = 0; id < next + 100; ++id) {
        if (!std::binary_search(sorted.begin(), sorted.end(), id)) {
            ASSERT_EQ(table.find(id), -1) << id;
        }
    }
    EXPECT_EQ(table.find(UINT64_MAX), -1);
}

TEST(IdTable, AnEmptyTableFindsNothing)
{
    EXPECT_EQ(IdTable().find(1), -1);
    EXPECT_EQ(IdTable(std::vector<uint64_t>{}).find(0), -1);
}

}  // namespace
}  // namespace contour::model_detail
