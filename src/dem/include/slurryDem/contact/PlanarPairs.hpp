// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library (internal): the contact law on a batch of 2D pairs
// in structure-of-arrays form, evaluated several pairs per instruction.
//
// ContactLaw::operator() branches on contact; here the same operations are
// written lane by lane with selects, so the forces, torques and stretches are
// bitwise those of the scalar law (tested), and the loop vectorizes. It is
// compiled twice (target_clones): for the baseline x86-64 (2 pairs per SSE2
// instruction) and for AVX2 (4 pairs), chosen when the library loads by the
// processor it runs on. Neither clone contracts a*b+c into one rounding.

#pragma once

#include <cstddef>

#if defined(__SSE__)
#include <xmmintrin.h>
#else
#include <cfenv>
#endif

namespace slurry::dem {

// The floating-point traps (OpenFOAM enables division by zero, invalid and
// overflow) held while it lives, then restored with the flags as they were.
// The vector law may compute a lane whose result it discards, and such a
// lane must not stop the run; what a real fault leaves (a NaN or an
// infinite force, then state) is found at the end of the fluid step by
// System::checkFinite, which names the particle.
class HeldFloatingPointTraps
{
public:
#if defined(__SSE__)
    HeldFloatingPointTraps() : saved_(_mm_getcsr())
    {
        _mm_setcsr(saved_ | 0x1f80u);
    }
    ~HeldFloatingPointTraps()
    {
        _mm_setcsr(saved_);
    }

private:
    unsigned saved_;
#else
    HeldFloatingPointTraps()
    {
        std::feholdexcept(&saved_);
    }
    ~HeldFloatingPointTraps()
    {
        std::fesetenv(&saved_);
    }

private:
    std::fenv_t saved_;
#endif

public:
    HeldFloatingPointTraps(const HeldFloatingPointTraps&) = delete;
    HeldFloatingPointTraps& operator=(const HeldFloatingPointTraps&) = delete;
};

struct PlanarPairs
{
    static constexpr std::size_t capacity = 64;
    // In: separation x_i - x_j and its square, the radii, v_i - v_j,
    // a_i omega_i + a_j omega_j, 1/m_i + 1/m_j, the tangential stretch
    double dx[capacity], dy[capacity], distance2[capacity];
    double ai[capacity], aj[capacity], dvx[capacity], dvy[capacity];
    double rolling[capacity], inverseMassSum[capacity];
    double history[capacity]; // in, and out
    // Out: the force on i and n x F_t (the torques are -a_i and -a_j times it)
    double fx[capacity], fy[capacity], twist[capacity];
    // Work: the elastohydrodynamic film's fifth power where it sets the
    // minimum gap (else -1), and the stretch the first pass started from
    double film5[capacity], startHistory[capacity];
};

// 2D particle-wall pairs in reach, as structure of arrays: the wall's
// closest point is found (and shared vertices told apart) before.
struct PlanarWallPairs
{
    static constexpr std::size_t capacity = PlanarPairs::capacity;
    // In: x_i - the closest point and its square, the radius, the velocity,
    // the spin, 1/m_i, the tangential stretch
    double dx[capacity], dy[capacity], distance2[capacity];
    double a[capacity], vx[capacity], vy[capacity], omega[capacity], inverseMass[capacity];
    double history[capacity]; // in, and out
    // Out: the force and the torque on the particle
    double fx[capacity], fy[capacity], torque[capacity];
    // Work, as in PlanarPairs
    double film5[capacity], startHistory[capacity];
};

// The law on pairs [0, m) of the batch. lubricationMix: 0 gives the squeeze
// force the reduced radius, 1 the pair's mean radius; dt advances the
// stretch; roughnessRatio: the gap floor over the mean radius.
// Call it with the floating-point traps held (HeldFloatingPointTraps).
template <class Law>
void evaluatePlanarPairs(const Law& law, double lubricationMix, double dt, double roughnessRatio,
                         PlanarPairs& batch, std::size_t m);

// The same law on particle-wall pairs: the wall's effective mass and radius
// are the particle's (the squeeze force's radius too). Traps held, as above.
template <class Law>
void evaluatePlanarWallPairs(const Law& law, double dt, double roughnessRatio,
                             PlanarWallPairs& batch, std::size_t m);

} // namespace slurry::dem
