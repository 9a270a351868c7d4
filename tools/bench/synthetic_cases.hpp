// The synthetic cases of the benchmark report (docs/BENCHMARKS.md): tools/synth's bodies sliced
// like a mine, at the size of the paper's Table 1 (63-123 pieces) and larger, with 5 cm of
// digitising noise. table1 and poisson_compare run the same cases, so their rows compare.
#pragma once

#include "contour/mesh.hpp"
#include "contour/polyline.hpp"
#include "contour/status.hpp"
#include "contour/synth/body.hpp"
#include "contour/synth/section.hpp"

#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace contour::bench {

struct SyntheticCase {
    std::string name;    // "paper_folded_vein"
    std::string layout;  // what a reader needs to know: "levels 18 m, cross-cuts 22 m"
    std::unique_ptr<synth::Body> body;
    std::vector<synth::SampledPolyline> sampled;  // with the true normal of every vertex
    std::vector<Polyline3> lines;                 // the same polylines, as the pipeline takes them
    double strike_azimuth_deg = 30.0;             // of the drives: the frame the data box is taken in
};

// Smallest first; the paper-size cases first of all.
std::vector<std::string> synthetic_case_names();

// Errors: not_found for an unknown name; whatever slicing the body reports.
Result<SyntheticCase> make_synthetic_case(const std::string& name);

// How far a model's mesh strays from the body's true surface, where the data reach: both
// surfaces clipped to the data's box in the drives' frame (along strike, across, RL), each
// measured against the whole of the other. Percent of the data's bounding-box diagonal.
struct TruthError {
    double rms_percent = 0;
    double hausdorff_percent = 0;
};

// Distances are sampled on both surfaces every 1/100 of the data's diagonal (the models' cell
// is 1/150): a model on wrong normals has parts far from any surface, whose samples search far,
// and this keeps a case to seconds. A maximum may read up to about that much low.
inline constexpr double distance_sampling_fraction = 1.0 / 100.0;

class TruthReference {
public:
    // Meshes the body at a cell of 1/200 of the data's diagonal, so that its own error is small.
    static Result<TruthReference> create(const SyntheticCase& c);

    Result<TruthError> error_of(const Mesh& model) const;
    double diagonal() const { return diagonal_; }

private:
    Mesh truth_;
    Mesh truth_part_;  // truth_ where the data reach
    Eigen::Matrix3d to_drive_frame_ = Eigen::Matrix3d::Identity();
    Eigen::AlignedBox3d covered_;  // the data's box in the drives' frame
    double diagonal_ = 0;
};

// The share of the case's vertices whose normal lies within `degrees` of the true outward
// normal; normals[l][i] belongs to vertex i of polyline l.
double share_within(const SyntheticCase& c, const std::vector<std::vector<Vec3>>& normals, double degrees);

// The report's JSON, shared by table1 and poisson_compare.
// A number as report.py reads it (six significant digits).
std::string json_number(double v);

// "a,b,c" (a --cases argument) to its names; empty names are skipped.
std::vector<std::string> split_case_list(const std::string& list);

// The JSON array of the cases' objects, one per name from `run_one`, in order, each on its own
// line; `program` names the progress lines on standard error. The first error stops the run.
Result<std::string> cases_json(const std::vector<std::string>& names, const char* program,
                               const std::function<Result<std::string>(const std::string&)>& run_one);

}  // namespace contour::bench
