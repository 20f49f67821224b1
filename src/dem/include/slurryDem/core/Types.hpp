// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: vector and spin types shared by 2D and 3D code.
//
// In 2D the particles are spheres whose centres lie in the x-y plane, so the
// angular velocity and torque reduce to their z component (a scalar).

#pragma once

// For the small functions of the innermost loops (the contact law): the
// compiler's heuristics give up inlining once a loop is instantiated a few
// times, and a call per pair and substep costs more than the law itself.
#if defined(__GNUC__) || defined(__clang__)
#define SLURRY_DEM_INLINE inline __attribute__((always_inline))
#else
#define SLURRY_DEM_INLINE inline
#endif

#include <Eigen/Core>
#include <Eigen/Geometry> // cross()
#include <cstdint>

namespace slurry::dem {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

// Index of a particle inside the System's arrays (not its stable id).
using Index = std::uint32_t;

// Stable particle identifier supplied by the caller (survives re-sorting).
using ParticleId = std::int64_t;

template <int Dim>
struct SpinTraits;

template <>
struct SpinTraits<2>
{
    using type = double;
    static double zero() { return 0.0; }
};

template <>
struct SpinTraits<3>
{
    using type = Vec3;
    static Vec3 zero() { return Vec3::Zero(); }
};

// Angular velocity / torque: a scalar (z component) in 2D, a vector in 3D.
template <int Dim>
using Spin = typename SpinTraits<Dim>::type;

// omega x r
inline Vec2 spinCross(double omega, const Vec2& r)
{
    return Vec2(-omega * r.y(), omega * r.x());
}
inline Vec3 spinCross(const Vec3& omega, const Vec3& r)
{
    return omega.cross(r);
}

// r x f (torque of force f applied at lever arm r)
inline double leverCross(const Vec2& r, const Vec2& f)
{
    return r.x() * f.y() - r.y() * f.x();
}
inline Vec3 leverCross(const Vec3& r, const Vec3& f)
{
    return r.cross(f);
}

inline double spinSquaredNorm(double s)
{
    return s * s;
}
inline double spinSquaredNorm(const Vec3& s)
{
    return s.squaredNorm();
}

constexpr double pi = 3.14159265358979323846;

// Volume of a sphere of radius a: also the particle volume in 2D (doc/physics.md).
inline double sphereVolume(double a)
{
    return 4.0 / 3.0 * pi * a * a * a;
}

// Moment of inertia of a solid sphere about a diameter.
inline double sphereInertia(double mass, double a)
{
    return 0.4 * mass * a * a;
}

} // namespace slurry::dem
