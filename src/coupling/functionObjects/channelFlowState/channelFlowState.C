/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "channelFlowState.H"
#include "windowTrend.H"
#include "demCloud.H"
#include "checkedDict.H"
#include "functionObjectKeywords.H"
#include "addToRunTimeSelectionTable.H"
#include "OFstream.H"

#include <vector>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(channelFlowState, 0);
    addToRunTimeSelectionTable(functionObject, channelFlowState, dictionary);
}
}

namespace
{
    //- Times within round-off of a limit count as reaching it
    constexpr Foam::scalar timeTol = 1e-9;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::channelFlowState::channelFlowState
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, name),
    packConcentration_(0.25),
    packVelocity_(0.05),
    packLength_(0),
    clogDuration_(1),
    averagingWindow_(1),
    steadyTolerance_(0.02),
    projectDrift_(true),
    startupTime_(0),
    front_(0),
    travelled_(0),
    sand_(0),
    arrival_(-1),
    frontMark_(0),
    frontMarkTime_(-1),
    frontStalled_(false),
    restarts_(0),
    formed_(0),
    released_(0),
    lastEvent_(-GREAT),
    clog_(),
    clogNow_(false),
    firstClog_(),
    clogSeen_(false),
    windowStart_(0),
    windowSum_(0),
    windowN_(0),
    state_(undecided),
    ended_(false)
{
    // The files once the keywords are checked: a refused dictionary leaves
    // no empty <name>.dat behind (writeFile's constructor from the
    // dictionary would create it first)
    read(dict);
    if (writeToFile()) resetFile(name);
    if (Pstream::master() && writeToFile())
    {
        packsFile_ = createFile("packs");
        stateFile_ = packsFile_().name().path()/"flowState";
        OFstream& os = file();
        writeHeader(os, "The sand front, packs and flow state along the channel (slurryFoam channelFlowState)");
        writeHeader(os, bins_.describeBins());
        writeHeader(os, bins_.describeFront() + "; travelled: the furthest front - "
            + Foam::name(bins_.sMin()));
        writeHeader(os, "pack: bins with cv >= " + Foam::name(packConcentration_) + " and |sand velocity| <= "
            + Foam::name(packVelocity_) + " m/s, at least " + Foam::name(packLength_)
            + " m long; clog: a pack lasting " + Foam::name(clogDuration_) + " s");
        writeHeader(os, "state: 0 undecided, 1 flowing, 2 intermittent, 3 clogged, 4 stopped");
        os  << "# time\tfront\ttravelled\tsand\tN\tpacks\tpackFrom\tpackTo\tpackAge\tstate" << endl;
        OFstream& ps = packsFile_();
        writeHeader(ps, "Packs (slurryFoam channelFlowState " + this->name()
            + "): released -1 = still there at the end; cvMean over its samples");
        ps  << "# time\treleased\tfrom\tto\tlength\tduration\tcvMean\tclog" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const char* Foam::functionObjects::channelFlowState::stateName(const state s)
{
    switch (s)
    {
        case flowing: return "flowing";
        case intermittent: return "intermittent";
        case clogged: return "clogged";
        case stopped: return "stopped";
        default: return "undecided";
    }
}


bool Foam::functionObjects::channelFlowState::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    slurry::checkedDict cd(dict);
    for (const word& key : slurry::functionObjectKeywords()) cd.allow(key);
    bins_.read(cd, mesh_);
    const scalar start = time_.startTime().value();
    const scalar span = max(time_.endTime().value() - start, SMALL);
    packConcentration_ = cd.number
    (
        "packConcentration", 0.25, {0, 1, true, true},
        "cv of a pack: sphere volume / bin volume"
    );
    packVelocity_ = cd.number
    (
        "packVelocity", 0.05, {0, GREAT, false, true},
        "m/s, the sand speed at most in a pack"
    );
    // A pack longer than the binned channel is never found: no pack, no
    // clog, in silence
    packLength_ = cd.number
    (
        "packLength", 0, {0, bins_.sMax() - bins_.sMin(), false, false},
        "m, the shortest pack, at most the channel's length along direction"
    );
    clogDuration_ = cd.number
    (
        "clogDuration", 0.1*span, {0, GREAT, true, true}, "s, a pack lasting this long is a clog"
    );
    averagingWindow_ = cd.number
    (
        "averagingWindow", 0.1*span, {0, GREAT, true, true}, "s, the steady test's window"
    );
    steadyTolerance_ = cd.number
    (
        "steadyTolerance", 0.02, {0, 1, true, false}, "relative difference of two windows"
    );
    projectDrift_ = cd.onOff("projectDrift", true);
    startupTime_ = cd.number("startupTime", start, {0, GREAT, false, true}, "s, no window before");
    cd.checkUnknown();
    windowStart_ = startupTime_;
    warnUndecidable(dict);
    return true;
}


void Foam::functionObjects::channelFlowState::warnUndecidable(const dictionary& dict) const
{
    // Legal (a short run of a long case), but the state would stay
    // undecided, or no clog be found, without a word until the end
    const scalar start = time_.startTime().value();
    const scalar end = time_.endTime().value();
    // Two windows to compare, and a third for the drift (projectDrift)
    const label windows = projectDrift_ ? 3 : 2;
    const scalar need = max(startupTime_, start) + windows*averagingWindow_;
    const scalar room = end - max(startupTime_, start);
    if (room <= 0)
    {
        IOWarningInFunction(dict)
            << type() << ' ' << name() << " in " << dict.name() << ": startupTime "
            << startupTime_ << " s is not before endTime " << end << " s: no averagingWindow"
            << " ends in this run, and the state stays undecided (clogs are still found)."
            << " For a state: startupTime at most endTime - " << windows
            << " x averagingWindow = " << end - windows*averagingWindow_
            << " s, or a later endTime" << endl;
    }
    else if (need > end + timeTol*max(mag(end), averagingWindow_))
    {
        IOWarningInFunction(dict)
            << type() << ' ' << name() << " in " << dict.name() << ": startupTime "
            << startupTime_ << " s + " << windows << " x averagingWindow " << averagingWindow_
            << " s = " << need << " s is beyond endTime " << end << " s: the state needs "
            << windows << " whole windows" << (projectDrift_ ? " (projectDrift)" : "")
            << " and stays undecided in this run (clogs are still found). For a state: "
            << "averagingWindow at most (endTime - max(startupTime, startTime))/" << windows
            << " = " << room/windows << " s, or a later endTime"
            << endl;
    }
    if (clogDuration_ > end - start + timeTol*max(mag(end), clogDuration_))
    {
        IOWarningInFunction(dict)
            << type() << ' ' << name() << " in " << dict.name() << ": clogDuration "
            << clogDuration_ << " s is longer than the run (startTime " << start
            << " s to endTime " << end << " s): no pack can last it, so no clog and no front"
            << " stall can be found in this run. For them: clogDuration at most "
            << end - start << " s, or a later endTime" << endl;
    }
}


Foam::List<Foam::labelPair>
Foam::functionObjects::channelFlowState::findPacks
(
    const slurry::channelBins::sample& p
) const
{
    DynamicList<labelPair> found;
    const label n = bins_.nBins();
    label first = -1;
    for (label b = 0; b <= n; ++b)
    {
        const bool dense = b < n && p.cv[b] >= packConcentration_
            && mag(p.velocity[b]) <= packVelocity_;
        if (dense && first < 0) first = b;
        if (!dense && first >= 0)
        {
            if ((b - first)*bins_.binWidth() >= packLength_*(1 - timeTol))
            {
                found.append(labelPair(first, b - 1));
            }
            first = -1;
        }
    }
    return List<labelPair>(found);
}


void Foam::functionObjects::channelFlowState::trackPacks
(
    const slurry::channelBins::sample& p,
    const scalar t
)
{
    const List<labelPair> now(findPacks(p));
    // (a List of the size: GCC 12 warns of a negative size it cannot rule out)
    std::vector<bool> matched(packs_.size(), false);
    DynamicList<pack> next;
    for (const labelPair& r : now)
    {
        scalar cvMean = 0;
        for (label b = r.first(); b <= r.second(); ++b) cvMean += p.cv[b];
        cvMean /= r.second() - r.first() + 1;
        label k = -1;
        forAll(packs_, j)
        {
            if (!matched[j] && packs_[j].first <= r.second() && r.first() <= packs_[j].last)
            {
                k = j;
                break;
            }
        }
        if (k >= 0)
        {
            matched[k] = true;
            pack q(packs_[k]);
            q.first = r.first();
            q.last = r.second();
            q.seen = t;
            q.cvSum += cvMean;
            ++q.samples;
            next.append(q);
        }
        else
        {
            next.append(pack{r.first(), r.second(), t, t, cvMean, 1, false});
            ++formed_;
            lastEvent_ = t;
        }
    }
    forAll(packs_, j)
    {
        if (!matched[j])
        {
            writePack(packs_[j], t);
            ++released_;
            lastEvent_ = t;
        }
    }
    packs_ = next;

    // Clogs: packs that have lasted clogDuration; the clog now is the oldest
    clogNow_ = false;
    for (pack& q : packs_)
    {
        if (t - q.formed < clogDuration_*(1 - timeTol)) continue;
        if (!q.clog)
        {
            q.clog = true;
            if (!clogSeen_) firstClog_ = q;
            clogSeen_ = true;
            Info<< type() << ' ' << name() << ": clog at t = " << t << " s: x "
                << bins_.sMin() + q.first*bins_.binWidth() << " to "
                << bins_.sMin() + (q.last + 1)*bins_.binWidth() << " m, a pack since t = "
                << q.formed << " s" << nl << endl;
        }
        if (!clogNow_ || q.formed < clog_.formed) clog_ = q;
        clogNow_ = true;
    }
}


void Foam::functionObjects::channelFlowState::trackFront
(
    const slurry::channelBins::sample& p,
    const scalar t
)
{
    sand_ = p.meanVelocity;
    if (!p.n) return;
    const scalar ds = bins_.binWidth();
    front_ = p.front;
    travelled_ = max(travelled_, front_ - bins_.sMin());
    const bool atOutlet = front_ >= bins_.sMax() - 2*ds;
    if (atOutlet && arrival_ < 0) arrival_ = t;
    if (frontMarkTime_ < 0 || atOutlet || front_ > frontMark_ + ds)
    {
        if (frontStalled_)
        {
            ++restarts_;
            lastEvent_ = t;
        }
        frontStalled_ = false;
        frontMark_ = front_;
        frontMarkTime_ = t;
    }
    else if (!frontStalled_ && t - frontMarkTime_ >= clogDuration_*(1 - timeTol))
    {
        frontStalled_ = true;
        lastEvent_ = t;
    }
}


void Foam::functionObjects::channelFlowState::updateWindows
(
    const slurry::channelBins::sample& p,
    const scalar t
)
{
    if (t < startupTime_*(1 - timeTol)) return;
    if (p.n)
    {
        windowSum_ += p.meanVelocity;
        ++windowN_;
    }
    if (t >= windowStart_ + averagingWindow_*(1 - timeTol))
    {
        if (windowN_) windows_.append(windowSum_/windowN_);
        windowStart_ += averagingWindow_*max(1.0, std::floor((t - windowStart_)/averagingWindow_ + timeTol));
        windowSum_ = 0;
        windowN_ = 0;
    }
}


Foam::functionObjects::channelFlowState::state
Foam::functionObjects::channelFlowState::classify() const
{
    if (clogNow_) return clogged;
    const label n = windows_.size();
    if (n < 2) return undecided;
    const scalar a = windows_[n - 2], b = windows_[n - 1];
    if (mag(b) <= packVelocity_) return stopped;
    const slurry::windowTrendResult trend = slurry::windowTrend
    (
        n >= 3 ? windows_[n - 3] : 0, n >= 3, a, b, steadyTolerance_, projectDrift_
    );
    const bool quiet = packs_.empty() && !frontStalled_
        && lastEvent_ < windowStart_ - 2*averagingWindow_;
    // Two close windows and nothing else yet: the drift needs a third
    if (quiet && trend.close && projectDrift_ && n < 3) return undecided;
    return trend.steady && quiet ? flowing : intermittent;
}


void Foam::functionObjects::channelFlowState::writePack(const pack& k, const scalar released)
{
    if (!packsFile_.valid()) return;
    const scalar from = bins_.sMin() + k.first*bins_.binWidth();
    const scalar to = bins_.sMin() + (k.last + 1)*bins_.binWidth();
    const scalar until = released < 0 ? time_.value() : released;
    OFstream& ps = packsFile_();
    ps  << k.formed << tab << released << tab << from << tab << to << tab << to - from
        << tab << until - k.formed << tab << k.cvSum/max(k.samples, 1) << tab << label(k.clog)
        << endl;
}


Foam::string Foam::functionObjects::channelFlowState::summary() const
{
    const scalar ds = bins_.binWidth();
    OStringStream os;
    OStringStream where;
    os.precision(4);
    where.precision(4);
    if (arrival_ >= 0) where << "the front reached the outlet at t = " << arrival_ << " s";
    else where << "the front at x = " << front_ << " m";
    where << "; the sand travelled " << travelled_ << " m";
    const label n = windows_.size();
    os  << stateName(state_) << ": ";
    switch (state_)
    {
        case clogged:
            os  << "sand stopped over x = " << bins_.sMin() + clog_.first*ds << " to "
                << bins_.sMin() + (clog_.last + 1)*ds << " m ("
                << (clog_.last - clog_.first + 1)*ds << " m, cv "
                << clog_.cvSum/max(clog_.samples, 1) << ") from t = " << clog_.formed << " s";
            break;
        case flowing:
            os  << "sand at " << windows_[n - 1] << " m/s, steady within " << steadyTolerance_
                << " over two " << averagingWindow_ << " s windows"
                << (projectDrift_ ? ", the drift projected" : "");
            break;
        case intermittent:
            os  << "sand moving but not steady (the last two " << averagingWindow_
                << " s windows " << windows_[n - 2] << ", " << windows_[n - 1] << " m/s), "
                << formed_ << " packs formed, " << released_ << " released, " << restarts_
                << " front restarts" << (frontStalled_ ? ", the front stalled now" : "");
            break;
        case stopped:
            os  << "sand slower than " << packVelocity_ << " m/s over the last "
                << averagingWindow_ << " s window, no pack";
            break;
        default:
            os  << "fewer than " << (projectDrift_ ? "three " : "two ") << averagingWindow_
                << " s windows after t = "
                << startupTime_ << " s (sand at " << sand_ << " m/s)";
            break;
    }
    os  << "; " << where.str().c_str();
    if (clogSeen_ && state_ != clogged)
    {
        os  << "; a clog at x = " << bins_.sMin() + firstClog_.first*ds << " to "
            << bins_.sMin() + (firstClog_.last + 1)*ds << " m from t = " << firstClog_.formed
            << " s released";
    }
    return os.str();
}


void Foam::functionObjects::channelFlowState::writeFlowState() const
{
    if (!Pstream::master() || !writeToFile() || stateFile_.empty()) return;
    const scalar ds = bins_.binWidth();
    const pack& c = clogNow_ ? clog_ : firstClog_;
    const bool any = clogNow_ || clogSeen_;
    OFstream os(stateFile_);
    os  << "FoamFile { version 2.0; format ascii; class dictionary; object flowState; }" << nl
        << "// The flow state of the run (slurryFoam channelFlowState " << name()
        << "), rewritten at every write and at the end" << nl;
    os.writeEntry("time", time_.value());
    os.writeEntry("state", word(stateName(state_)));
    os.writeEntry("front", front_);
    os.writeEntry("travelled", travelled_);
    os.writeEntry("frontAtOutlet", arrival_);
    os.writeEntry("sand", sand_);
    os.writeEntry("averagingWindow", averagingWindow_);
    os.writeEntry("windowMeans", scalarList(windows_));
    os.writeEntry("packsNow", packs_.size());
    os.writeEntry("packsFormed", formed_);
    os.writeEntry("packsReleased", released_);
    os.writeEntry("frontRestarts", restarts_);
    os.writeEntry("frontStalled", Switch(frontStalled_));
    os.writeEntry("clogNow", Switch(clogNow_));
    os.writeEntry("clogFormed", any ? c.formed : -1);
    os.writeEntry("clogFrom", any ? bins_.sMin() + c.first*ds : -1);
    os.writeEntry("clogTo", any ? bins_.sMin() + (c.last + 1)*ds : -1);
    os.writeEntry("clogLength", any ? (c.last - c.first + 1)*ds : -1);
    os.writeEntry("summary", string(summary()));
}


bool Foam::functionObjects::channelFlowState::write()
{
    if (!foundObject<slurry::demCloud>("particles")) return true;
    const slurry::channelBins::sample p
    (
        bins_.measure(lookupObject<slurry::demCloud>("particles"))
    );
    if (!Pstream::master()) return true;
    const scalar t = time_.value();
    trackFront(p, t);
    trackPacks(p, t);
    updateWindows(p, t);
    state_ = classify();

    if (writeToFile())
    {
        const pack* oldest = nullptr;
        for (const pack& q : packs_) if (!oldest || q.formed < oldest->formed) oldest = &q;
        const scalar ds = bins_.binWidth();
        OFstream& os = file();
        writeCurrentTime(os);
        os  << tab << front_ << tab << travelled_ << tab << sand_ << tab << p.n << tab
            << packs_.size() << tab
            << (oldest ? bins_.sMin() + oldest->first*ds : 0) << tab
            << (oldest ? bins_.sMin() + (oldest->last + 1)*ds : 0) << tab
            << (oldest ? t - oldest->formed : 0) << tab << label(state_) << endl;
        writeFlowState();
    }
    if (log)
    {
        Info<< type() << ' ' << name() << ": " << stateName(state_) << ", front " << front_
            << " m, " << packs_.size() << " packs" << nl << endl;
    }
    return true;
}


bool Foam::functionObjects::channelFlowState::end()
{
    if (ended_) return true;
    ended_ = true;
    if (Pstream::master())
    {
        for (const pack& q : packs_) writePack(q, -1);
        writeFlowState();
    }
    Info<< type() << ' ' << name() << ": " << summary().c_str() << nl << endl;
    return true;
}
