// SPDX-License-Identifier: GPL-3.0-or-later
// Shared set-up for the DEM unit tests.

#pragma once

#include "slurryDem/system/System.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <type_traits>

namespace slurry::dem::test {

// Typed tests run once per dimension.
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;

// Unit vector along axis k.
template <int Dim>
Vec<Dim> unit(int k)
{
    Vec<Dim> e = Vec<Dim>::Zero();
    e[k] = 1.0;
    return e;
}

// Time at which f(t) crosses zero between (t0, f0) and (t1, f1), linearly.
inline double crossing(double t0, double f0, double t1, double f1)
{
    return t0 + (t1 - t0) * f0 / (f0 - f1);
}

// Steps the system by dt until done() or maxSteps; returns steps taken.
template <int Dim>
long stepUntil(System<Dim>& system, double dt, long maxSteps, const std::function<bool()>& done)
{
    long n = 0;
    while (n < maxSteps && !done()) {
        system.advance(dt, 1);
        ++n;
    }
    return n;
}

} // namespace slurry::dem::test
