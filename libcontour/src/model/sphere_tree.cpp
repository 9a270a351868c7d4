#include "sphere_tree.hpp"

#include <algorithm>
#include <numeric>

namespace contour::model_detail {
namespace {

constexpr uint32_t kLeafSize = 4;

}  // namespace

SphereTree::SphereTree(std::span<const Vec3> centres, std::span<const double> radii)
    : centres_(centres.begin(), centres.end()), radii_(radii.begin(), radii.end()), order_(centres.size())
{
    radii2_.resize(radii_.size());
    for (size_t i = 0; i < radii_.size(); ++i) radii2_[i] = radii_[i] * radii_[i];
    std::iota(order_.begin(), order_.end(), 0u);
    if (!centres_.empty()) build(0, static_cast<uint32_t>(centres_.size()));
}

uint32_t SphereTree::build(uint32_t begin, uint32_t end)
{
    const auto id = static_cast<uint32_t>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3d box, centre_box;
    for (uint32_t s = begin; s < end; ++s) {
        const uint32_t sphere = order_[s];
        box.extend(centres_[sphere] - Vec3::Constant(radii_[sphere]));
        box.extend(centres_[sphere] + Vec3::Constant(radii_[sphere]));
        centre_box.extend(centres_[sphere]);
    }
    nodes_[id].box = box;
    nodes_[id].begin = begin;
    nodes_[id].end = end;
    if (end - begin <= kLeafSize) return id;

    Eigen::Index axis = 0;
    centre_box.sizes().maxCoeff(&axis);
    const uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](uint32_t a, uint32_t b) { return centres_[a][axis] < centres_[b][axis]; });
    const uint32_t left = build(begin, mid);
    const uint32_t right = build(mid, end);
    nodes_[id].left = left;
    nodes_[id].right = right;
    return id;
}

}  // namespace contour::model_detail
