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
            velocity        (0.5 0 0);  // optional [m/s], into the mesh,
                                        // components within 1e4, none
                                        // along a 2D mesh's empty one;
                                        // default the fluid's
            diameter        { type fixed; value 0.6e-3; }  // as seedParticles:
                                        // fixed | uniform | normal
            seed            1;          // random positions and sizes, an
                                        // integer >= 0
            momentum        added;      // added (default) | fromFluid
            placement       random;     // random (default) | packed
            // placement random only:
            insertionLength 1.2e-3;     // [m] depth of the zone behind the
                                        // inlet where grains are placed,
                                        // default 2 largest diameters;
                                        // > 0, at most the mesh's depth
                                        // behind the inlet less one
            maxAttempts     100;        // positions tried per grain and
                                        // step, [1, 1e6]
            // placement packed only:
            templateLength  12e-3;      // [m] least length of the template
                                        // along the flow, default 20
                                        // largest diameters, >= 4 of them
        }
    \endverbatim
    A keyword of the other placement is refused.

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
    momentum added: its momentum comes from outside the mesh, as if the
    grains were accelerated upstream; the feed then pushes the mixture by
    rho_s Q_s (u_in - u_s) (Q_s the sand's volume flux, u_in the insertion
    velocity, u_s the sand's speed downstream), M = rho_s cv u0^2/dp
    against the pressure difference: small in the 2 mm channel (0.2 at cv
    0.18, 1000 Pa), above 1 in the 4 mm one, where the water ran away
    (tutorials/study/README.md). momentum fromFluid: the water of the
    grain's cell gives it its momentum in the step it is placed (an
    impulse mapped with the drag, in the momentum balance of the log), so
    the feed adds no momentum to the mixture and the pressure difference
    alone drives the flow, as when sand is fed at rest and the water
    carries it off.

    Limit: random placement jams (near cv 0.33 in the 2 mm channel, see
    seedParticlesDict), and the insertion zone holds cv u_f/u_s, the grains
    being slower than the fluid; a feed much above cv 0.25 is then blocked
    in part of the steps, which the log shows (blocked steps, the due
    volume, fed against set volume). Measured on a 20 mm segment of the
    2 mm channel with cv 0.45 set: cv 0.25 fed over 0.15 s, 1105 of 1250
    steps blocked.

    placement packed: the grains come from a template (feedTemplate.H),
    made once at start: an overlap-free random pack of grains drawn from
    diameter at exactly the set cv in a box of the inlet's cross-section
    (2D: width x slab depth, the grains in the mid-plane) and at least
    templateLength long, periodic along the flow, made by relaxation of
    overlapping random centres, the side walls respected, deterministic for
    the seed. The template is advected into the mesh along the inlet's
    inward normal at ramp(t) Q/A, the mixture's mean speed (Q the inflow as
    above, A the inlet's area); its copies follow one another with its
    period. A template grain enters when the set volume reaches the volume
    of the template grains ahead of it plus half its own (so the fed volume
    stays within half a grain of the set one, as with random), at its
    place in the advected template, which lies lead + the largest radius
    deeper than the inlet (lead: the most a grain's entry runs ahead of its
    place), so every grain enters whole. It is inserted if it lies in the
    mesh, its radius from the walls, and overlaps no grain already inside
    (ghosts included); otherwise it waits, and the template stands still
    in that step (its advance of the step is taken back: the waiting grain
    is tried at the same place in the next step), and so do the grains
    behind it: the volume stays due, the step is counted blocked, and the
    log's "template held back" gives the length lost. Grains that move on
    at the template's speed never stop the next ones, as the template is
    overlap-free across its period. The inlet must be plane and
    rectangular (a slot in 2D, a duct in 3D); otherwise the run stops.

    Limit of packed: the template's packing fraction (2D: the discs' area
    over width x length; 3D: the volume fraction) at most 0.72 in 2D, 0.48
    in 3D; a concentration beyond it stops at read time naming the valid
    range: in the slab convention cv = (2/3) fraction <d^3>/(<d^2> D), cv
    0.48 for grains as thick as the slab (0.6 mm in 0.6 mm: the 2 mm and
    4 mm channels). Measured on the 20 mm segment of tests/cases/feed over
    0.06 s (500 steps): cv 0.40 set with velocity (0.3 0 0) (the water
    carries the grains off faster, the downstream is free): cv 0.3979 fed,
    2 steps blocked (tests/cases/feed/run -m packedVolume); cv 0.30 set at
    the fluid's velocity (the grains slow to about half the mixture's speed
    after the inlet): random blocked in 379 steps, fed cv 0.273; packed in
    68, fed cv 0.248 (-m packedBlocked). Where the downstream is slower
    than the mixture no feed can deliver the set cv (the channel would
    hold cv u_f/u_s); random then crowds the insertion zone beyond the
    template's cv and packed waits, as it does not compress the template.
    The full 2 mm channel at cv 0.30 and 0.40 (random blocked in 10970 and
    11046 of 12500 steps, packed in 3474 and 5267; packed brings 3-4 %
    more grains at a lower fed cv of a faster inflow):
    tutorials/channel2mmFeed/README.md.

    Random numbers are drawn from a generator seeded with seed + the time
    index at every step: a restart continues the same sequence and every
    processor draws the same numbers. Parallel: the inlet faces are
    gathered in a decomposition-independent order, every processor tests
    each candidate position, the lowest rank that holds it and finds it
    free adds the grain (one reduction per attempt).

    placement packed draws no numbers after the template's; every processor
    makes the same template and tests each grain as above.

    The particles file keeps the state for a restart: statistics/fed (the
    grains fed) and feedState { setVolume inflowVolume fedVolume
    pendingVolume nextDiameter blockedSteps }, with placement packed also
    framePhase (the template's travel) and templateGrains (the template
    grains entered); the template is made again from the seed. A restart
    with the other placement is refused.

