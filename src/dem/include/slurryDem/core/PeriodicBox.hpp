// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the box [lower, upper) with optional periodicity
// along chosen axes: minimum-image separations and wrapping of positions.

#pragma once

#include "slurryDem/core/Types.hpp"

#include <array>
#include <cmath>

namespace slurry::dem {

template <int Dim>
struct PeriodicBox
{
    Vec<Dim> lower = Vec<Dim>::Zero();
    Vec<Dim> upper = Vec<Dim>::Zero();
    std::array<bool, Dim> periodic{};

    bool anyPeriodic() const
    {
        for (bool p : periodic)
            if (p) return true;
        return false;
    }

    // Box bounds given (upper > lower on every axis)?
    bool hasBounds() const { return (upper - lower).minCoeff() > 0.0; }

    // Shortest image of a separation; valid while |d| < one box length.
    Vec<Dim> minimumImage(Vec<Dim> d) const
    {
        for (int a = 0; a < Dim; ++a) {
            if (!periodic[a]) continue;
            const double length = upper[a] - lower[a];
            if (d[a] > 0.5 * length)
                d[a] -= length;
            else if (d[a] < -0.5 * length)
                d[a] += length;
        }
        return d;
    }

    // Bring a position back into [lower, upper) along periodic axes.
    void wrap(Vec<Dim>& x) const
    {
        for (int a = 0; a < Dim; ++a) {
            if (!periodic[a]) continue;
            const double length = upper[a] - lower[a];
            if (x[a] < lower[a] || x[a] >= upper[a]) {
                x[a] -= length * std::floor((x[a] - lower[a]) / length);
                // Rounding can land exactly on upper.
                if (x[a] >= upper[a]) x[a] = lower[a];
            }
        }
    }
};

} // namespace slurry::dem
