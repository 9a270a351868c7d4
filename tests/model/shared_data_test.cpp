// The model on other people's real cross-section data (../shared/data/orex): closed loops on
// planes of many orientations, whose outside the files tell. Skipped when the data is absent.
#include "contour/model/rbf_model.hpp"
#include "contour/testdata/csl.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace contour {
namespace {

// Per-vertex outward normals: the mean of the in-plane outward directions of the two segments
// that meet there (exact for these planar loops, up to the corner).
std::vector<OrientedPolyline> oriented(const testdata::ReferenceSet& set)
{
    std::vector<OrientedPolyline> lines;
    for (size_t p = 0; p < set.polylines.size(); ++p) {
        const Polyline3& line = set.polylines[p];
        const auto& outward = set.outward_in_plane[p];
        OrientedPolyline o{line, {}};
        const size_t n = line.points.size();
        for (size_t v = 0; v < n; ++v) {
            const size_t before = v == 0 ? (line.closed ? n - 1 : 0) : v - 1;
            const size_t after = std::min(v, outward.size() - 1);
            o.normals.push_back((outward[before] + outward[after]).normalized());
        }
        lines.push_back(std::move(o));
    }
    return lines;
}

// Probes two eps off every vertex, in its plane: beyond the off-surface constraints, so predictions.
template <class Visit>
void probe_loops(const std::vector<OrientedPolyline>& lines, double step, Visit&& visit)
{
    for (const OrientedPolyline& line : lines)
        for (size_t v = 0; v < line.line.points.size(); ++v)
            for (const double side : {-1.0, 1.0}) visit(line.line.points[v] + side * step * line.normals[v], side);
}

class OrexData : public ::testing::TestWithParam<const char*> {
protected:
    std::vector<OrientedPolyline> load()
    {
        const auto dir = testing::shared_data_dir();
        if (dir.empty()) return {};
        auto set = testdata::load_csl((dir / "orex" / GetParam()).string());
        EXPECT_TRUE(set.ok()) << set.status().to_string();
        return set.ok() ? oriented(*set) : std::vector<OrientedPolyline>{};
    }
};

TEST_P(OrexData, ThePartitionOfUnityAgreesWithTheDenseSolution)
{
    const auto lines = load();
    if (lines.empty()) GTEST_SKIP() << "../shared/data is absent";
    ModelOptions options;
    options.constraints.spacing_fraction = 1.0 / 25;  // a dense system of a few thousand
    options.solve.solver = RbfSolver::dense;
    auto dense = RbfModel::build(lines, options);
    ASSERT_TRUE(dense.ok()) << dense.status().to_string();
    options.solve.solver = RbfSolver::partition_of_unity;
    options.frame = dense->frame();
    auto pu = RbfModel::build(lines, options);
    ASSERT_TRUE(pu.ok()) << pu.status().to_string();

    const double eps = dense->frame().offset;
    double worst = 0, sum2 = 0;
    int count = 0;
    probe_loops(lines, 2 * eps, [&](const Vec3& p, double) {
        const double d = dense->value(p) - pu->value(p);
        worst = std::max(worst, std::abs(d));
        sum2 += d * d;
        ++count;
    });
    const double rms = std::sqrt(sum2 / count);
    RecordProperty("constraints", std::to_string(dense->stats().constraints));
    RecordProperty("max_difference_over_eps", std::to_string(worst / eps));
    RecordProperty("rms_difference_over_eps", std::to_string(rms / eps));
    // Measured: max 0.13 / 0.28 eps, RMS 0.01 / 0.02 eps (ParallelEight / Heart).
    EXPECT_LT(worst, 0.6 * eps);
    EXPECT_LT(rms, 0.1 * eps);
}

TEST_P(OrexData, LoopsSeparateInsideFromOutside)
{
    const auto lines = load();
    if (lines.empty()) GTEST_SKIP() << "../shared/data is absent";
    auto model = RbfModel::build(lines);  // default spacing: a partition of unity of some 10^4 constraints
    ASSERT_TRUE(model.ok()) << model.status().to_string();
    int count = 0, wrong = 0;
    probe_loops(lines, 2 * model->frame().offset, [&](const Vec3& p, double side) {
        ++count;
        wrong += (model->value(p) > 0) != (side > 0);
    });
    RecordProperty("constraints", std::to_string(model->stats().constraints));
    RecordProperty("wrong_side", std::to_string(wrong) + " of " + std::to_string(count));
    // Measured: 0 (ParallelEight), 41 of 9000 (Heart, whose chambers' walls come closer than 2 eps).
    EXPECT_LT(wrong, count / 100);
}

INSTANTIATE_TEST_SUITE_P(Files, OrexData, ::testing::Values("ParallelEight.csl", "Heart-25-even-better.csl"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                             return std::string(param.param).substr(0, std::string(param.param).find_first_of("-."));
                         });

}  // namespace
}  // namespace contour
