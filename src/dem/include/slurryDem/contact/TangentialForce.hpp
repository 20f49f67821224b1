// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: tangential contact force with Coulomb limit.
//
// The spring stretch (history) is kept per contact. In 2D it is a scalar
// along the tangent t = perp(n), which turns with the contact automatically;
// in 3D it is a vector rotated into the current tangent plane each step.

#pragma once

#include "slurryDem/core/Types.hpp"

#include <algorithm>
#include <cmath>

namespace slurry::dem {

template <int Dim>
struct TangentialHistoryTraits;

template <>
struct TangentialHistoryTraits<2>
{
    using type = double;
    static Vec2 tangent(const Vec2& n) { return Vec2(-n.y(), n.x()); }
    static Vec2 toVector(double s, const Vec2& n) { return s * tangent(n); }
    static double fromVector(const Vec2& xi, const Vec2& n) { return xi.dot(tangent(n)); }
    // Seen from the other particle both n and the stretch flip: s is unchanged.
    static double swapped(double s) { return s; }
    static double zero() { return 0.0; }
    static bool isZero(double s) { return s == 0.0; }
};

template <>
struct TangentialHistoryTraits<3>
{
    using type = Vec3;
    static Vec3 toVector(const Vec3& xi, const Vec3& n)
    {
        // Rotate the stored stretch into the current tangent plane, keeping
        // its length, so a rolling contact neither gains nor loses stretch.
        const double length2 = xi.squaredNorm();
        if (length2 == 0.0) return xi;
        Vec3 projected = xi - n * n.dot(xi);
        const double projected2 = projected.squaredNorm();
        if (projected2 == 0.0) return Vec3::Zero();
        return projected * std::sqrt(length2 / projected2);
    }
    static Vec3 fromVector(const Vec3& xi, const Vec3&) { return xi; }
    static Vec3 swapped(const Vec3& xi) { return -xi; }
    static Vec3 zero() { return Vec3::Zero(); }
    static bool isZero(const Vec3& xi) { return xi.isZero(0.0); }
};

template <int Dim>
using TangentialHistory = typename TangentialHistoryTraits<Dim>::type;

// Frictionless contacts: no tangential force, history untouched.
struct NoFriction
{
    static constexpr bool keepsHistory = false;

    template <int Dim>
    Vec<Dim> operator()(TangentialHistory<Dim>&, const Vec<Dim>&, const Vec<Dim>&, double, double,
                        double, double) const
    {
        return Vec<Dim>::Zero();
    }

    // The 2D form along the tangent (see CoulombSpring::planar)
    static double planar(double&, double, double, double, double, double) { return 0.0; }
};

// Linear spring + dashpot on the accumulated slip, capped at mu |F_n|.
// When the cap is reached the stretch is reset to the value that gives the
// capped force, so sliding resumes sticking without a jump (LIGGGHTS form).
struct CoulombSpring
{
    static constexpr bool keepsHistory = true;
    double frictionCoefficient;

    // The 2D law along the tangent: slip speed and stretch are scalars.
    // Written without branches (selects) so that a loop over pairs can
    // evaluate several at once; stiffness must be > 0.
    SLURRY_DEM_INLINE double planar(double& stretchHistory, double slip, double dt,
                                    double stiffness, double damping, double normalForce) const
    {
        const double stretch = stretchHistory + slip * dt;
        const double force = -stiffness * stretch - damping * slip;
        const double limit = frictionCoefficient * std::max(normalForce, 0.0);
        const bool sliding = std::abs(force) > limit;
        const double capped = sliding ? std::copysign(limit, force) : force;
        const double cappedStretch = -(capped + damping * slip) / stiffness;
        stretchHistory = sliding ? cappedStretch : stretch;
        return capped;
    }

    template <int Dim>
    Vec<Dim> operator()(TangentialHistory<Dim>& history, const Vec<Dim>& normal,
                        const Vec<Dim>& slipVelocity, double dt, double stiffness, double damping,
                        double normalForce) const
    {
        using Traits = TangentialHistoryTraits<Dim>;
        if constexpr (Dim == 2) {
            // In 2D everything lies along the tangent t: scalars suffice.
            const Vec2 t = Traits::tangent(normal);
            return planar(history, slipVelocity.dot(t), dt, stiffness, damping, normalForce) * t;
        }
        Vec<Dim> stretch = Traits::toVector(history, normal) + slipVelocity * dt;
        Vec<Dim> force = -stiffness * stretch - damping * slipVelocity;
        const double limit = frictionCoefficient * std::max(normalForce, 0.0);
        const double force2 = force.squaredNorm();
        if (force2 > limit * limit) {
            force *= limit / std::sqrt(force2);
            stretch = -(force + damping * slipVelocity) / stiffness;
        }
        history = Traits::fromVector(stretch, normal);
        return force;
    }
};

} // namespace slurry::dem
