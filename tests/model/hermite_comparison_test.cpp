// Hermite against off-surface constraints (issue 4) on tools/synth's bodies sampled
// like a mine (levels 12 m, cross-cuts 15 m, a longitudinal section and a raise;
// 5 cm tracing noise): the same on-surface points, true or estimated normals,
// compared at equal points (Hermite 4N + 4 unknowns, off-surface 3N + 4) and at
// equal unknowns (off-surface on 4/3 as many points). hermite_study.hpp measures;
// docs/HERMITE.md has the table (HermiteStudy, run by hand, prints it).
#include "hermite_study.hpp"

#include "contour/normals/network_bounds.hpp"
#include "contour/normals/normal_estimator.hpp"
#include "contour/synth/bodies.hpp"
#include "contour/synth/mine_sections.hpp"
#include "contour/synth/noise.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace contour {
namespace {

using namespace hermite_study;

struct Row {
    const char* method;
    size_t points = 0;
    Fitted fit;
    Quality quality;
};

class SynthBodyComparison : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override
    {
        for (auto& body : synth::standard_bodies())
            if (std::string(GetParam()) == body->name()) body_ = std::move(body);
        ASSERT_NE(body_, nullptr);
        const synth::MineSectionOptions layout;
        Result<std::vector<synth::SampledPolyline>> sampled = synth::mine_sections_of(*body_, layout);
        ASSERT_TRUE(sampled.ok()) << sampled.status().to_string();
        ASSERT_TRUE(synth::add_digitisation_noise(*sampled, 0.05, 7).ok());
        for (const auto& s : *sampled) {
            lines_.push_back(s.line);
            true_normals_.push_back(s.true_normals);
        }
        truth_.body = body_.get();
        truth_.diagonal = polyline_diagonal(lines_);
        truth_.to_frame = drive_frame(layout.strike_azimuth_deg);
        std::vector<Vec3> all;
        for (const Polyline3& line : lines_)
            for (const Vec3& p : line.points) {
                truth_.covered.extend(truth_.to_frame * p);
                all.push_back(p);
            }
        truth_.region = LocalFrame(all).padded;
        MarchingCubesOptions fine;
        fine.cell_size = truth_.diagonal / 300.0;
        fine.region = body_->bounds();
        fine.lipschitz = 1.5;  // the bodies' value() is close to a signed distance
        Result<Mesh> mesh = marching_cubes(*body_, fine);
        ASSERT_TRUE(mesh.ok()) << mesh.status().to_string();
        truth_.mesh = std::move(mesh).value();
    }

    std::vector<std::vector<Vec3>> estimated_normals() const
    {
        Result<NormalResult> normals = estimate_normals(lines_, {}, with_default_scales({}, truth_.diagonal));
        EXPECT_TRUE(normals.ok()) << normals.status().to_string();
        return normals.ok() ? normals->vertex_normals : true_normals_;
    }

    // About `points` on-surface points for Hermite; the off-surface method on the same points,
    // then on the spacing that gives it as many unknowns (3 N' = 4 N, to a few points).
    // With the same points unless same_points is false (then only Hermite and the off-surface method
    // at equal unknowns).
    std::vector<Row> compare(const std::vector<std::vector<Vec3>>& normals, size_t points, bool same_points = true) const
    {
        const OrientedPoints data = sample(normals, points);
        const OrientedPoints denser = sample(normals, 4 * data.size() / 3);
        const double eps = truth_.diagonal / 600.0;  // the model's offset_fraction
        std::vector<Row> rows;
        rows.push_back({"hermite", data.size(), fit_hermite(data), {}});
        if (same_points) rows.push_back({"off-surface, same points", data.size(), fit_off_surface(data, eps), {}});
        rows.push_back({"off-surface, same unknowns", denser.size(), fit_off_surface(denser, eps), {}});
        for (Row& row : rows) {
            EXPECT_TRUE(row.fit.status.ok()) << row.method << ": " << row.fit.status.to_string();
            if (row.fit.field) row.quality = measure(*row.fit.field, truth_);
            EXPECT_TRUE(row.quality.ok) << row.method;
        }
        return rows;
    }

    // The off-surface method on the points of compare(normals, points) with other eps: is the
    // model's eps (1/600 of the diagonal) what holds it back?
    std::vector<Row> eps_sweep(const std::vector<std::vector<Vec3>>& normals, size_t points) const
    {
        const OrientedPoints data = sample(normals, points);
        std::vector<Row> rows;
        const std::pair<const char*, double> variants[] = {{"off-surface, eps 1/150", 150},
                                                            {"off-surface, eps 1/300", 300},
                                                            {"off-surface, eps 1/1200", 1200},
                                                            {"off-surface, eps 1/2400", 2400}};
        for (const auto& [name, divisor] : variants) {
            rows.push_back({name, data.size(), fit_off_surface(data, truth_.diagonal / divisor), {}});
            Row& row = rows.back();
            EXPECT_TRUE(row.fit.status.ok()) << row.method << ": " << row.fit.status.to_string();
            if (row.fit.field) row.quality = measure(*row.fit.field, truth_);
        }
        return rows;
    }

