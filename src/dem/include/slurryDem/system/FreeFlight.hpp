// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the exact motion of a particle that touches
// nothing over a fluid step.
//
// Within one fluid step the coupling holds the drag coefficient K, the
// fluid velocity u_f and the other forces F (weight, pressure gradient) of
// every particle fixed, so a particle without contacts obeys
//     m dv/dt = K (u_f - v) + F,
// a linear equation with the closed-form solution, with rate r = K/m and
// a = F/m:
//     v(t) = v0 + (u_f - v0) E(t) + a F1(t),
//     x(t) = x0 + v0 t + (u_f - v0) r F2(t) + a F2(t),
// E = 1 - exp(-r t), F1 = E/r and F2 = (t - F1)/r (F1 = t and F2 = t^2/2
// without drag). The substeps' integrator (exponential kicks, drifts with
// the half-step velocity) converges to it; System uses it to advance in
// one go the particles that provably cannot touch a neighbour or a wall
// within the step (System.hpp: SystemConfig::exactFreeFlight).
//
// v(t) moves along the straight segment from v0 to v(T) as t goes from 0
// to T (E grows monotonically), so |x(t) - x0| <= T max(|v0|, |v(T)|) for
// every t in [0, T]: the reach bound of the classification.

#pragma once

#include "slurryDem/core/Types.hpp"

#include <algorithm>
#include <cmath>

namespace slurry::dem {

// The time factors E, F1, F2 of one particle's drag rate over time t.
struct FlightFactors
{
    double time = 0.0;    // t
    double relaxed = 0.0; // E = 1 - exp(-r t)
    double first = 0.0;   // F1 = E / r
    double second = 0.0;  // F2 = (t - F1) / r

    FlightFactors() = default;
    FlightFactors(double rate, double t) : time(t)
    {
        const double rt = rate * t;
        if (!(rate > 0.0)) {
            first = t;
            second = 0.5 * t * t;
            return;
        }
        relaxed = -std::expm1(-rt);
        first = relaxed / rate;
        // (t - F1)/r cancels for small r t: its series, to (r t)^3/60
        second = rt < 1e-4 ? 0.5 * t * t * (1.0 - rt / 3.0 + rt * rt / 12.0) : (t - first) / rate;
    }
};

template <int Dim>
struct FreeFlight
{
    using Vector = Vec<Dim>;

    Vector x0, v0, fluidVelocity, acceleration; // a = F/m (all but drag)
    double rate = 0.0;                          // K/m

    Vector velocity(const FlightFactors& f) const
    {
        return v0 + (fluidVelocity - v0) * f.relaxed + acceleration * f.first;
    }
    Vector position(const FlightFactors& f) const
    {
        return x0 + v0 * f.time + (fluidVelocity - v0) * (rate * f.second) +
               acceleration * f.second;
    }
};

} // namespace slurry::dem
