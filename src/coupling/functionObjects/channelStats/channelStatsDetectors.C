/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    channelStats: the steady-state and clog detectors (stopAtSteady,
    stopAtClog), run after each measurement.

\*---------------------------------------------------------------------------*/

#include "channelStats.H"
#include "windowTrend.H"
#include "OStringStream.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * Detectors  * * * * * * * * * * * * * * * //

void Foam::functionObjects::channelStats::detectSteady
(
    const scalar t,
    const scalar dt
)
{
    if (steadyFound_ || t <= startupTime_ + 0.5*dt) return;

    steadySumDt_ += dt;
    steadySumSand_ += dt*sandVelocity_;
    steadySumFluid_ += dt*fluidVelocity_;
    if (t < steadyStart_ + averagingWindow_ - 0.5*dt) return;

    // A window closes: compare its means with the previous window's
    const scalar sand = steadySumSand_/steadySumDt_;
    const scalar fluid = steadySumFluid_/steadySumDt_;
    ++nSteadyWindows_;
    if (nSteadyWindows_ >= 2)
    {
        auto relDiff = [](const scalar a, const scalar b)
        {
            const scalar m = max(mag(a), mag(b));
            return m > VSMALL ? mag(a - b)/m : scalar(0);
        };
        prevDiff_ = lastDiff_;
        lastDiff_ = max(relDiff(sand, prevSand_), relDiff(fluid, prevFluid_));
    }
    const bool haveThird = nSteadyWindows_ >= 3;
    const slurry::windowTrendResult sandTrend = slurry::windowTrend
    (
        prev2Sand_, haveThird, prevSand_, sand, steadyTolerance_, projectDrift_
    );
    const slurry::windowTrendResult fluidTrend = slurry::windowTrend
    (
        prev2Fluid_, haveThird, prevFluid_, fluid, steadyTolerance_, projectDrift_
    );
    if (nSteadyWindows_ >= 2 && sandTrend.steady && fluidTrend.steady)
    {
        steadyFound_ = true;
        const scalar ratio = mag(fluid) > VSMALL ? sand/fluid : 0;
        OStringStream line;
        line<< "steady state at t = " << t << " s (windows of "
            << averagingWindow_ << " s within " << steadyTolerance_
            << (projectDrift_ ? ", drift projected" : "")
            << "): sand " << sand << " m/s, fluid " << fluid
            << " m/s, ratio " << ratio;
        if (projectDrift_)
        {
            line<< "; the drift projects to sand " << sandTrend.projected
                << ", fluid " << fluidTrend.projected << " m/s";
        }
        Info<< type() << ' ' << name() << ": " << line.str().c_str() << nl << endl;

        OStringStream row;
        row << t << tab << sand << tab << fluid << tab << ratio << tab
            << averagingWindow_ << tab << steadyTolerance_ << tab
            << sandTrend.projected << tab << fluidTrend.projected;
        writeReport
        (
            "steadyState",
            "# " + line.str() + "\n# time\tsand\tfluid\tratio\taveragingWindow"
            "\ttolerance\tsandProjected\tfluidProjected\n"
          + row.str()
        );
        if (stopAtSteady_)
        {
            Info<< type() << ' ' << name()
                << ": stopAtSteady: writing and ending the run" << nl << endl;
            const_cast<Time&>(time_).writeAndEnd();
        }
    }
    prev2Sand_ = prevSand_;
    prev2Fluid_ = prevFluid_;
    prevSand_ = sand;
    prevFluid_ = fluid;
    steadyStart_ = t;
    steadySumDt_ = steadySumSand_ = steadySumFluid_ = 0;
}


