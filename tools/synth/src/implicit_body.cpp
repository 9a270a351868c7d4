#include "implicit_body.hpp"

namespace contour::synth::detail {

Eigen::AlignedBox3d grid_bounds(const Placement& placement, const Eigen::AlignedBox3d& local)
{
    Eigen::AlignedBox3d box;
    for (int corner = 0; corner < 8; ++corner) {
        box.extend(to_grid(placement, local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner))));
    }
    return box;
}

}  // namespace contour::synth::detail