    // Resamples at a spacing tuned until about `target` points come out.
    OrientedPoints sample(const std::vector<std::vector<Vec3>>& normals, size_t target) const
    {
        double length = 0;
        for (const Polyline3& line : lines_)
            for (size_t i = 1; i < line.points.size(); ++i) length += (line.points[i] - line.points[i - 1]).norm();
        double spacing = length / static_cast<double>(target);
        OrientedPoints best = resample(lines_, normals, spacing);
        for (int i = 0; i < 6 && best.size() != target; ++i) {
            spacing *= std::sqrt(static_cast<double>(best.size()) / static_cast<double>(target));
            best = resample(lines_, normals, spacing);
        }
        return best;
    }

    void print(const std::vector<Row>& rows, const char* normals) const
    {
        for (const Row& r : rows)
            std::printf("%-18s %-9s %-27s N %4zu unknowns %4zu  RMS %.3f %%  Hausdorff %.3f %%  wrong sign %.4f / %.4f"
                        "  rcond %.1e  fit %.2f s\n",
                        GetParam(), normals, r.method, r.points, r.fit.unknowns, r.quality.rms_percent,
                        r.quality.hausdorff_percent, r.quality.wrong_sign_inside, r.quality.wrong_sign_beyond,
                        r.fit.rcond, r.fit.seconds);
    }

    std::unique_ptr<synth::Body> body_;
    std::vector<Polyline3> lines_;
    std::vector<std::vector<Vec3>> true_normals_;
    Truth truth_;
};

// The study: every body, true and estimated normals, two sizes. Run by hand:
//   hermite_tests --gtest_also_run_disabled_tests --gtest_filter='*HermiteStudy*'
class HermiteStudy : public SynthBodyComparison {};

TEST_P(HermiteStudy, DISABLED_PrintsTheComparison)
{
    for (size_t points : {500, 1000}) {
        print(compare(true_normals_, points), "true");
        print(compare(estimated_normals(), points), "estimated");
    }
    print(eps_sweep(true_normals_, 500), "true");
}

// What the study found, checked on the two lenses (about 500 points, 2 000 unknowns each way):
// on true normals Hermite comes much closer to the true surface than the off-surface method at
// equal unknowns (Hausdorff 0.25 against 0.73 % on the ellipsoidal lens, 0.22 against 1.26 % on
// the bent lens); on estimated normals that advantage is gone (1.30 against 0.97 %, 1.36 against
// 1.43 %): Hermite imposes the normal's direction, the off-surface points only its side.
class HermiteVersusOffSurface : public SynthBodyComparison {};

TEST_P(HermiteVersusOffSurface, HermiteIsCloserOnTrueNormalsOnlyAndBothMeetTheBar)
{
    const std::vector<Row> exact = compare(true_normals_, 500, false);
    print(exact, "true");
    const std::vector<Row> estimated = compare(estimated_normals(), 500, false);
    print(estimated, "estimated");
    for (const std::vector<Row>* rows : {&exact, &estimated})
        for (const Row& row : *rows) {
            // The bar, and no spurious sheet or hole where the data reach.
            EXPECT_LE(row.quality.rms_percent, 0.5) << row.method;
            EXPECT_LE(row.quality.hausdorff_percent, 2.0) << row.method;
            EXPECT_EQ(row.quality.wrong_sign_inside, 0.0) << row.method;
            const double unknowns = static_cast<double>(exact[0].fit.unknowns);
            EXPECT_NEAR(static_cast<double>(row.fit.unknowns), unknowns, 0.02 * unknowns) << row.method;
        }
    ASSERT_EQ(exact.size(), 2u);
    EXPECT_LE(exact[0].quality.hausdorff_percent, 0.6 * exact[1].quality.hausdorff_percent);
    EXPECT_LE(exact[0].quality.rms_percent, 0.6 * exact[1].quality.rms_percent);
    EXPECT_GE(estimated[0].quality.hausdorff_percent, 0.8 * estimated[1].quality.hausdorff_percent);
    // Hermite's system is the better conditioned: no pairs of points 2 eps apart.
    EXPECT_GT(exact[0].fit.rcond, 10 * exact[1].fit.rcond);
}

std::string body_name(const ::testing::TestParamInfo<const char*>& param)
{
    return param.param;
}

INSTANTIATE_TEST_SUITE_P(HermiteBodies, HermiteStudy,
                         ::testing::Values("ellipsoidal_lens", "folded_vein", "merged_lenses", "thin_steep_tabular",
                                           "bent_lens"),
                         body_name);
INSTANTIATE_TEST_SUITE_P(HermiteLenses, HermiteVersusOffSurface, ::testing::Values("ellipsoidal_lens", "bent_lens"), body_name);

}  // namespace
}  // namespace contour
