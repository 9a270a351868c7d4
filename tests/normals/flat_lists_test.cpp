// FlatLists: many short lists in one array, as the estimator keeps its
// per-piece controls, relations, signs and normals.
#include "normals/flat_lists.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using contour::normals::FlatLists;

std::vector<int> contents(const FlatLists<int>& lists, size_t i)
{
    const auto span = lists[i];
    return {span.begin(), span.end()};
}

TEST(FlatLists, ListsStartEmptyAndHoldWhatIsAssigned)
{
    FlatLists<int> lists;
    lists.reset(3, 8);
    for (size_t i = 0; i < 3; ++i) EXPECT_EQ(lists.size(i), 0u);
    lists.assign(1, std::vector<int>{4, 5, 6});
    lists.assign(0, std::vector<int>{1});
    EXPECT_EQ(contents(lists, 0), (std::vector<int>{1}));
    EXPECT_EQ(contents(lists, 1), (std::vector<int>{4, 5, 6}));
    EXPECT_TRUE(contents(lists, 2).empty());
}

TEST(FlatLists, AListThatOutgrowsItsSlotKeepsItsElementsAndLeavesTheOthersAlone)
{
    FlatLists<int> lists;
    lists.reset(2);
    lists.assign(0, std::vector<int>{1, 2});
    lists.assign(1, std::vector<int>{7});
    auto grown = lists.resize(0, 4);
    grown[2] = 3;
    grown[3] = 4;
    EXPECT_EQ(contents(lists, 0), (std::vector<int>{1, 2, 3, 4}));
    EXPECT_EQ(contents(lists, 1), (std::vector<int>{7}));
    lists.resize(0, 1);  // shrinking keeps the slot and the first elements
    EXPECT_EQ(contents(lists, 0), (std::vector<int>{1}));
    lists.clear(1);
    EXPECT_TRUE(contents(lists, 1).empty());
}

TEST(FlatLists, CompactingKeepsEveryListAsItWas)
{
    FlatLists<int> lists;
    lists.reset(50);
    for (size_t i = 0; i < 50; ++i) lists.assign(i, std::vector<int>{static_cast<int>(i)});
    // Every list moves at least once: the first slots become garbage.
    for (size_t round = 2; round < 6; ++round)
        for (size_t i = 0; i < 50; ++i) {
            auto span = lists.resize(i, round);
            span[round - 1] = static_cast<int>(round * 100 + i);
        }
    std::vector<std::vector<int>> before;
    for (size_t i = 0; i < 50; ++i) before.push_back(contents(lists, i));
    lists.compact();
    for (size_t i = 0; i < 50; ++i) EXPECT_EQ(contents(lists, i), before[i]) << "list " << i;
    lists.assign(3, std::vector<int>{9, 9, 9, 9, 9, 9});  // and they still grow after it
    EXPECT_EQ(contents(lists, 3), (std::vector<int>(6, 9)));
    EXPECT_EQ(contents(lists, 4), before[4]);
}

}  // namespace
