/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::channelFlowState

Group
    grpSlurryFunctionObjects

Description
    What the reference observed along a channel (Tomac & Gutierrez; issue
    14): the sand front, the length the sand travelled, the packs and clogs
    with their place, time and length, and the run's flow state. The
    profiles themselves (cv and sand velocity per bin over time) are
    channelProfile's; both bin the channel the same way (channelBins).

    Every writeInterval, from nBins equal bins along direction:
      front      the position below which frontFraction of the grains lie
      travelled  the furthest the front has been from the inlet end of the
                 mesh (sMin) since the start: the length the sand travelled
      sand       the mean velocity along direction of all the grains
      pack       a run of adjacent bins, at least packLength long, each with
                 cv >= packConcentration and |sand velocity| <= packVelocity;
                 followed from write to write while it overlaps its previous
                 extent
      clog       a pack that has lasted clogDuration
      front stall  the front, short of the outlet (the last two bins),
                 advanced less than one bin over clogDuration; a restart
                 is a stalled front that advances again
    and classifies the run (state):
      clogged       a clog is present now;
      flowing       no clog, the sand's mean velocities over the last two
                    averagingWindows (after startupTime) within
                    steadyTolerance (relative), with projectDrift (default
                    true) the drift continued from the last three windows
                    within it too (windowTrend.H), above packVelocity, and
                    no pack formed or released and no front stall or
                    restart within those two windows;
      stopped       no clog, the last window's mean below packVelocity (sand
                    at rest below the pack concentration);
      intermittent  otherwise: moving but not steady (stop-go: packs that
                    form and release, a front stalling and restarting);
      undecided     fewer than two complete windows (three with
                    projectDrift, unless the sand is stopped) and no clog. A run
                    whose endTime leaves no room for two windows after
                    startupTime (or for a pack to last clogDuration) is
                    warned of at start, naming the keywords and the
                    largest value that fits.

    Files under postProcessing/<name>/<startTime>/:
      <name>.dat   every write: time front travelled sand N packs packFrom
                   packTo packAge state (packs: the number now; packFrom,
                   packTo, packAge: the oldest one's extent and age, 0 with
                   none; state: 0 undecided, 1 flowing, 2 intermittent,
                   3 clogged, 4 stopped)
      packs.dat    a line per pack when it releases (and at the end for
                   those still there, released -1): formed released from to
                   length duration cvMean clog (0/1)
      flowState    rewritten at every write and at the end: a dictionary
                   with the state, the front, the travelled length, when
                   the front reached the outlet, the clog's place, time and
                   length, the counts of packs and restarts, and a one-line
                   summary (also logged at the end of the run)

    The state lives in memory: a restarted run (startFrom latestTime)
    starts it afresh in postProcessing/<name>/<restartTime>/ (travelled,
    packs and windows from the restart on). In parallel the grains are
    gathered on the master, which keeps the state and writes the files.

Usage
    \verbatim
    channelFlowState
    {
        type            channelFlowState;
        libs            (slurryCoupling);
        writeControl    timeStep;
        writeInterval   25;
        // direction, nBins, frontFraction: as channelProfile's (channelBins.H)
        nBins           50;
        packConcentration 0.25;     // default 0.25, (0, 1)
        packVelocity    0.05;       // [m/s] default 0.05, [0, inf)
        packLength      0;          // [m] default 0 (one bin), [0, channel length]
        clogDuration    0.1;        // [s] default a tenth of the run, (0, inf)
        averagingWindow 0.2;        // [s] default a tenth of the run, (0, inf)
        steadyTolerance 0.02;       // default 0.02, (0, 1]
        projectDrift    true;       // default true: the drift's continuation too
        startupTime     0;          // [s] default the start time, [0, inf)
    }
    \endverbatim
    doc/physics.md (steady flow and clogging) gives the reasons for the
    defaults; etc/tools/plotChannelFlow.py plots the run.

SourceFiles
    channelFlowState.C

\*---------------------------------------------------------------------------*/

#ifndef slurryChannelFlowState_H
#define slurryChannelFlowState_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "channelBins.H"
#include "DynamicList.H"

namespace Foam
{
namespace functionObjects
{

class channelFlowState
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    //- A pack followed from write to write
    struct pack
    {
        label first, last;      // bins
        scalar formed, seen;    // times
        scalar cvSum;           // sum of its mean cv over its samples
        label samples;
        bool clog;
    };

    enum state { undecided, flowing, intermittent, clogged, stopped };

private:

    // Settings

        slurry::channelBins bins_;
        scalar packConcentration_;
        scalar packVelocity_;
        scalar packLength_;
        scalar clogDuration_;
        scalar averagingWindow_;
        scalar steadyTolerance_;
        Switch projectDrift_;
        scalar startupTime_;

    // State (on the master)

        scalar front_, travelled_, sand_, arrival_;
        //- The front's last advance by a bin: position and time
        scalar frontMark_, frontMarkTime_;
        bool frontStalled_;
        label restarts_;
        DynamicList<pack> packs_;
        label formed_, released_;
        //- The latest time a pack formed or released, or the front
        //  stalled or restarted
        scalar lastEvent_;
        //- The clog now (first clog still present) and the first clog
        pack clog_;
        bool clogNow_;
        pack firstClog_;
        bool clogSeen_;
        //- The window being summed and the finished windows' means
        scalar windowStart_, windowSum_;
        label windowN_;
        DynamicList<scalar> windows_;
        state state_;
        bool ended_;

        autoPtr<OFstream> packsFile_;
        //- postProcessing/<name>/<startTime>/flowState
        fileName stateFile_;


    // Private Member Functions

        //- The packs of one sample: runs of bins (first, last)
        List<labelPair> findPacks(const slurry::channelBins::sample& p) const;
        //- Follow the packs: match, form, release
        void trackPacks(const slurry::channelBins::sample& p, const scalar t);
        void trackFront(const slurry::channelBins::sample& p, const scalar t);
        void updateWindows(const slurry::channelBins::sample& p, const scalar t);
        state classify() const;
        void writePack(const pack& k, const scalar released);
        string summary() const;
        void writeFlowState() const;
        //- Warn when the run is too short for two windows after
        //  startupTime, or for a pack to last clogDuration
        void warnUndecidable(const dictionary& dict) const;

        channelFlowState(const channelFlowState&) = delete;
        void operator=(const channelFlowState&) = delete;


public:

    TypeName("channelFlowState");

    channelFlowState(const word& name, const Time& runTime, const dictionary& dict);

    virtual ~channelFlowState() = default;

    static const char* stateName(const state s);

    virtual bool read(const dictionary& dict);
    virtual bool execute() { return true; }
    virtual bool write();
    virtual bool end();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
