/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::slurryTime

Description
    OpenFOAM's Time with two changes for slurryDemFoam:

    - purgeWrite removes the oldest time only after the new one is complete,
      particles included (purgeComplete(), called after the particles are
      written). OpenFOAM's own purge runs inside runTime.write(), before the
      particles are written: a run killed then lost every complete time.
    - the time controls of system/controlDict are range-checked when read
      (writeInterval > 0, an integer for writeControl timeStep; deltaT > 0;
      endTime not before startTime; purgeWrite a non-negative integer),
      where OpenFOAM would run to the end writing nothing, or exit at once.

\*---------------------------------------------------------------------------*/

#ifndef slurryTime_H
#define slurryTime_H

#include "Time.H"
#include "FIFOStack.H"
#include "IFstream.H"
#include "argList.H"
#include "checkedDict.H"

namespace Foam
{
namespace slurry
{

class slurryTime
:
    public Time
{
    //- Complete times to keep (purgeWrite), 0: all
    label keep_;

    //- Complete write times, oldest first
    FIFOStack<word> complete_;

    //- The intervals and counts of a controlDict (also before Time reads
    //  it: writeInterval 0 divides by zero in Time's constructor)
    static void checkIntervals(const dictionary& dict)
    {
        checkDuplicates(dict.name());
        checkedDict c(dict);
        const word writeCtrl(dict.getOrDefault<word>("writeControl", "timeStep"));
        if (writeCtrl == "timeStep")
        {
            c.integer("writeInterval", 1, 1, labelMax, "write every N time steps (writeControl timeStep)");
        }
        else
        {
            c.number("writeInterval", 1, {0, GREAT, true, false}, "the interval between writes");
        }
        c.integer("purgeWrite", 0, 0, labelMax, "complete times kept; 0 keeps all");
        // (0 wrote the fields with one digit: a restart read other values)
        c.integer("writePrecision", 6, 1, 30, "significant digits of the written fields");
        c.number("deltaT", 1, {0, GREAT, true, false}, "the fluid time step, s");
        // The adjustable step's controls: maxCo or maxDeltaT 0 or negative
        // gave a step of 0 and a floating point exception in the first step
        c.onOff("adjustTimeStep", false, "the fluid time step set by maxCo");
        c.number("maxCo", 1, {0, 100, true, false}, "the largest Courant number (adjustTimeStep)");
        c.number("maxDeltaT", GREAT, {0, GREAT, true, false}, "the largest fluid time step, s (adjustTimeStep)");
    }

    static const word& checkFirst(const word& ctrlDictName, const argList& args)
    {
        const fileName file(args.rootPath()/args.globalCaseName()/"system"/ctrlDictName);
        if (isFile(file))
        {
            IFstream is(file);
            dictionary dict(is);
            dict.name() = file;
            checkIntervals(dict);
        }
        return ctrlDictName;
    }

    void checkControls()
    {
        checkIntervals(controlDict());
        checkedDict c(controlDict());
        const scalar end = c.number("endTime", GREAT, {-GREAT, GREAT, false, false});
        if (controlDict().getOrDefault<word>("stopAt", "endTime") == "endTime" && end < startTime_)
        {
            FatalIOErrorInFunction(controlDict())
                << "keyword endTime = " << end << " in " << controlDict().name()
                << " is before the start time " << startTime_ << ": the run would end"
                << " at once; valid endTime >= " << startTime_ << exit(FatalIOError);
        }
    }

    void takePurge()
    {
        keep_ = purgeWrite_;
        purgeWrite_ = 0;
    }


protected:

    virtual void readDict()
    {
        Time::readDict();
        checkControls();
        takePurge();
    }


public:

    slurryTime(const word& ctrlDictName, const argList& args)
    :
        Time(checkFirst(ctrlDictName, args), args),
        keep_(0)
    {
        checkControls();
        takePurge();
    }

    //- After a write time is complete (fluid fields and particles):
    //  remove the oldest complete times beyond purgeWrite
    void purgeComplete()
    {
        if (!writeTime() || !keep_) return;
        // parallel: every processor's fields and the master's particles
        // are written before anything is removed
        returnReduce(true, andOp<bool>());
        if (complete_.empty() || complete_.top() != timeName())
        {
            complete_.push(timeName());
        }
        while (complete_.size() > keep_)
        {
            const word old(complete_.pop());
            rmDir(objectRegistry::path(old));
            if (Pstream::parRun() && Pstream::master())
            {
                rmDir(globalPath()/old);
            }
        }
    }
};

} // End namespace slurry
} // End namespace Foam

#endif