void Foam::functionObjects::channelStats::detectClog
(
    const scalar t,
    const scalar dt,
    const scalar stepVolume,
    const pointField& x,
    const vectorField& v
)
{
    if (clogFound_ || t <= startupTime_ + 0.5*dt) return;

    const scalar referenceEnd = startupTime_ + referenceTime_;
    if (!referenceDone_)
    {
        refVolume_ += stepVolume;
        refSandSum_ += dt*sandVelocity_;
        refDt_ += dt;
        if (t >= referenceEnd - 0.5*dt)
        {
            referenceDone_ = true;
            referenceFlux_ = refVolume_/refDt_;
            referenceSand_ = refSandSum_/refDt_;
            Info<< type() << ' ' << name() << ": reference sand flux "
                << referenceFlux_ << " m3/s, sand velocity " << referenceSand_
                << " m/s (" << startupTime_ << " to " << t << " s)" << endl;
            if (referenceFlux_ <= 0)
            {
                WarningInFunction
                    << "channelStats " << name() << ": no sand flux through"
                    << " the section in the reference period; clog detection off"
                    << endl;
            }
        }
        return;
    }
    if (referenceFlux_ <= 0) return;

    // Sand flux over the last clogDuration seconds
    recent_.append(Tuple2<scalar, scalar>(t, stepVolume));
    label first = 0;
    while (first < recent_.size() && recent_[first].first() <= t - clogDuration_ + 0.5*dt)
    {
        ++first;
    }
    if (first > 0)
    {
        // Drop what fell out of the window
        DynamicList<Tuple2<scalar, scalar>> kept(recent_.size() - first);
        for (label i = first; i < recent_.size(); ++i) kept.append(recent_[i]);
        recent_.transfer(kept);
    }
    if (t < referenceEnd + clogDuration_ - 0.5*dt) return;

    scalar volume = 0;
    for (const auto& tv : recent_) volume += tv.second();
    const scalar flux = volume/clogDuration_;
    if (flux >= clogFraction_*referenceFlux_) return;

    clogFound_ = true;

    // Where: the densest window cell, and the stretch of the channel where
    // the mean particle velocity is below clogFraction of its reference
    const Tuple2<scalar, point> densest = densestWindowCell();
    scalar slowMin = GREAT, slowMax = -GREAT;
    if (Pstream::master())
    {
        const scalar binWidth = (sMax_ - sMin_)/nBins_;
        scalarField sumV(nBins_, 0);
        labelList n(nBins_, 0);
        forAll(x, i)
        {
            const label bin =
                min(nBins_ - 1, max(0, label(((x[i] & direction_) - sMin_)/binWidth)));
            sumV[bin] += v[i] & direction_;
            ++n[bin];
        }
        forAll(n, bin)
        {
            if (n[bin] && sumV[bin]/n[bin] < clogFraction_*referenceSand_)
            {
                slowMin = min(slowMin, sMin_ + bin*binWidth);
                slowMax = max(slowMax, sMin_ + (bin + 1)*binWidth);
            }
        }
    }
    Pstream::scatter(slowMin);
    Pstream::scatter(slowMax);

    OStringStream line;
    line<< "clog at t = " << t << " s: sand flux " << flux << " m3/s over the last "
        << clogDuration_ << " s, below " << clogFraction_ << " x reference "
        << referenceFlux_ << " m3/s; densest window cell at " << densest.second()
        << " (solid fraction " << densest.first() << "); ";
    if (slowMax > slowMin)
    {
        line<< "particles slower than " << clogFraction_*referenceSand_
            << " m/s from " << slowMin << " to " << slowMax << " m along direction";
    }
    else
    {
        line<< "no stretch of the channel below " << clogFraction_*referenceSand_ << " m/s";
    }
    Info<< type() << ' ' << name() << ": " << line.str().c_str() << nl << endl;

    OStringStream row;
    row << t << tab << flux << tab << referenceFlux_ << tab
        << densest.second().x() << tab << densest.second().y() << tab
        << densest.second().z() << tab << densest.first() << tab
        << (slowMax > slowMin ? slowMin : NAN) << tab
        << (slowMax > slowMin ? slowMax : NAN);
    writeReport
    (
        "clog",
        "# " + line.str()
      + "\n# time\tflux\treferenceFlux\tdensestX\tdensestY\tdensestZ\tsolidFraction\tslowFrom\tslowTo\n"
      + row.str()
    );

    if (stopAtClog_)
    {
        Info<< type() << ' ' << name() << ": stopAtClog: writing and ending the run"
            << nl << endl;
        const_cast<Time&>(time_).writeAndEnd();
    }
}


// ************************************************************************* //
