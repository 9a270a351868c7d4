// Cross-contour normal estimation (paper section 5) with a-priori normals.
//
//   auto estimator = NormalEstimator::create(polylines, options);
//   estimator->pin({polyline_id, segment, normal});   // re-estimates only what the pin affects
//   const NormalResult& r = estimator->result();      // normals per input vertex and segment
//
// Results are identical to a fresh estimate_normals() with the same pins.
// Not thread-safe: one estimator per thread. See docs/NORMALS.md.
#pragma once

#include "contour/normals/normal_types.hpp"
#include "contour/status.hpp"

#include <memory>
#include <vector>

namespace contour {

class NormalEstimator {
public:
    static Result<NormalEstimator> create(std::vector<Polyline3> polylines, const NormalOptions& options = {});

    NormalEstimator(NormalEstimator&&) noexcept;
    NormalEstimator& operator=(NormalEstimator&&) noexcept;
    ~NormalEstimator();

    // Pins the normal of one input segment (replacing an earlier pin of it).
    Status pin(const SegmentPin& pin);
    Status unpin(int64_t polyline_id, int32_t segment);
    // Freezing pins every segment of the polyline at its current normal, so
    // later pins elsewhere cannot turn it; unfreezing removes those pins.
    Status freeze(int64_t polyline_id);
    Status unfreeze(int64_t polyline_id);
    std::vector<SegmentPin> pins() const;

    // Recomputes everything from scratch with the current pins (what pin()
    // avoids); the result is identical to the incremental one.
    void recompute();

    // The current normals, nodes, doubts and suggestions.
    const NormalResult& result();
    // The same, moved out of an estimator that is done with (no copy).
    NormalResult take_result() &&;

    const std::vector<Polyline3>& polylines() const;
    const NormalOptions& options() const;

private:
    struct Impl;
    explicit NormalEstimator(std::unique_ptr<Impl> impl);
    // create() without keeping a copy of the polylines (polylines() is then
    // empty): what estimate_normals needs, since its estimator never escapes.
    static Result<NormalEstimator> build(const std::vector<Polyline3>& polylines, const NormalOptions& options);
    friend Result<NormalResult> estimate_normals(const std::vector<Polyline3>& polylines,
                                                 const std::vector<SegmentPin>& pins, const NormalOptions& options);
    std::unique_ptr<Impl> impl_;
};

// One-shot: build, apply the pins, return the result.
Result<NormalResult> estimate_normals(const std::vector<Polyline3>& polylines, const std::vector<SegmentPin>& pins,
                                      const NormalOptions& options = {});

}  // namespace contour
