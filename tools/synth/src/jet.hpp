// Forward-mode differentiation in three variables: a value with its gradient
// and, for Order 2, its Hessian. The bodies write their implicit functions once,
// as templates over Jet<1> (for values) and Jet<2> (for exact gradients of the
// normalised distance, which needs second derivatives).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <type_traits>

namespace contour::synth::detail {

struct NoHessian {};

template <int Order>
struct Jet {
    static_assert(Order == 1 || Order == 2);
    using Hessian = std::conditional_t<Order == 2, Eigen::Matrix3d, NoHessian>;

    double v = 0.0;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    Hessian h = zero_hessian();

    static Hessian zero_hessian()
    {
        if constexpr (Order == 2) {
            return Eigen::Matrix3d::Zero();
        } else {
            return {};
        }
    }
    static Jet constant(double value)
    {
        Jet jet;
        jet.v = value;
        return jet;
    }
    static Jet variable(double value, int axis)
    {
        Jet jet;
        jet.v = value;
        jet.g[axis] = 1.0;
        return jet;
    }
};

template <int Order>
using JetPoint = std::array<Jet<Order>, 3>;

template <int Order>
JetPoint<Order> jet_point(const Eigen::Vector3d& point)
{
    return {Jet<Order>::variable(point.x(), 0), Jet<Order>::variable(point.y(), 1), Jet<Order>::variable(point.z(), 2)};
}

template <int O>
Jet<O> operator+(const Jet<O>& a, const Jet<O>& b)
{
    Jet<O> r;
    r.v = a.v + b.v;
    r.g = a.g + b.g;
    if constexpr (O == 2) r.h = a.h + b.h;
    return r;
}

template <int O>
Jet<O> operator*(const Jet<O>& a, double c)
{
    Jet<O> r;
    r.v = a.v * c;
    r.g = a.g * c;
    if constexpr (O == 2) r.h = a.h * c;
    return r;
}

template <int O>
Jet<O> operator*(double c, const Jet<O>& a)
{
    return a * c;
}
template <int O>
Jet<O> operator/(const Jet<O>& a, double c)
{
    return a * (1.0 / c);
}
template <int O>
Jet<O> operator-(const Jet<O>& a)
{
    return a * -1.0;
}
template <int O>
Jet<O> operator-(const Jet<O>& a, const Jet<O>& b)
{
    return a + (-b);
}

template <int O>
Jet<O> operator+(const Jet<O>& a, double c)
{
    Jet<O> r = a;
    r.v += c;
    return r;
}
template <int O>
Jet<O> operator+(double c, const Jet<O>& a)
{
    return a + c;
}
template <int O>
Jet<O> operator-(const Jet<O>& a, double c)
{
    return a + (-c);
}
template <int O>
Jet<O> operator-(double c, const Jet<O>& a)
{
    return (-a) + c;
}

template <int O>
Jet<O> operator*(const Jet<O>& a, const Jet<O>& b)
{
    Jet<O> r;
    r.v = a.v * b.v;
    r.g = a.v * b.g + b.v * a.g;
    if constexpr (O == 2) r.h = a.v * b.h + b.v * a.h + a.g * b.g.transpose() + b.g * a.g.transpose();
    return r;
}

// phi(a) given phi, phi' and phi'' at a.v (the chain rule to second order).
template <int O>
Jet<O> chain(const Jet<O>& a, double f, double df, double ddf)
{
    Jet<O> r;
    r.v = f;
    r.g = df * a.g;
    if constexpr (O == 2) r.h = df * a.h + ddf * a.g * a.g.transpose();
    return r;
}

template <int O>
Jet<O> reciprocal(const Jet<O>& a)
{
    const double inv = 1.0 / a.v;
    return chain(a, inv, -inv * inv, 2.0 * inv * inv * inv);
}
template <int O>
Jet<O> operator/(const Jet<O>& a, const Jet<O>& b)
{
    return a * reciprocal(b);
}

template <int O>
Jet<O> square(const Jet<O>& a)
{
    return a * a;
}

template <int O>
Jet<O> sqrt(const Jet<O>& a)
{
    const double root = std::sqrt(a.v);
    return chain(a, root, 0.5 / root, -0.25 / (root * a.v));
}

template <int O>
Jet<O> pow(const Jet<O>& a, double exponent)
{
    const double f = std::pow(a.v, exponent);
    return chain(a, f, exponent * f / a.v, exponent * (exponent - 1.0) * f / (a.v * a.v));
}

template <int O>
Jet<O> sin(const Jet<O>& a)
{
    return chain(a, std::sin(a.v), std::cos(a.v), -std::sin(a.v));
}

template <int O>
Jet<O> atan(const Jet<O>& a)
{
    const double q = 1.0 / (1.0 + a.v * a.v);
    return chain(a, std::atan(a.v), q, -2.0 * a.v * q * q);
}

// atan2 has the derivatives of atan(y/x) or of -atan(x/y), whichever divides
// by the larger magnitude; only the value needs the quadrant.
template <int O>
Jet<O> atan2(const Jet<O>& y, const Jet<O>& x)
{
    Jet<O> r = std::abs(x.v) >= std::abs(y.v) ? atan(y / x) : -atan(x / y);
    r.v = std::atan2(y.v, x.v);
    return r;
}

template <int O>
Jet<O> norm(const Jet<O>& a, const Jet<O>& b, const Jet<O>& c)
{
    return sqrt(a * a + b * b + c * c);
}

// max(a, 0)^2: C1 although max is not, which is what the rim of a plate needs.
template <int O>
Jet<O> positive_part_squared(const Jet<O>& a)
{
    return a.v > 0.0 ? a * a : Jet<O>::constant(0.0);
}

// A smooth minimum with a C2 cubic blend of width k (Quilez): equals min(a, b)
// where they differ by more than k, so only the crease between two parts moves.
template <int O>
Jet<O> smooth_min(const Jet<O>& a, const Jet<O>& b, double k)
{
    const Jet<O>& low = a.v <= b.v ? a : b;
    const double gap = std::abs(a.v - b.v);
    if (gap >= k) return low;
    const Jet<O> difference = a.v >= b.v ? a - b : b - a;
    const Jet<O> overlap = (k - difference) / k;
    return low - overlap * overlap * overlap * (k / 6.0);
}

}  // namespace contour::synth::detail
