// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the contact law on a batch of 2D pairs (see
// PlanarPairs.hpp).
//
// Built with -fno-trapping-math (CMakeLists.txt) so that the compiler may
// turn the selects into vector blends. It may then evaluate an operation on
// a lane whose result is discarded (a division by a lane it masked to 0, for
// one): the callers hold the floating-point traps (HeldFloatingPointTraps).
// No other file of the library is built with this option.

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

// One contact as the law sees it (ContactState, in components)
struct PlanarState
{
    double nx, ny, gap, rvx, rvy, effectiveMass, effectiveRadius, lubricationRadius, roughnessGap;
};

struct PlanarForce
{
    double fx, fy; // total
    double tx, ty; // tangential part
};

// ContactLaw::operator() lane by lane. film: the second pass, for the
// pairs whose minimum gap is the elastohydrodynamic film's (a pow(), which
// the first pass leaves out and marks by film5 >= 0)
template <class Law>
SLURRY_DEM_INLINE PlanarForce planarLaw(const Law& law, const PlanarState& c, double dt,
                                        double& history, double& film5, bool film)
{
    constexpr bool lubricated = decltype(Law::lubrication)::active;
    constexpr bool keepsHistory = decltype(Law::tangential)::keepsHistory;
    const double normalSpeed = c.rvx * c.nx + c.rvy * c.ny;
    const double approachSpeed = -normalSpeed;
    const bool contact = c.gap < 0.0;
    const NormalResponse r =
        law.normal(contact ? -c.gap : 0.0, approachSpeed, c.effectiveMass, c.effectiveRadius);
    const double elastic = contact ? r.force : 0.0;
    double normalForce = elastic;
    // The tangential force along t = (-n_y, n_x)
    PlanarForce f{0.0, 0.0, 0.0, 0.0};
    if constexpr (keepsHistory) {
        const double sx = c.rvx - normalSpeed * c.nx, sy = c.rvy - normalSpeed * c.ny;
        const double slip = sx * -c.ny + sy * c.nx;
        double stretch = history;
        const double stiffness = contact ? r.tangentialStiffness : 1.0;
        const double t =
            law.tangential.planar(stretch, slip, dt, stiffness, r.tangentialDamping, elastic);
        f.tx = contact ? t * -c.ny : 0.0;
        f.ty = contact ? t * c.nx : 0.0;
        history = contact ? stretch : 0.0; // a contact broken forgets its stretch
    }
    if constexpr (lubricated) {
        double minimumGap = c.roughnessGap;
        if (film) {
            minimumGap = std::pow(film5, 0.2);
        } else {
            double fifth;
            const bool thicker = law.lubrication.filmIsThicker(
                c.roughnessGap, std::abs(approachSpeed), c.effectiveRadius, fifth);
            film5 = thicker ? fifth : -1.0;
        }
        normalForce += law.lubrication(c.gap, approachSpeed, c.lubricationRadius, minimumGap);
    }
    f.fx = normalForce * c.nx + f.tx;
    f.fy = normalForce * c.ny + f.ty;
    return f;
}

// Particle-particle pair b: the state as the scalar force loop builds it
template <class Law>
SLURRY_DEM_INLINE void planarPair(const Law& law, double lubricationMix, double dt,
                                  double roughnessRatio, PlanarPairs& batch, std::size_t b,
                                  bool film)
{
    PlanarState c;
    const double distance = std::sqrt(batch.distance2[b]);
    const double inverseDistance = 1.0 / distance;
    c.nx = batch.dx[b] * inverseDistance;
    c.ny = batch.dy[b] * inverseDistance;
    const double ai = batch.ai[b], aj = batch.aj[b];
    c.gap = distance - ai - aj;
    // v_i - v_j - (omega x n), omega x n = (-omega n_y, omega n_x)
    const double rolling = batch.rolling[b];
    c.rvx = batch.dvx[b] - -rolling * c.ny;
    c.rvy = batch.dvy[b] - rolling * c.nx;
    // m* = 1/(1/m_i + 1/m_j) and R* = a_i a_j/(a_i + a_j) from one division
    const double inverseMassSum = batch.inverseMassSum[b];
    const double radiusSum = ai + aj;
    const double both = 1.0 / (inverseMassSum * radiusSum);
    c.effectiveMass = radiusSum * both;
    c.effectiveRadius = ai * aj * inverseMassSum * both;
    c.lubricationRadius =
        c.effectiveRadius + lubricationMix * (0.5 * radiusSum - c.effectiveRadius);
    c.roughnessGap = 0.5 * roughnessRatio * (ai + aj);
    const PlanarForce f = planarLaw(law, c, dt, batch.history[b], batch.film5[b], film);
    batch.fx[b] = f.fx;
    batch.fy[b] = f.fy;
    batch.twist[b] = c.nx * f.ty - c.ny * f.tx;
}

