// A 3 x 3 scatter matrix (sum of outer products d d^T) accumulated in its
// lower triangle only: the matrix is symmetric, so the other three entries
// are copies (d_i d_j == d_j d_i exactly). Half the work of Eigen's full
// outer products, the same matrix to the bit.
#pragma once

#include "contour/polyline.hpp"

#include <Eigen/Core>

#include <vector>

namespace contour::normals {

class Scatter {
public:
    // Adds d d^T.
    void add(const Vec3& d)
    {
        xx_ += d.x() * d.x();
        yx_ += d.y() * d.x();
        zx_ += d.z() * d.x();
        yy_ += d.y() * d.y();
        zy_ += d.z() * d.y();
        zz_ += d.z() * d.z();
    }

    // Adds u u^T + v v^T, the two summed before they are added (as the
    // expression scatter += u u^T + v v^T would).
    void add_pair(const Vec3& u, const Vec3& v)
    {
        xx_ += u.x() * u.x() + v.x() * v.x();
        yx_ += u.y() * u.x() + v.y() * v.x();
        zx_ += u.z() * u.x() + v.z() * v.x();
        yy_ += u.y() * u.y() + v.y() * v.y();
        zy_ += u.z() * u.y() + v.z() * v.y();
        zz_ += u.z() * u.z() + v.z() * v.z();
    }

    Eigen::Matrix3d matrix() const
    {
        Eigen::Matrix3d m;
        m << xx_, yx_, zx_, yx_, yy_, zy_, zx_, zy_, zz_;
        return m;
    }

private:
    double xx_ = 0.0, yx_ = 0.0, zx_ = 0.0, yy_ = 0.0, zy_ = 0.0, zz_ = 0.0;
};

// The scatter of points about a centre: sum of (p - c)(p - c)^T.
inline Eigen::Matrix3d scatter_about(const std::vector<Vec3>& points, const Vec3& centre)
{
    Scatter s;
    for (const Vec3& p : points) s.add(p - centre);
    return s.matrix();
}

}  // namespace contour::normals
