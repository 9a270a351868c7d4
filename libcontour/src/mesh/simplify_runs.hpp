// The loop of simplify_mesh around a replaceable index simplifier: the tests drive it with one
// that misbehaves on demand, so that the retries and the fallback to the input are tested
// whatever meshoptimizer does on the platform at hand.
#pragma once

#include "contour/mesh/simplify.hpp"

#include <cstddef>
#include <functional>

namespace contour::detail {

// meshopt_simplify's contract: writes at most index_count indices to destination and returns
// their count; positions are 3 floats a vertex; result_error is relative to meshopt_simplifyScale.
using IndexSimplifier = std::function<size_t(unsigned int* destination, const unsigned int* indices, size_t index_count,
                                             const float* positions, size_t vertex_count, size_t target_index_count,
                                             float target_error, unsigned int options, float* result_error)>;

// meshopt_simplify itself, with 3 floats a vertex.
IndexSimplifier meshoptimizer_simplifier();

Result<Mesh> simplify_mesh_with(const Mesh& mesh, const SimplifyOptions& options, SimplifyStats* stats,
                                const IndexSimplifier& simplifier);

}  // namespace contour::detail
