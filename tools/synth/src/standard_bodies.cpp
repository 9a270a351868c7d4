#include "contour/synth/bodies.hpp"

#include <utility>

namespace contour::synth {

std::vector<std::unique_ptr<Body>> standard_bodies()
{
    std::vector<std::unique_ptr<Body>> bodies;
    // The defaults are valid: a failure here is a bug, hence value() and its assert.
    bodies.push_back(make_ellipsoidal_lens().value());
    bodies.push_back(make_folded_vein().value());
    bodies.push_back(make_merged_lenses().value());
    bodies.push_back(make_thin_steep_tabular().value());
    bodies.push_back(make_bent_lens().value());
    return bodies;
}

}  // namespace contour::synth
