// The root of a function on [0, 1] whose end values have opposite signs, by the
// Illinois variant of regula falsi: bracketed like bisection, superlinear like
// the secant method.
#pragma once

#include <cmath>

namespace contour::synth::detail {

constexpr int kRootIterations = 100;

// f(lambda) for lambda in [0, 1]; f0 = f(0), f1 = f(1), f0 * f1 <= 0. Stops at
// |f| <= value_tolerance or when the bracket is below 1e-15.
template <class F>
double illinois_root(const F& f, double f0, double f1, double value_tolerance)
{
    if (std::abs(f0) <= value_tolerance) return 0.0;
    if (std::abs(f1) <= value_tolerance) return 1.0;
    double a = 0.0, fa = f0;
    double b = 1.0, fb = f1;
    double root = 0.5;
    for (int iteration = 0; iteration < kRootIterations; ++iteration) {
        root = b - fb * (b - a) / (fb - fa);
        if (!(root > std::fmin(a, b) && root < std::fmax(a, b))) root = 0.5 * (a + b);
        const double fr = f(root);
        if (std::abs(fr) <= value_tolerance || std::abs(b - a) < 1e-15) break;
        if ((fr < 0.0) != (fb < 0.0)) {
            a = b;
            fa = fb;
        } else {
            fa *= 0.5;  // the Illinois step: keep the stale end from stalling the secant
        }
        b = root;
        fb = fr;
    }
    return root;
}

}  // namespace contour::synth::detail
