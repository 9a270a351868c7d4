#include "partition_of_unity.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <thread>

namespace contour::model_detail {
namespace {

// Samples of a wavy sheet z = 0.1 sin(3x) cos(2y) with off-surface points at +-0.02.
struct Sheet {
    std::vector<Vec3> points;
    std::vector<double> values;
    std::vector<uint64_t> ids;
};

Sheet wavy_sheet(int n)
{
    Sheet sheet;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x = -1 + 2.0 * i / (n - 1), y = -1 + 2.0 * j / (n - 1);
            const Vec3 p(x, y, 0.1 * std::sin(3 * x) * std::cos(2 * y));
            const Vec3 normal =
                Vec3(-0.3 * std::cos(3 * x) * std::cos(2 * y), 0.2 * std::sin(3 * x) * std::sin(2 * y), 1).normalized();
            for (const double s : {0.0, 0.02, -0.02}) {
                sheet.points.push_back(p + s * normal);
                sheet.values.push_back(s);
                sheet.ids.push_back(sheet.ids.size() + 1);
            }
        }
    return sheet;
}

Eigen::AlignedBox3d domain()
{
    return Eigen::AlignedBox3d(Vec3(-1.2, -1.2, -0.5), Vec3(1.2, 1.2, 0.5));
}

PartitionOptions small_cells()
{
    PartitionOptions options;
    options.max_points = 120;
    options.min_points = 40;
    return options;
}

TEST(PartitionCells, CoverTheDomainAndHoldTheirSupportsConstraints)
{
    const Sheet sheet = wavy_sheet(30);
    const KdTree tree(sheet.points);
    auto partition = partition_cells(sheet.points, tree, domain(), 1.0, small_cells());
    ASSERT_TRUE(partition.ok()) << partition.status().to_string();
    const std::vector<PartitionCell>& cells = partition->leaves;
    EXPECT_GT(cells.size(), 20u);
    EXPECT_FALSE(partition->splits.empty());
    for (const PartitionCell& cell : cells) {
        EXPECT_GE(cell.members.size(), 40u);
        EXPECT_GE(cell.reach, cell.support);
        EXPECT_TRUE(std::is_sorted(cell.members.begin(), cell.members.end()));
        for (uint32_t i = 0; i < sheet.points.size(); ++i) {
            if ((sheet.points[i] - cell.centre).norm() <= cell.support) {
                ASSERT_TRUE(std::binary_search(cell.members.begin(), cell.members.end(), i));
            }
        }
    }
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    for (int q = 0; q < 2000; ++q) {
        const Vec3 p = domain().min() + domain().sizes().cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
        const bool covered = std::any_of(cells.begin(), cells.end(),
                                         [&](const PartitionCell& c) { return (p - c.centre).norm() < c.support; });
        ASSERT_TRUE(covered) << p.transpose();
    }
}

TEST(PartitionCells, AHistoryGivesTheSamePartitionForLessWork)
{
    const Sheet before = wavy_sheet(30);
    const KdTree before_tree(before.points);
    auto earlier = partition_cells(before.points, before_tree, domain(), 1.0, small_cells());
    ASSERT_TRUE(earlier.ok());

    // One sample moves: it disappears from where it was and appears where it is now.
    Sheet after = before;
    after.points[100] += Vec3(0.05, 0, 0.02);
    std::vector<int64_t> index_now(before.points.size());
    for (size_t i = 0; i < index_now.size(); ++i) index_now[i] = i == 100 ? -1 : static_cast<int64_t>(i);
    const KdTree changes(std::vector<Vec3>{before.points[100], after.points[100]});
    const PartitionHistory history{&*earlier, index_now, &changes};

    const KdTree tree(after.points);
    auto updated = partition_cells(after.points, tree, domain(), 1.0, small_cells(), &history);
    auto fresh = partition_cells(after.points, tree, domain(), 1.0, small_cells());
    ASSERT_TRUE(updated.ok() && fresh.ok());
    EXPECT_GT(updated->leaves_kept, 5 * (updated->leaves.size() - updated->leaves_kept));
    EXPECT_EQ(updated->splits, fresh->splits);
    ASSERT_EQ(updated->leaves.size(), fresh->leaves.size());
    for (size_t i = 0; i < fresh->leaves.size(); ++i) {
        EXPECT_EQ(updated->leaves[i].key, fresh->leaves[i].key);
        EXPECT_EQ(updated->leaves[i].support, fresh->leaves[i].support);
        EXPECT_EQ(updated->leaves[i].members, fresh->leaves[i].members);
    }
}

// The partition of `before` with `added` appended, computed from before's partition and afresh:
// they must be the same.
void expect_history_gives_the_fresh_partition(const std::vector<Vec3>& before, const std::vector<Vec3>& added)
{
    const KdTree before_tree(before);
    auto earlier = partition_cells(before, before_tree, domain(), 1.0, small_cells());
    ASSERT_TRUE(earlier.ok()) << earlier.status().to_string();
    std::vector<Vec3> after = before;
    after.insert(after.end(), added.begin(), added.end());
    std::vector<int64_t> index_now(before.size());
    for (size_t i = 0; i < index_now.size(); ++i) index_now[i] = static_cast<int64_t>(i);
    const KdTree changes(added);
    const PartitionHistory history{&*earlier, index_now, &changes};
    const KdTree tree(after);
    auto updated = partition_cells(after, tree, domain(), 1.0, small_cells(), &history);
    auto fresh = partition_cells(after, tree, domain(), 1.0, small_cells());
    ASSERT_TRUE(updated.ok() && fresh.ok());
    EXPECT_GT(updated->leaves_kept, 0u);
    EXPECT_EQ(updated->splits, fresh->splits);
    ASSERT_EQ(updated->leaves.size(), fresh->leaves.size());
    for (size_t i = 0; i < fresh->leaves.size(); ++i) {
        EXPECT_EQ(updated->leaves[i].key, fresh->leaves[i].key);
        EXPECT_EQ(updated->leaves[i].members, fresh->leaves[i].members) << "leaf " << i;
        EXPECT_EQ(updated->leaves[i].searched, fresh->leaves[i].searched) << "leaf " << i;
    }
}

// A level's loop: points in the plane z = 0, which leave the cells along it flat.
std::vector<Vec3> flat_section(int n)
{
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) points.emplace_back(-1 + 2.0 * i / (n - 1), -1 + 2.0 * j / (n - 1), 0);
    return points;
}

