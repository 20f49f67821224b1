/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    inletFeed: the feed's state in the restart file (the due volume, the
    counts, the random generator), its statistics and its log line.

\*---------------------------------------------------------------------------*/

#include "inletFeed.H"
#include "OStringStream.H"
#include "IStringStream.H"
#include "checkedDict.H"
#include "mathematicalConstants.H"


void Foam::slurry::particleBoundaryModels::inletFeed::readState
(
    const dictionary& file, bool master
)
{
    const dictionary stats(file.subOrEmptyDict("statistics"));
    nInjected_ = master ? stats.getOrDefault<label>("fed", 0) : 0;
    if (!file.found("feedState")) return;
    // Every entry through checkedDict, in the range a run writes: a
    // nextDiameter 0 aborted the run in the DEM, a pendingVolume 1e300 fed
    // the inlet full in silence
    checkedDict s(checkedDict(file).subDict("feedState", "the feed's state at a restart"));
    const scalar V = grainVolume(diameter_.maxDiameter());
    setVolume_ = s.requiredNumber("setVolume", {0, GREAT, false, true}, "m3 set so far");
    inflowVolume_ = s.requiredNumber("inflowVolume", {0, GREAT, false, true}, "m3 of inflow so far");
    fedVolume_ = s.requiredNumber
    (
        "fedVolume", {0, setVolume_ + V, false, false}, "m3 fed so far, at most setVolume and a grain"
    );
    pendingVolume_ = s.requiredNumber
    (
        "pendingVolume", {-V, setVolume_*(1 + 1e-9) + VSMALL, false, false},
        "m3 due, from less a grain to setVolume"
    );
    nextDiameter_ = s.requiredNumber
    (
        "nextDiameter", {diameter_.minDiameter(), diameter_.maxDiameter(), false, false},
        "m, the next grain's: within feedCoeffs' diameter"
    );
    s.requiredNumber("blockedSteps", {0, labelMax/2, false, false}, "steps blocked so far");
    blockedSteps_ = s.integer("blockedSteps", 0, 0, labelMax/2, "steps blocked so far");
    if (packed_)
    {
        s.allow("framePhase");
        s.allow("templateGrains");
    }
    if (packed_ != s.found("framePhase"))
    {
        FatalIOErrorInFunction(s.dict())
            << "feedState in " << file.name() << " was written with placement "
            << (packed_ ? "random" : "packed") << "; " << coeffs_.name() << " sets placement "
            << (packed_ ? "packed" : "random") << ": a restart continues with the placement"
            << " it was written with" << exit(FatalIOError);
    }
    if (packed_)
    {
        framePhase_ = s.requiredNumber("framePhase", {0, GREAT, false, true}, "m the template moved");
        templateGrains_ = s.integer("templateGrains", 0, 0, labelMax/2, "template grains entered");
    }
    s.checkUnknown();
}


void Foam::slurry::particleBoundaryModels::inletFeed::writeStatistics
(
    Ostream& os, label injected
) const
{
    os.writeEntry("recycled", label(0));
    os.writeEntry("waiting", label(0));
    os.writeEntry("fed", injected);
}


void Foam::slurry::particleBoundaryModels::inletFeed::writeState(Ostream& os) const
{
    particleBoundaryModel::writeState(os);
    os.beginBlock("feedState");
    os.writeEntry("setVolume", setVolume_);
    os.writeEntry("inflowVolume", inflowVolume_);
    os.writeEntry("fedVolume", fedVolume_);
    os.writeEntry("pendingVolume", pendingVolume_);
    os.writeEntry("nextDiameter", nextDiameter_);
    os.writeEntry("blockedSteps", blockedSteps_);
    if (packed_)
    {
        os.writeEntry("framePhase", framePhase_);
        os.writeEntry("templateGrains", templateGrains_);
    }
    os.endBlock();
}


Foam::string Foam::slurry::particleBoundaryModels::inletFeed::report() const
{
    OStringStream os;
    os  << "DEM feed: cv " << concentration_ << " ramp " << lastRamp_ << ", inflow "
        << lastInflow_ << " m3/s, fed " << lastFed_ << " this step, fed volume " << fedVolume_
        << " m3 of set " << setVolume_ << " m3 (inflow " << inflowVolume_ << " m3, fed cv "
        << (inflowVolume_ > 0 ? fedVolume_/inflowVolume_ : 0) << "), due "
        << pendingVolume_ << " m3, blocked steps " << blockedSteps_;
    if (packed_)
    {
        // The length the template stood still in blocked steps
        os  << ", template held back " << setVolume_/(concentration_*area_) - framePhase_ << " m";
    }
    return os.str();
}


// ************************************************************************* //
