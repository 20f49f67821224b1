// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the contact law on a batch of 2D pairs (see
// PlanarPairs.hpp).
//
// Built with -fno-trapping-math (CMakeLists.txt) so that the compiler may
// turn the selects into vector blends: every operation below runs on every
// lane anyway, and lanes out of contact get guarded inputs (an overlap of 0,
// a tangential stiffness of 1) whose results are discarded, so no lane can
// raise a floating-point exception the scalar law would not. No file of the
// library other than this one is built with it.

#include "slurryDem/contact/PlanarPairs.hpp"

#include "slurryDem/contact/ContactLaw.hpp"

#include <cmath>

#if defined(__GNUC__) && defined(__x86_64__) && !defined(SLURRYDEM_NO_CLONES)
#define SLURRY_DEM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SLURRY_DEM_CLONES
#endif

namespace slurry::dem {

namespace {

// One pair, lane b. film: the second pass, for pairs whose minimum gap is
// the elastohydrodynamic film's (a pow(), which the first pass leaves out)
template <class Law>
SLURRY_DEM_INLINE void planarPair(const Law& law, double lubricationMix, double dt,
                                  double roughnessRatio, PlanarPairs& batch, std::size_t b,
                                  bool film)
{
    constexpr bool lubricated = decltype(Law::lubrication)::active;
    constexpr bool keepsHistory = decltype(Law::tangential)::keepsHistory;
    const double distance = std::sqrt(batch.distance2[b]);
    const double inverseDistance = 1.0 / distance;
    const double nx = batch.dx[b] * inverseDistance, ny = batch.dy[b] * inverseDistance;
    const double ai = batch.ai[b], aj = batch.aj[b];
    const double gap = distance - ai - aj;
    // v_i - v_j - (omega x n), omega x n = (-omega n_y, omega n_x)
    const double rolling = batch.rolling[b];
    const double rvx = batch.dvx[b] - -rolling * ny, rvy = batch.dvy[b] - rolling * nx;
    // m* = 1/(1/m_i + 1/m_j) and R* = a_i a_j/(a_i + a_j) from one division
    const double inverseMassSum = batch.inverseMassSum[b];
    const double radiusSum = ai + aj;
    const double both = 1.0 / (inverseMassSum * radiusSum);
    const double effectiveMass = radiusSum * both;
    const double effectiveRadius = ai * aj * inverseMassSum * both;
    const double normalSpeed = rvx * nx + rvy * ny;
    const double approachSpeed = -normalSpeed;
    const bool contact = gap < 0.0;
    const NormalResponse r =
        law.normal(contact ? -gap : 0.0, approachSpeed, effectiveMass, effectiveRadius);
    const double elastic = contact ? r.force : 0.0;
    double normalForce = elastic;
    // The tangential force along t = (-n_y, n_x)
    double tx = 0.0, ty = 0.0;
    if constexpr (keepsHistory) {
        const double sx = rvx - normalSpeed * nx, sy = rvy - normalSpeed * ny;
        const double slip = sx * -ny + sy * nx;
        double stretch = batch.history[b];
        const double stiffness = contact ? r.tangentialStiffness : 1.0;
        const double f =
            law.tangential.planar(stretch, slip, dt, stiffness, r.tangentialDamping, elastic);
        tx = contact ? f * -ny : 0.0;
        ty = contact ? f * nx : 0.0;
        batch.history[b] = contact ? stretch : 0.0; // a contact broken forgets its stretch
    }
    if constexpr (lubricated) {
        const double lubricationRadius =
            effectiveRadius + lubricationMix * (0.5 * radiusSum - effectiveRadius);
        const double roughnessGap = 0.5 * roughnessRatio * (ai + aj);
        double minimumGap = roughnessGap;
        if (film) {
            minimumGap = std::pow(batch.film5[b], 0.2);
        } else {
            double film5;
            const bool thicker = law.lubrication.filmIsThicker(
                roughnessGap, std::abs(approachSpeed), effectiveRadius, film5);
            batch.film5[b] = thicker ? film5 : -1.0;
        }
        normalForce += law.lubrication(gap, approachSpeed, lubricationRadius, minimumGap);
    }
    batch.fx[b] = normalForce * nx + tx;
    batch.fy[b] = normalForce * ny + ty;
    batch.twist[b] = nx * ty - ny * tx;
}

} // namespace

template <class Law>
SLURRY_DEM_CLONES void evaluatePlanarPairs(const Law& law, double lubricationMix, double dt,
                                           double roughnessRatio, PlanarPairs& batch, std::size_t m)
{
    constexpr bool lubricated = decltype(Law::lubrication)::active;
    constexpr bool keepsHistory = decltype(Law::tangential)::keepsHistory;
    if constexpr (lubricated && keepsHistory) {
        for (std::size_t b = 0; b < m; ++b) batch.startHistory[b] = batch.history[b];
    }
    for (std::size_t b = 0; b < m; ++b)
        planarPair(law, lubricationMix, dt, roughnessRatio, batch, b, false);
    if constexpr (lubricated) {
        for (std::size_t b = 0; b < m; ++b) {
            if (batch.film5[b] < 0.0) continue;
            if constexpr (keepsHistory) batch.history[b] = batch.startHistory[b];
            planarPair(law, lubricationMix, dt, roughnessRatio, batch, b, true);
        }
    }
}

// The compositions makeForceKernel builds
#define SLURRY_DEM_PLANAR(Normal, Tangential, Lubrication)                                         \
    template void evaluatePlanarPairs(const ContactLaw<Normal, Tangential, Lubrication>&, double,  \
                                      double, double, PlanarPairs&, std::size_t);
SLURRY_DEM_PLANAR(LinearNormal, CoulombSpring, ApparentRadiusLubrication)
SLURRY_DEM_PLANAR(LinearNormal, CoulombSpring, NoLubrication)
SLURRY_DEM_PLANAR(LinearNormal, NoFriction, ApparentRadiusLubrication)
SLURRY_DEM_PLANAR(LinearNormal, NoFriction, NoLubrication)
SLURRY_DEM_PLANAR(HertzNormal, CoulombSpring, ApparentRadiusLubrication)
SLURRY_DEM_PLANAR(HertzNormal, CoulombSpring, NoLubrication)
SLURRY_DEM_PLANAR(HertzNormal, NoFriction, ApparentRadiusLubrication)
SLURRY_DEM_PLANAR(HertzNormal, NoFriction, NoLubrication)
#undef SLURRY_DEM_PLANAR

} // namespace slurry::dem