TEST(PartitionCells, FlatCellsTakeTheNearestPointsOffTheirPlane)
{
    // A second level above the first: the flat cells of each take their extras from the other.
    std::vector<Vec3> before = flat_section(16);
    for (Vec3 p : flat_section(16)) before.push_back(p + Vec3(0.03, 0.02, 0.4));
    const KdTree tree(before);
    auto partition = partition_cells(before, tree, domain(), 1.0, small_cells());
    ASSERT_TRUE(partition.ok());
    size_t flat_cells = 0;
    for (const PartitionCell& cell : partition->leaves) {
        std::vector<uint32_t> off_plane;  // members of the other level than the cell's nearest point
        std::vector<uint32_t> near = cell.members;
        std::sort(near.begin(), near.end(), [&](uint32_t a, uint32_t b) {
            return (before[a] - cell.centre).squaredNorm() < (before[b] - cell.centre).squaredNorm();
        });
        const double own_z = before[near.front()].z();
        for (uint32_t m : cell.members)
            if (before[m].z() != own_z) off_plane.push_back(m);
        if (off_plane.empty() || off_plane.size() == cell.members.size()) continue;
        // The extras are the nearest of the other level: none of it nearer is left out.
        double farthest_extra = 0;
        for (uint32_t m : off_plane) farthest_extra = std::max(farthest_extra, (before[m] - cell.centre).norm());
        for (uint32_t i = 0; i < before.size(); ++i) {
            if (before[i].z() == own_z || (before[i] - cell.centre).norm() >= farthest_extra) continue;
            EXPECT_TRUE(std::binary_search(cell.members.begin(), cell.members.end(), i));
        }
        ++flat_cells;
    }
    EXPECT_GT(flat_cells, 4u);

    // A point beyond every member of the flat cells changes none of them; one on the other level
    // near a cell displaces its farthest extra.
    expect_history_gives_the_fresh_partition(before, {Vec3(1.15, 1.15, -0.45)});
    expect_history_gives_the_fresh_partition(before, {Vec3(-0.5, 0.1, 0.4), Vec3(0.2, -0.3, 0.4)});
}

TEST(PartitionCells, WhereFewPointsLieOffThePlaneEveryOneCounts)
{
    // One level and only three points off it, fewer than a flat cell asks for: each cell takes all
    // of them, so one more anywhere is a member too, however far (here beyond the domain).
    std::vector<Vec3> before = flat_section(16);
    for (const Vec3& p : {Vec3(-0.9, -0.9, 0.3), Vec3(0.9, -0.9, 0.3), Vec3(0, 0.9, 0.3)}) before.push_back(p);
    expect_history_gives_the_fresh_partition(before, {Vec3(1.15, 1.15, -0.48)});
    expect_history_gives_the_fresh_partition(before, {Vec3(4, 4, 0.3)});
}

