/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleBoundaryModels::inletFeed

Description
    particleBoundaryModel feed: sand enters through the inlet patch as a
    slurry of volumetric concentration cv; particles that leave through an
    open patch are removed (and counted, as by remove).
    \verbatim
        particleBoundaryModel feed;
        feedCoeffs
        {
            inletPatch      inlet;      // default inlet
            concentration   0.05;       // cv of the incoming slurry, (0, 0.6]
            startTime       0;          // [s] feed from then, >= 0, default 0
            ramp            linearRamp; // optional Function1 of time
            rampCoeffs      { start 0; duration 0.05; }  // multiplies cv,
                                        // its values must lie in [0, 1]
            velocity        (0.5 0 0);  // optional [m/s]; default the fluid's
            diameter        { type fixed; value 0.6e-3; }  // as seedParticles:
                                        // fixed | uniform | normal
            seed            1;          // random positions and sizes, >= 0
            insertionLength 1.2e-3;     // [m] depth of the zone behind the
                                        // inlet where grains are placed,
                                        // default 2 largest diameters
            maxAttempts     100;        // positions tried per grain and
                                        // step, [1, 1e6]
        }
    \endverbatim

    The concentration is that of the incoming mixture: solid volume over
    mixture volume, the grains moving with the mixture. In a 2D run the
    solid volume is the spheres' volume and the mixture volume that of the
    slab (inlet width x mesh depth x length), the convention of
    seedParticles and channelStats. Over a fluid step of length deltaT the
    solid volume due is
        cv ramp(t) Q deltaT,
    Q the mixture's volumetric inflow: by default the fluid's, the sum of
    phi (the interstitial flux, U.Sf) into the inlet patch; with velocity
    given, -velocity.Sf summed over the inlet. Grains are placed while the
    volume due (carried from step to step) is at least half of the next
    grain's volume, so that the fed volume stays within half a grain of
    the set one, with no bias. Each grain is tried at up to maxAttempts
    random positions: a face of the inlet chosen in proportion to its
    inflow (to its area with velocity given), a point uniform on it, then
    pushed inward by its radius plus a uniform fraction of
    insertionLength; refused if outside the mesh, if it overlaps a grain
    (ghosts included) or is closer to a wall than its radius. A grain that
    finds no place waits for the next step (the volume stays due; the log
    counts the blocked steps): the feed is never faster than the set one.
    It moves with the given velocity or the fluid velocity of its cell.

    Limit: random placement jams (near cv 0.33 in the 2 mm channel, see
    seedParticlesDict), and the insertion zone holds cv u_f/u_s, the grains
    being slower than the fluid; a feed much above cv 0.25 is then blocked
    in part of the steps, which the log shows (blocked steps, the due
    volume, fed against set volume). Measured on a 20 mm segment of the
    2 mm channel with cv 0.45 set: cv 0.25 fed over 0.15 s, 1105 of 1250
    steps blocked. A denser feed needs an ordered or relaxed insertion.

    Random numbers are drawn from a generator seeded with seed + the time
    index at every step: a restart continues the same sequence and every
    processor draws the same numbers. Parallel: the inlet faces are
    gathered in a decomposition-independent order, every processor tests
    each candidate position, the lowest rank that holds it and finds it
    free adds the grain (one reduction per attempt).

    The particles file keeps the state for a restart: statistics/fed (the
    grains fed) and feedState { setVolume inflowVolume fedVolume
    pendingVolume nextDiameter blockedSteps }.

SourceFiles
    inletFeed.C

\*---------------------------------------------------------------------------*/

#ifndef slurryInletFeed_H
#define slurryInletFeed_H

#include "particleBoundaryModel.H"
#include "diameterDistribution.H"
#include "Function1.H"
#include "Random.H"

namespace Foam
{
namespace slurry
{
namespace particleBoundaryModels
{

class inletFeed
:
    public particleBoundaryModel
{
    //- A triangle of the inlet (faces split into fans), replicated on all
    //  processors in a decomposition-independent order
    struct triangle
    {
        point a, b, c;
        scalar area;
        //- Outward unit normal of its face
        vector normal;
        //- Its face in the sorted face list
        label face;
    };

    label inletPatch_;
    scalar concentration_;
    scalar startTime_;
    autoPtr<Function1<scalar>> ramp_;
    bool givenVelocity_;
    vector velocity_;
    seeding::diameterDistribution diameter_;
    label seed_;
    scalar insertionLength_;
    label maxAttempts_;

    //- Inlet faces sorted by centre: area vectors, their triangles, and
    //  for each face its processor and local index
    vectorField faceAreas_;
    List<triangle> triangles_;
    labelList faceProc_;
    labelList faceLocal_;

    // State (replicated on all processors)

        //- Solid volume set (cv ramp Q deltaT summed) [m3]
        scalar setVolume_;
        //- Mixture volume in through the inlet since startTime [m3]
        scalar inflowVolume_;
        //- Solid volume fed [m3]
        scalar fedVolume_;
        //- Solid volume due, not yet placed [m3] (may be down to minus
        //  half a grain)
        scalar pendingVolume_;
        //- Diameter of the next grain [m]
        scalar nextDiameter_;
        //- Steps in which a grain found no place
        label blockedSteps_;
        //- Grains fed and the mixture inflow [m3/s] of the last step, all
        //  processors, and the ramp's value
        label lastFed_;
        scalar lastInflow_;
        scalar lastRamp_;

    //- The inlet's faces gathered from all processors and sorted
    void gatherInlet();
    //- Per face of the sorted list, its inflow [m3/s] (all processors)
    scalarField faceInflow() const;
    //- A random position for a grain of radius r
    point candidate(Random& rnd, const scalarField& cdf, scalar r) const;

public:

    TypeName("feed");

    inletFeed
    (
        const dictionary& coeffs, const dictionary& couplingDict, const fvMesh& mesh
    );

    void inject(cloudAccess& cloud);
    void readState(const dictionary& particlesFile, bool master);
    void writeStatistics(Ostream& os, label injected) const;
    void writeState(Ostream& os) const;
    string report() const;
};

} // End namespace particleBoundaryModels
} // End namespace slurry
} // End namespace Foam

#endif