SourceFiles
    inletFeed.C
    feedTemplate.C

\*---------------------------------------------------------------------------*/

#ifndef slurryInletFeed_H
#define slurryInletFeed_H

#include "particleBoundaryModel.H"
#include "mathematicalConstants.H"
#include "diameterDistribution.H"
#include "feedTemplate.H"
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
    //- placement packed (else random)
    bool packed_;
    //- momentum fromFluid: a placed grain's momentum is taken from the
    //  water of its cell (the feed adds none to the mixture)
    bool momentumFromFluid_;
    scalar templateLength_;

    // placement packed: the template and the inlet's frame

        autoPtr<feedTemplate> template_;
        //- Inward unit normal of the (plane) inlet, the directions across
        vector inward_;
        vector across1_;
        vector across2_;
        //- The inlet's corner: the template's front line starts there
        point corner_;
        //- Inlet area [m2]
        scalar area_;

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
        //- placement packed: the template's travel [m] (the set volume
        //  over cv A, less the steps held back when blocked) and the
        //  template grains entered since the start
        scalar framePhase_;
        label templateGrains_;
        //- Grains fed and the mixture inflow [m3/s] of the last step, all
        //  processors, and the ramp's value
        label lastFed_;
        scalar lastInflow_;
        scalar lastRamp_;

    //- A sphere's volume [m3] of diameter d
    static scalar grainVolume(const scalar d)
    {
        return constant::mathematical::pi/6.0*d*d*d;
    }
    //- The inlet's faces gathered from all processors and sorted
    void gatherInlet();
    //- The ramp's entries hold no nan or inf (OpenFOAM's readers name no
    //  range), and its values over the run lie in [0, 1]
    void checkRampTokens(const dictionary& coeffs) const;
    void checkRampValues(const dictionary& coeffs) const;
    //- Per face of the sorted list, its inflow [m3/s] (all processors)
    scalarField faceInflow() const;
    //- The mesh's extent behind the inlet along its inward normal [m]
    //  (all processors)
    scalar depthBehindInlet() const;
    //- The largest grain narrower than the inlet across the flow
    void checkGrainsFit(const dictionary& coeffs) const;
    //- 2D: a given velocity has no component along the empty direction
    void checkInPlane(const dictionary& coeffs, const vector& v) const;
    //- A random position for a grain of radius r
    point candidate(Random& rnd, const scalarField& cdf, scalar r) const;
    //- Which processor adds a grain of radius r at x: the lowest that
    //  holds it (cell celli) and finds it free, labelMax if none
    //  (parallel: collective)
    label placer(cloudAccess& cloud, const point& x, scalar r, label& celli) const;
    //- Add the grain (diameter d) placer chose, and count it
    void add(cloudAccess& cloud, label placedBy, const point& x, label celli, scalar d);
    //- placement packed: the inlet's frame (plane, rectangular) and the
    //  template
    void makeTemplate();
    //- placement packed: the template grains due after the frame moved
    //  by advance [m] in this step
    void injectPacked(cloudAccess& cloud, scalar advance);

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
