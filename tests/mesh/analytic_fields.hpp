// Analytic scalar fields for the mesh tests: exact or Lipschitz-1 signed distances, so the
// true surface and the Lipschitz bound are known.
#pragma once

#include "contour/model/scalar_field.hpp"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace contour::testing {

// Large mine-grid coordinates on purpose: E 520 000, N 6 700 000, RL 1 000.
inline const Vec3 mine_centre(520000.0, 6700000.0, 1000.0);

class SphereField : public ScalarField {
public:
    SphereField(Vec3 centre, double radius, double margin = 2) : centre_(centre), radius_(radius), margin_(margin) {}
    double value(const Vec3& p) const override { return (p - centre_).norm() - radius_; }
    Eigen::AlignedBox3d bounds() const override
    {
        const Vec3 half = Vec3::Constant(radius_ + margin_);
        return {centre_ - half, centre_ + half};
    }

private:
    Vec3 centre_;
    double radius_, margin_;
};

// min(a) * (|(p - c) / a| - 1): 1-Lipschitz, zero exactly on the ellipsoid.
class EllipsoidField : public ScalarField {
public:
    EllipsoidField(Vec3 centre, Vec3 semi_axes) : centre_(centre), axes_(semi_axes) {}
    double value(const Vec3& p) const override
    {
        return axes_.minCoeff() * (((p - centre_).array() / axes_.array()).matrix().norm() - 1);
    }
    Eigen::AlignedBox3d bounds() const override
    {
        const Vec3 half = axes_ + Vec3::Constant(2);
        return {centre_ - half, centre_ + half};
    }

private:
    Vec3 centre_, axes_;
};

// Ring of major radius R about the z axis, tube radius r: an exact signed distance, genus 1.
class TorusField : public ScalarField {
public:
    TorusField(Vec3 centre, double major, double minor) : centre_(centre), major_(major), minor_(minor) {}
    double value(const Vec3& p) const override
    {
        const Vec3 q = p - centre_;
        const double ring = std::hypot(q.x(), q.y()) - major_;
        return std::hypot(ring, q.z()) - minor_;
    }
    Eigen::AlignedBox3d bounds() const override
    {
        const Vec3 half(major_ + minor_ + 2, major_ + minor_ + 2, minor_ + 2);
        return {centre_ - half, centre_ + half};
    }

private:
    Vec3 centre_;
    double major_, minor_;
};

// Two disjoint spheres: the union's distance, two components.
class TwoSpheresField : public ScalarField {
public:
    TwoSpheresField(Vec3 a, double ra, Vec3 b, double rb) : a_(a), b_(b), ra_(ra), rb_(rb) {}
    double value(const Vec3& p) const override { return std::min((p - a_).norm() - ra_, (p - b_).norm() - rb_); }
    Eigen::AlignedBox3d bounds() const override
    {
        Eigen::AlignedBox3d box(a_ - Vec3::Constant(ra_ + 2), a_ + Vec3::Constant(ra_ + 2));
        box.extend(b_ - Vec3::Constant(rb_ + 2));
        box.extend(b_ + Vec3::Constant(rb_ + 2));
        return box;
    }

private:
    Vec3 a_, b_;
    double ra_, rb_;
};

// A gyroid sheet: saddles everywhere, so marching cubes meets many ambiguous faces.
// |grad| <= 2 sqrt(3) * frequency.
class GyroidField : public ScalarField {
public:
    GyroidField(Vec3 low, Vec3 high, double frequency) : box_(low, high), k_(frequency) {}
    double value(const Vec3& p) const override
    {
        const Vec3 q = k_ * (p - box_.min());
        return std::sin(q.x()) * std::cos(q.y()) + std::sin(q.y()) * std::cos(q.z()) + std::sin(q.z()) * std::cos(q.x());
    }
    Eigen::AlignedBox3d bounds() const override { return box_; }
    double lipschitz() const { return 2 * std::sqrt(3.0) * k_; }

private:
    Eigen::AlignedBox3d box_;
    double k_;
};

// A value in [-1, 1] hashed from the point's bits: every node independent, the worst case for
// face ambiguities. Deterministic per point, so two samplers see the same values.
class NoiseField : public ScalarField {
public:
    explicit NoiseField(Eigen::AlignedBox3d box) : box_(box) {}
    double value(const Vec3& p) const override
    {
        uint64_t h = 0x9E3779B97F4A7C15ull;
        for (int a = 0; a < 3; ++a) {
            uint64_t bits = 0;
            const double c = p[a];
            std::memcpy(&bits, &c, sizeof bits);
            h = (h ^ bits) * 0xBF58476D1CE4E5B9ull;
            h ^= h >> 31;
        }
        return static_cast<double>(h >> 11) / static_cast<double>(uint64_t{1} << 53) * 2 - 1;
    }
    Eigen::AlignedBox3d bounds() const override { return box_; }

private:
    Eigen::AlignedBox3d box_;
};

// Counts the batched calls made to another field.
class CountingField : public ScalarField {
public:
    explicit CountingField(const ScalarField& inner) : inner_(inner) {}
    double value(const Vec3& p) const override
    {
        ++single_calls;
        return inner_.value(p);
    }
    void values(std::span<const Vec3> points, std::span<double> out) const override
    {
        ++batch_calls;
        points_seen += static_cast<int64_t>(points.size());
        largest_batch = std::max(largest_batch, points.size());
        for (size_t i = 0; i < points.size(); ++i) out[i] = inner_.value(points[i]);
    }
    Eigen::AlignedBox3d bounds() const override { return inner_.bounds(); }

    mutable int64_t single_calls = 0;
    mutable int64_t batch_calls = 0;
    mutable int64_t points_seen = 0;
    mutable size_t largest_batch = 0;

private:
    const ScalarField& inner_;
};

// NaN in one corner of space.
class NanField : public ScalarField {
public:
    double value(const Vec3& p) const override
    {
        return p.x() > 5 ? std::numeric_limits<double>::quiet_NaN() : p.norm() - 5;
    }
    Eigen::AlignedBox3d bounds() const override { return {Vec3::Constant(-8), Vec3::Constant(8)}; }
};

}  // namespace contour::testing
