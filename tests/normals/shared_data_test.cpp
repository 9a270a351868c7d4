// The normals on real cross-section data made by others (../shared/data):
// curve networks whose true outside is known. Skips when the folder is absent.
#include "contour/normals/normal_estimator.hpp"
#include "contour/testdata/claudius.hpp"
#include "contour/testdata/csl.hpp"
#include "contour/testdata/multitopo.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>

namespace contour {
namespace {

// Fraction of segment length whose normal points to the true outside.
double outward_fraction(const testdata::ReferenceSet& set, const NormalResult& result)
{
    double good = 0.0;
    double total = 0.0;
    for (size_t l = 0; l < set.polylines.size(); ++l) {
        const Polyline3& line = set.polylines[l];
        for (size_t j = 0; j < line.segment_count(); ++j) {
            const double length = (line.points[(j + 1) % line.points.size()] - line.points[j]).norm();
            total += length;
            if (result.segment_normals[l][j].dot(set.outward_in_plane[l][j]) > 0.0) good += length;
        }
    }
    return total > 0.0 ? good / total : 0.0;
}

struct Case {
    const char* file;
    double minimum;         // without pins: measured with this library, the floor a change must not go below
    double pinned_minimum;  // after at most three suggested pins
};

// A .csl (OReX) or .contour (Multitopo) file of ../shared/data.
Result<testdata::ReferenceSet> load_reference(const std::string& file)
{
    const std::string path = (testing::shared_data_dir() / file).string();
    const bool csl = path.size() > 4 && path.substr(path.size() - 4) == ".csl";
    return csl ? testdata::load_csl(path) : testdata::load_multitopo(path);
}

// Test names and failure messages show the file, not the struct's bytes.
void PrintTo(const Case& c, std::ostream* out) { *out << c.file; }

class SharedCurveNetworks : public ::testing::TestWithParam<Case> {};

TEST_P(SharedCurveNetworks, MostOfTheNetworkPointsOutWithoutPins)
{
    if (testing::shared_data_dir().empty()) GTEST_SKIP() << "../shared/data is absent";
    Result<testdata::ReferenceSet> set = load_reference(GetParam().file);
    ASSERT_TRUE(set.ok()) << set.status().to_string();
    Result<NormalResult> result = estimate_normals(set->polylines, {});
    ASSERT_TRUE(result.ok()) << result.status().to_string();
    const double fraction = outward_fraction(*set, *result);
    std::printf("%s: %zu polylines, %d nodes, %d components: %.4f of the length outward\n", GetParam().file,
                set->polylines.size(), result->stats.nodes, result->stats.components, fraction);
    EXPECT_GE(fraction, GetParam().minimum);
}

// The geologist's loop: take the top suggestion, confirm it or pin its
// opposite (the geologist knows which side is ore), at most three times.
TEST_P(SharedCurveNetworks, ThreeSuggestedPinsSettleTheRest)
{
    if (testing::shared_data_dir().empty()) GTEST_SKIP() << "../shared/data is absent";
    Result<testdata::ReferenceSet> set = load_reference(GetParam().file);
    ASSERT_TRUE(set.ok()) << set.status().to_string();
    Result<NormalEstimator> estimator = NormalEstimator::create(set->polylines);
    ASSERT_TRUE(estimator.ok()) << estimator.status().to_string();
    int pins = 0;
    for (; pins < 3 && outward_fraction(*set, estimator->result()) < GetParam().pinned_minimum; ++pins) {
        const auto& suggestions = estimator->result().suggestions;
        ASSERT_FALSE(suggestions.empty()) << "doubtful orientation but nothing suggested";
        const PinSuggestion s = suggestions.front();
        const Vec3& truth = set->outward_in_plane[static_cast<size_t>(s.polyline_id)][static_cast<size_t>(s.segment)];
        const Vec3 normal = s.current_normal.dot(truth) >= 0.0 ? s.current_normal : Vec3(-s.current_normal);
        ASSERT_TRUE(estimator->pin({s.polyline_id, s.segment, normal}).ok());
    }
    const double fraction = outward_fraction(*set, estimator->result());
    std::printf("%s: %.4f of the length outward after %d suggested pins\n", GetParam().file, fraction, pins);
    EXPECT_GE(fraction, GetParam().pinned_minimum);
}

INSTANTIATE_TEST_SUITE_P(Files, SharedCurveNetworks,
                         ::testing::Values(Case{"multitopo/liver.contour", 0.99, 0.99}, Case{"multitopo/mousebrain.contour", 0.99, 0.99},
                                           Case{"multitopo/mug.contour", 0.99, 0.99}, Case{"multitopo/ringc.contour", 0.6, 0.99},
                                           Case{"orex/Horsers.csl", 0.99, 0.99}, Case{"orex/Heart-25-even-better.csl", 0.99, 0.99},
                                           Case{"orex/Armadillo-23-better.csl", 0.985, 0.985}, Case{"orex/ParallelEight.csl", 0.99, 0.99}),
                         [](const ::testing::TestParamInfo<Case>& param) {
                             std::string name = param.param.file;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

}  // namespace
}  // namespace contour
