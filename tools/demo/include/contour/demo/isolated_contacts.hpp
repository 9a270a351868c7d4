// Short contacts that meet no other contact: alone, nothing across them says
// how the surface turns, so their normal is a guess the model extrapolates
// into stray sheets (docs/DEMO.md). They are set aside before the normals.
#pragma once

#include "contour/polyline.hpp"

#include <cstdint>
#include <vector>

namespace contour::demo {

struct IsolationOptions {
    double max_length_m = 1.0;  // only lines shorter than this can be set aside
    double reach_m = 1.0;       // a line with a vertex of another line this close is connected
};

// Removes the isolated short lines from `contacts` and returns how many.
int32_t remove_isolated_short_contacts(std::vector<Polyline3>& contacts, const IsolationOptions& options = {});

}  // namespace contour::demo
