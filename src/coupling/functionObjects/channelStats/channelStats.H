/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::channelStats

Group
    grpSlurryFunctionObjects

Description
    Channel measurements of a slurry run: sand and fluid velocity in a fixed
    measurement window, concentration, sand flux through a cross-section,
    contact counts; steady state and clog detection.

    Every time step (executeControl) it tracks the particles by id and
    counts signed crossings of the section; every writeInterval it writes a
    line of postProcessing/<name>/<startTime>/<name>.dat:
      time
      sand     mean velocity (along direction) of particles whose centres
               are in the window
      fluid    sum(eps U.d V)/sum(eps V) over cells with centres in the window
      ratio    sand/fluid
      N        particles in the window
      cv       sphere volume / window volume (2D: the slab convention, mesh
               depth = slab thickness)
      area     2D area fraction, sum(pi r^2) / window area in the plane
               (2D cases only)
      volumeFlux, particleFlux  sand through the section [m3/s], [1/s],
               averaged since the previous line
      pp, pw   particle-particle and particle-wall contacts now
      left, recycled  particles that left / were brought in at the inlet
               (re-injected or fed; totals)

    Steady state: consecutive windows of averagingWindow seconds (after
    startupTime) whose mean sand and fluid velocities differ by less than
    steadyTolerance (relative) and, with projectDrift (default true), whose
    drift, continued geometrically from the last three windows, stays
    within steadyTolerance too (windowTrend.H: a slow spin-up passes the
    two-window test long before it is steady) -> reported once, with the
    level the drift projects to, and written to steadyState.dat. Choose
    averagingWindow a fraction of the slowest relaxation, e.g. a third of
    the viscous time (W/pi)^2/nu of a W wide channel (0.5 s at 4 mm).

    Clog: the sand flux through the section over the last clogDuration
    seconds below clogFraction times its reference (its mean over
    referenceTime after startupTime) -> reported once with the time, the
    densest cell of the window and the stretch of the channel where the
    mean particle velocity (nBins bins along direction) is below
    clogFraction times its reference; written to clog.dat; stopAtClog ends
    the run (writing the fields), as stopAtSteady does at the steady state.

    A run whose endTime leaves no room for two windows after startupTime,
    or for referenceTime and clogDuration after it, is warned of at start
    (legal: a short run of a long case), naming the keywords and the most
    that fits.

    progress (default false): every write a log line "channelStats <name>
    progress:" with the time, the steady-state test's latest relative window
    difference (the larger of sand and fluid) and the estimated wall time
    left (the windows still needed if the difference keeps shrinking as
    between the last two windows, at the run's wall time per simulated
    second so far; at most to endTime).

Usage
    \verbatim
    channelStats
    {
        type            channelStats;
        libs            (slurryCoupling);
        writeControl    timeStep;
        writeInterval   10;
        direction       (1 0 0);        // flow direction (normalised)
        window          { min (0.1 -1 -1); max (0.4 1 1); } // default: mesh
        section         0.25;           // position along direction
        averagingWindow 0.05;           // [s]
        steadyTolerance 0.02;
        projectDrift    true;           // the drift's continuation too
        startupTime     0.02;           // [s] ignored by both detectors
        referenceTime   0.02;           // [s]
        clogFraction    0.1;
        clogDuration    0.02;           // [s]
        stopAtClog      false;
        stopAtSteady    false;
        progress        false;
        nBins           20;
    }
    \endverbatim

    Sections are counted with the nearest-image displacement over the mesh
    length along direction, so a particle passing a cyclic pair or
    re-injected at the inlet is not counted backwards. A particle removed at
    an open outlet takes its last, uncounted, step with it.

SourceFiles
    channelStats.C

\*---------------------------------------------------------------------------*/

#ifndef slurryChannelStats_H
#define slurryChannelStats_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "boundBox.H"
#include "Map.H"
#include "DynamicList.H"
#include "Tuple2.H"

namespace Foam
{
namespace functionObjects
{

class channelStats
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Settings

        vector direction_;
        boundBox window_;
        scalar section_;
        scalar averagingWindow_;
        scalar steadyTolerance_;
        scalar startupTime_;
        scalar referenceTime_;
        scalar clogFraction_;
        scalar clogDuration_;
        Switch stopAtClog_;
        Switch stopAtSteady_;
        Switch projectDrift_;
        Switch progress_;
        label nBins_;

    // Geometry (from the mesh)

        //- Mesh extent along direction: the period of the section count
        scalar sMin_, sMax_;
        //- Window volume (window clipped to the mesh bounds) and, in 2D,
        //  its area in the plane
        scalar windowVolume_, windowArea_;
        bool twoD_;

    // State

        //- Last position along direction of every particle seen, by id
        Map<scalar> lastS_;
        //- Signed crossings and their volume since the last write
        scalar crossings_, crossedVolume_, lastWriteTime_;
        bool warnedNoParticles_;

        //- Current window means (updated every execute)
        scalar sandVelocity_, fluidVelocity_;
        label nWindow_;
        scalar cv_, areaFraction_;

        //- Steady-state windows: running sums and the previous means
        scalar steadyStart_, steadySumDt_, steadySumSand_, steadySumFluid_;
        label nSteadyWindows_;
        scalar prevSand_, prevFluid_;
        //- The means of the window before those (projectDrift)
        scalar prev2Sand_, prev2Fluid_;
        bool steadyFound_;
        //- Relative difference of the last two windows (larger of sand and
        //  fluid) and of the two before; negative: not yet compared
        scalar lastDiff_, prevDiff_;
        //- Wall clock and simulated time at construction (progress)
        scalar startClock_, startSimTime_;

        //- Clog: reference flux and velocity, recent (time, volume)
        scalar refVolume_, refSandSum_, refDt_;
        bool referenceDone_;
        scalar referenceFlux_, referenceSand_;
        DynamicList<Tuple2<scalar, scalar>> recent_;
        bool clogFound_;


    // Private Member Functions

        void setGeometry(const dictionary& dict);
        //- Warn when the run is too short for two windows after
        //  startupTime, or for the reference and a clog
        void warnUndetectable(const dictionary& dict) const;
        void writeFileHeader(Ostream& os);

        //- Measure the window and the section crossings of this step
        //  (gathered on the master); returns the step's crossed volume
        scalar measure
        (
            const pointField& x,
            const vectorField& v,
            const scalarField& r,
            const labelList& ids,
            const bool havePrev
        );

        //- Steady-state and clog detectors, called every execute
        void detectSteady(const scalar t, const scalar dt);
        void detectClog
        (
            const scalar t,
            const scalar dt,
            const scalar stepVolume,
            const pointField& x,
            const vectorField& v
        );

        //- Densest cell of the window: solid fraction and centre
        Tuple2<scalar, point> densestWindowCell() const;

        //- The progress line (progress true)
        void reportProgress(const scalar t) const;

        //- Time-stamped extra file with one report line
        void writeReport(const word& fileName, const string& line) const;

        channelStats(const channelStats&) = delete;
        void operator=(const channelStats&) = delete;


public:

    TypeName("channelStats");

    channelStats
    (
        const word& name,
        const Time& runTime,
        const dictionary& dict
    );

    virtual ~channelStats() = default;

    virtual bool read(const dictionary& dict);
    virtual bool execute();
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
