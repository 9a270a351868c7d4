// Sum and count of the network's working points inside a ball, exactly as a
// scan of every point would find them. The local-centre rule of the global
// sign asks this once per weakly linked cluster; a scan per cluster made the
// estimator quadratic on large networks. Runs of 16 consecutive vertices of
// a polyline have tight boxes without any sorting; a bounding-box tree over
// the runs (in polyline order, or in Morton order of their centres for many),
// whose nodes carry the sums of their points, answers in time that grows with
// the number of places where the polylines cross the ball's surface, not
// with the data. Sorting runs rather than points keeps the build cheap.
#pragma once

#include "network.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace contour::normals {

struct BallSum {
    Vec3 sum = Vec3::Zero();
    int64_t count = 0;
};

class BallSums {
public:
    BallSums() = default;
    explicit BallSums(const std::vector<WorkingPolyline>& polylines);

    // Points q with (q - centre).squaredNorm() <= radius * radius.
    BallSum within(const Vec3& centre, double radius) const;

private:
    struct Run {
        int32_t begin = 0, end = 0;  // point numbers, of one polyline
    };
    struct Node {
        Eigen::AlignedBox3d box;
        Vec3 sum = Vec3::Zero();  // relative to origin_, to keep the sums small
        int64_t count = 0;
        int32_t run = -1;         // a leaf: its run; else the left child is the next node
        int32_t right = -1;
    };
    int32_t build(const std::vector<uint64_t>& codes, int32_t begin, int32_t end);

    Vec3 origin_ = Vec3::Zero();
    std::vector<Vec3> points_;  // polyline after polyline
    std::vector<Run> runs_;     // in tree order
    std::vector<Node> nodes_;
};

// The means of balls already asked for. An estimator's geometry never
// changes, so an answer holds for good; re-estimation after a pin meets the
// same clusters again and reads their centres here.
class BallMeans {
public:
    // The mean of the points within the ball, or `empty` when there are none.
    Vec3 mean_within(const BallSums& sums, const Vec3& centre, double radius, const Vec3& empty);

private:
    using Key = std::array<double, 4>;
    struct KeyHash {
        size_t operator()(const Key& k) const
        {
            uint64_t h = 0x9E3779B97F4A7C15ULL;
            for (double d : k) {
                uint64_t bits = 0;
                std::memcpy(&bits, &d, sizeof bits);
                h = (h ^ bits) * 0xFF51AFD7ED558CCDULL;
                h ^= h >> 32;
            }
            return static_cast<size_t>(h);
        }
    };
    std::unordered_map<Key, Vec3, KeyHash> memo_;
};

}  // namespace contour::normals