// Particle-wall pair b
template <class Law>
SLURRY_DEM_INLINE void planarWall(const Law& law, double dt, double roughnessRatio,
                                  PlanarWallPairs& batch, std::size_t b, bool film)
{
    PlanarState c;
    const double distance = std::sqrt(batch.distance2[b]);
    c.nx = batch.dx[b] / distance;
    c.ny = batch.dy[b] / distance;
    const double a = batch.a[b];
    c.gap = distance - a;
    // v - omega x (a n)
    const double omega = batch.omega[b];
    c.rvx = batch.vx[b] - -omega * (a * c.ny);
    c.rvy = batch.vy[b] - omega * (a * c.nx);
    // The mass is read in contact only: elsewhere 1/1, not 1/(1/m)
    const bool contact = c.gap < 0.0;
    const double mass = 1.0 / (contact ? batch.inverseMass[b] : 1.0);
    c.effectiveMass = contact ? mass : 0.0;
    c.effectiveRadius = a;
    c.lubricationRadius = a;
    c.roughnessGap = roughnessRatio * a;
    const PlanarForce f = planarLaw(law, c, dt, batch.history[b], batch.film5[b], film);
    batch.fx[b] = f.fx;
    batch.fy[b] = f.fy;
    // Lever arm -a n
    batch.torque[b] = -a * c.nx * f.ty - -a * c.ny * f.tx;
}

// The first pass over every lane, then the film's pairs again
template <class Law, class Batch, class Lane>
SLURRY_DEM_INLINE void evaluateLanes(Batch& batch, std::size_t m, const Lane& lane)
{
    constexpr bool lubricated = decltype(Law::lubrication)::active;
    constexpr bool keepsHistory = decltype(Law::tangential)::keepsHistory;
    if constexpr (lubricated && keepsHistory) {
        for (std::size_t b = 0; b < m; ++b) batch.startHistory[b] = batch.history[b];
    }
    for (std::size_t b = 0; b < m; ++b) lane(b, false);
    if constexpr (lubricated) {
        for (std::size_t b = 0; b < m; ++b) {
            if (batch.film5[b] < 0.0) continue;
            if constexpr (keepsHistory) batch.history[b] = batch.startHistory[b];
            lane(b, true);
        }
    }
}

} // namespace

template <class Law>
SLURRY_DEM_CLONES void evaluatePlanarPairs(const Law& law, double lubricationMix, double dt,
                                           double roughnessRatio, PlanarPairs& batch, std::size_t m)
{
    evaluateLanes<Law>(batch, m, [&](std::size_t b, bool film) {
        planarPair(law, lubricationMix, dt, roughnessRatio, batch, b, film);
    });
}

template <class Law>
SLURRY_DEM_CLONES void evaluatePlanarWallPairs(const Law& law, double dt, double roughnessRatio,
                                               PlanarWallPairs& batch, std::size_t m)
{
    evaluateLanes<Law>(batch, m, [&](std::size_t b, bool film) {
        planarWall(law, dt, roughnessRatio, batch, b, film);
    });
}

// The compositions makeForceKernel builds
#define SLURRY_DEM_PLANAR(Normal, Tangential, Lubrication)                                         \
    template void evaluatePlanarPairs(const ContactLaw<Normal, Tangential, Lubrication>&, double,  \
                                      double, double, PlanarPairs&, std::size_t);                  \
    template void evaluatePlanarWallPairs(const ContactLaw<Normal, Tangential, Lubrication>&,      \
                                          double, double, PlanarWallPairs&, std::size_t);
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