TEST(PartitionCells, AllConstraintsInOnePlaneAreRefused)
{
    Sheet flat = wavy_sheet(10);
    for (Vec3& p : flat.points) p.z() = 0;
    const KdTree tree(flat.points);
    auto partition = partition_cells(flat.points, tree, domain(), 1.0, small_cells());
    EXPECT_EQ(partition.status().code(), Errc::numerical);
}

TEST(PartitionOfUnity, InterpolatesAndBlendsSmoothly)
{
    const Sheet sheet = wavy_sheet(30);
    SolveOptions options;
    options.partition = small_cells();
    auto pu =
        PartitionOfUnity::fit(sheet.points, sheet.values, sheet.ids, domain(), 1.0, options, nullptr, nullptr, nullptr);
    ASSERT_TRUE(pu.ok()) << pu.status().to_string();
    for (size_t i = 0; i < sheet.points.size(); ++i) EXPECT_NEAR(pu->value(sheet.points[i]), sheet.values[i], 1e-9);

    // Between the samples the field follows the sheet: its zero lies near the true height.
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    std::vector<Vec3> probes;
    for (int q = 0; q < 500; ++q) {
        const double x = u(rng), y = u(rng);
        probes.emplace_back(x, y, 0.1 * std::sin(3 * x) * std::cos(2 * y));
    }
    std::vector<double> f(probes.size());
    pu->values(probes, f);
    for (size_t i = 0; i < probes.size(); ++i) {
        EXPECT_NEAR(f[i], 0, 2e-3) << probes[i].transpose();
        EXPECT_NEAR(f[i], pu->value(probes[i]), 1e-12);
    }
}

TEST(PartitionOfUnity, TheThreadCountChangesNothing)
{
    const Sheet sheet = wavy_sheet(30);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.1, 1.1);
    std::vector<Vec3> probes;
    for (int q = 0; q < 3000; ++q) probes.emplace_back(u(rng), u(rng), 0.3 * u(rng));
    std::vector<double> reference;
    for (unsigned threads : {1u, 2u, 5u}) {
        SolveOptions options;
        options.partition = small_cells();
        options.threads = threads;
        auto pu = PartitionOfUnity::fit(sheet.points, sheet.values, sheet.ids, domain(), 1.0, options, nullptr, nullptr,
                                        nullptr);
        ASSERT_TRUE(pu.ok()) << pu.status().to_string();
        ASSERT_GT(pu->leaves().size(), 8u);
        std::vector<double> f(probes.size());
        pu->values(probes, f);
        if (reference.empty()) reference = f;
        for (size_t i = 0; i < f.size(); ++i) ASSERT_EQ(f[i], reference[i]) << threads << " threads, probe " << i;
    }
}

TEST(PartitionOfUnity, ProgressComesFromTheCallingThreadAndCanCancel)
{
    const Sheet sheet = wavy_sheet(30);
    SolveOptions options;
    options.partition = small_cells();
    options.threads = 3;
    const std::thread::id caller = std::this_thread::get_id();
    int calls = 0;
    bool elsewhere = false;
    double last = 0;
    const ProgressFn cancel_midway = [&](double fraction) {
        elsewhere |= std::this_thread::get_id() != caller;
        last = fraction;
        return ++calls < 3;
    };
    auto pu = PartitionOfUnity::fit(sheet.points, sheet.values, sheet.ids, domain(), 1.0, options, nullptr,
                                    &cancel_midway, nullptr);
    ASSERT_FALSE(pu.ok());
    EXPECT_EQ(pu.status().code(), Errc::cancelled);
    EXPECT_EQ(calls, 3);
    EXPECT_FALSE(elsewhere);
    EXPECT_GT(last, 0.0);
    EXPECT_LT(last, 1.0);
}

TEST(PartitionOfUnity, ReusesUnchangedCellsExactly)
{
    Sheet sheet = wavy_sheet(30);
    SolveOptions options;
    options.partition = small_cells();
    // Without kept factors the changed cells are solved afresh too, so every value is the rebuild's
    // bit for bit (BordersChangedCellsLikeARebuild covers the bordered ones).
    options.partition.factor_budget = 0;
    auto first =
        PartitionOfUnity::fit(sheet.points, sheet.values, sheet.ids, domain(), 1.0, options, nullptr, nullptr, nullptr);
    ASSERT_TRUE(first.ok());
    // Move one corner sample: only the cells that see it are solved again.
    sheet.points[0].z() += 0.01;
    sheet.ids[0] = 100000;
    PartitionOfUnity::FitStats stats;
    auto second =
        PartitionOfUnity::fit(sheet.points, sheet.values, sheet.ids, domain(), 1.0, options, &*first, nullptr, &stats);
    auto fresh =
        PartitionOfUnity::fit(sheet.points, sheet.values, sheet.ids, domain(), 1.0, options, nullptr, nullptr, nullptr);
    ASSERT_TRUE(second.ok() && fresh.ok());
    EXPECT_GT(stats.reused, 5 * stats.solved);
    EXPECT_GT(stats.solved, 0u);
    for (const Vec3& p : sheet.points) EXPECT_EQ(second->value(p), fresh->value(p));
}

// Adds a second sheet above the first, the way a new section arrives: the cells it reaches gain
// constraints and border their kept factors instead of solving again, and agree with a fresh fit.
TEST(PartitionOfUnity, BordersChangedCellsLikeARebuild)
{
    const Sheet first = wavy_sheet(30);
    Sheet both = first;
    for (size_t i = 0; i < first.points.size(); i += 2) {
        both.points.push_back(first.points[i] + Vec3(0, 0, 0.25));
        both.values.push_back(first.values[i]);
        both.ids.push_back(1000000 + i);
    }
    SolveOptions options;
    options.partition = small_cells();
    auto before =
        PartitionOfUnity::fit(first.points, first.values, first.ids, domain(), 1.0, options, nullptr, nullptr, nullptr);
    ASSERT_TRUE(before.ok()) << before.status().to_string();
    PartitionOfUnity::FitStats stats;
    auto updated =
        PartitionOfUnity::fit(both.points, both.values, both.ids, domain(), 1.0, options, &*before, nullptr, &stats);
    auto fresh =
        PartitionOfUnity::fit(both.points, both.values, both.ids, domain(), 1.0, options, nullptr, nullptr, nullptr);
    ASSERT_TRUE(updated.ok() && fresh.ok()) << updated.status().to_string();
    EXPECT_GT(stats.bordered, 0u);
    EXPECT_LE(stats.bordered, stats.solved);
    EXPECT_GT(stats.factor_bytes, 0u);

    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.1, 1.1);
    double worst = 0, scale = 0;
    for (int q = 0; q < 3000; ++q) {
        const Vec3 p(u(rng), u(rng), 0.2 * u(rng) + 0.1);
        const double f = fresh->value(p);
        worst = std::max(worst, std::abs(updated->value(p) - f));
        scale = std::max(scale, std::abs(f));
    }
    EXPECT_LT(worst, 1e-9 * scale);
    // The update's constraints hold as tightly as the rebuild's.
    for (size_t i = 0; i < both.points.size(); ++i) ASSERT_NEAR(updated->value(both.points[i]), both.values[i], 1e-8);
}

// A budget keeps the factors of the largest leaves only, and none when it is zero.
TEST(PartitionOfUnity, KeptFactorsStayWithinTheirBudget)
{
    const Sheet sheet = wavy_sheet(30);
    SolveOptions options;
    options.partition = small_cells();
    PartitionOfUnity::FitStats all;
    auto unlimited =
        PartitionOfUnity::fit(sheet.points, sheet.values, sheet.ids, domain(), 1.0, options, nullptr, nullptr, &all);
    ASSERT_TRUE(unlimited.ok());
    size_t with_factor = 0;
    for (const auto& leaf : unlimited->leaves()) with_factor += leaf.factor ? 1 : 0;
    EXPECT_EQ(with_factor, unlimited->leaves().size());

    options.partition.factor_budget = all.factor_bytes / 3;
    PartitionOfUnity::FitStats third;
    auto limited =
        PartitionOfUnity::fit(sheet.points, sheet.values, sheet.ids, domain(), 1.0, options, nullptr, nullptr, &third);
    ASSERT_TRUE(limited.ok());
    EXPECT_GT(third.factor_bytes, 0u);
    EXPECT_LE(third.factor_bytes, options.partition.factor_budget);
    // The largest leaves come first: the largest of all keeps its factor, and some leaf has none.
    const auto& leaves = limited->leaves();
    const auto largest = std::max_element(leaves.begin(), leaves.end(), [](const auto& a, const auto& b) {
        return a.member_count < b.member_count;
    });
    EXPECT_TRUE(largest->factor != nullptr);
    EXPECT_TRUE(std::any_of(leaves.begin(), leaves.end(), [](const auto& leaf) { return leaf.factor == nullptr; }));

    options.partition.factor_budget = 0;
    PartitionOfUnity::FitStats none;
    ASSERT_TRUE(
        PartitionOfUnity::fit(sheet.points, sheet.values, sheet.ids, domain(), 1.0, options, nullptr, nullptr, &none)
            .ok());
    EXPECT_EQ(none.factor_bytes, 0u);
}

}  // namespace
}  // namespace contour::model_detail
