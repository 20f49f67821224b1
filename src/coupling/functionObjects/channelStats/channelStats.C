/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "channelStats.H"
#include "windowTrend.H"
#include "demCloud.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "ListListOps.H"
#include "OStringStream.H"
#include "functionObjectKeywords.H"
#include "checkedDict.H"
#include "channelBins.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(channelStats, 0);
    addToRunTimeSelectionTable(functionObject, channelStats, dictionary);
}
}

namespace
{

// Every processor's list, concatenated on the master (empty elsewhere)
template<class T>
Foam::List<T> gatherOnMaster(const Foam::List<T>& local)
{
    using namespace Foam;
    List<List<T>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    Pstream::gatherList(all);
    if (!Pstream::master()) return List<T>();
    return ListListOps::combine<List<T>>(all, accessOp<List<T>>());
}


} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::channelStats::setGeometry
(
    const dictionary& dict
)
{
    const boundBox& bb = mesh_.bounds();
    sMin_ = GREAT;
    sMax_ = -GREAT;
    const pointField corners(bb.points());
    for (const point& p : corners)
    {
        sMin_ = min(sMin_, p & direction_);
        sMax_ = max(sMax_, p & direction_);
    }

    boundBox clipped(window_);
    clipped.min() = max(clipped.min(), bb.min());
    clipped.max() = min(clipped.max(), bb.max());
    const vector span = clipped.span();
    if (cmptMin(span) <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "channelStats " << name() << ": window " << window_
            << " does not overlap the mesh " << bb << exit(FatalIOError);
    }
    windowVolume_ = span.x()*span.y()*span.z();

    // 2D: one empty direction; the plane area is the volume over the depth
    twoD_ = (mesh_.nSolutionD() == 2);
    windowArea_ = 0;
    if (twoD_)
    {
        const Vector<label>& solD = mesh_.solutionD();
        for (direction i = 0; i < vector::nComponents; ++i)
        {
            if (solD[i] < 0) windowArea_ = windowVolume_/span[i];
        }
    }
}


void Foam::functionObjects::channelStats::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Channel statistics (slurryFoam channelStats)");
    writeHeader(os, "direction " + Foam::name(direction_));
    {
        OStringStream w;
        w << "window " << window_ << ", volume " << windowVolume_ << " m3";
        if (twoD_) w << ", area " << windowArea_ << " m2";
        writeHeader(os, w.str());
    }
    writeHeader(os, "section at " + Foam::name(section_) + " m along direction");
    writeHeader
    (
        os,
        "sand: mean particle velocity in the window; fluid: sum(eps U V)/sum(eps V);"
        " cv: sphere volume/window volume (2D slab convention); area: 2D area fraction"
    );
    writeHeader(os, "volumeFlux [m3/s], particleFlux [1/s]: sand through the section, averaged since the previous line");
    writeCommented(os, "time");
    for
    (
        const char* col
      : {
            "sand", "fluid", "ratio", "N", "cv", "area", "volumeFlux",
            "particleFlux", "pp", "pw", "left", "recycled"
        }
    )
    {
        if (!twoD_ && word(col) == "area") continue;
        writeTabbed(os, col);
    }
    os << endl;
}


Foam::scalar Foam::functionObjects::channelStats::measure
(
    const pointField& x,
    const vectorField& v,
    const scalarField& r,
    const labelList& ids,
    const bool havePrev
)
{
    const scalar period = sMax_ - sMin_;
    scalar sumV = 0, sumVolume = 0, sumArea = 0, stepVolume = 0;
    nWindow_ = 0;

    forAll(x, i)
    {
        const scalar volume = 4.0/3.0*constant::mathematical::pi*pow3(r[i]);
        if (window_.contains(x[i]))
        {
            ++nWindow_;
            sumV += v[i] & direction_;
            sumVolume += volume;
            sumArea += constant::mathematical::pi*sqr(r[i]);
        }

        // Signed crossings of the section (and its periodic images)
        const scalar s = x[i] & direction_;
        const auto iter = lastS_.cfind(ids[i]);
        if (havePrev && iter.found())
        {
            const scalar s0 = *iter;
            scalar ds = s - s0;
            ds -= period*std::round(ds/period);
            const scalar n =
                std::floor((s0 + ds - section_)/period)
              - std::floor((s0 - section_)/period);
            crossings_ += n;
            crossedVolume_ += n*volume;
            stepVolume += n*volume;
        }
        lastS_.set(ids[i], s);
    }

    sandVelocity_ = nWindow_ ? sumV/nWindow_ : 0;
    cv_ = sumVolume/windowVolume_;
    areaFraction_ = twoD_ ? sumArea/windowArea_ : 0;
    return stepVolume;
}


Foam::Tuple2<Foam::scalar, Foam::point>
Foam::functionObjects::channelStats::densestWindowCell() const
{
    Tuple2<scalar, point> best(-1, point::zero);
    if (mesh_.foundObject<volScalarField>("porosity"))
    {
        const volScalarField& eps = mesh_.lookupObject<volScalarField>("porosity");
        const vectorField& C = mesh_.C().primitiveField();
        forAll(C, celli)
        {
            if (window_.contains(C[celli]) && 1 - eps[celli] > best.first())
            {
                best = Tuple2<scalar, point>(1 - eps[celli], C[celli]);
            }
        }
    }
    List<Tuple2<scalar, point>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = best;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    for (const auto& b : all)
    {
        if (b.first() > best.first()) best = b;
    }
    return best;
}


void Foam::functionObjects::channelStats::writeReport
(
    const word& fileName,
    const string& line
) const
{
    if (!Pstream::master() || !writeToFile()) return;
    autoPtr<OFstream> os = createFile(fileName);
    writeHeader(os(), "channelStats " + name() + ": " + fileName);
    os() << line.c_str() << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::channelStats::channelStats
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, name),
    direction_(1, 0, 0),
    window_(mesh_.bounds()),
    section_(0),
    averagingWindow_(0),
    steadyTolerance_(0.02),
    startupTime_(0),
    referenceTime_(0),
    clogFraction_(0.1),
    clogDuration_(0),
    stopAtClog_(false),
    stopAtSteady_(false),
    projectDrift_(true),
    progress_(false),
    nBins_(20),
    sMin_(0), sMax_(0), windowVolume_(0), windowArea_(0), twoD_(false),
    crossings_(0), crossedVolume_(0),
    lastWriteTime_(runTime.value()),
    warnedNoParticles_(false),
    sandVelocity_(0), fluidVelocity_(0), nWindow_(0), cv_(0),
    areaFraction_(0),
    steadyStart_(0), steadySumDt_(0), steadySumSand_(0), steadySumFluid_(0),
    nSteadyWindows_(0), prevSand_(0), prevFluid_(0), prev2Sand_(0),
    prev2Fluid_(0), steadyFound_(false),
    lastDiff_(-1), prevDiff_(-1),
    startClock_(runTime.elapsedClockTime()), startSimTime_(runTime.value()),
    refVolume_(0), refSandSum_(0), refDt_(0), referenceDone_(false),
    referenceFlux_(0), referenceSand_(0), clogFound_(false)
{
    // The file once the keywords are checked: a refused dictionary leaves
    // no empty <name>.dat behind (writeFile's constructor from the
    // dictionary would create it first)
    read(dict);
    if (writeToFile())
    {
        resetFile(name);
        writeFileHeader(file());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::channelStats::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    // Every keyword through checkedDict: ranges, integers, switches, and
    // any other keyword refused with the list of the valid ones
    slurry::checkedDict cd(dict);
    for (const word& key : slurry::functionObjectKeywords()) cd.allow(key);

    // Nonzero and, in 2D, in the mesh's plane: along the empty direction a
    // section is crossed by no grain
    direction_ = slurry::channelBins::readDirection(cd, mesh_);

    window_ = mesh_.bounds();
    if (cd.found("window"))
    {
        slurry::checkedDict w(cd.subDict("window", "the measurement box"));
        const point lo(w.vectorValue("min", window_.min(), GREAT, "lower corner, m"));
        const point hi(w.vectorValue("max", window_.max(), GREAT, "upper corner, m"));
        w.checkUnknown();
        window_ = boundBox(lo, hi);
    }
    setGeometry(dict);

    const scalar endTime = time_.endTime().value();
    const scalar span = max(endTime - time_.startTime().value(), SMALL);
    // A section beyond the mesh is crossed by no grain: a flux of 0 and a
    // clog found in silence
    section_ = cd.number
    (
        "section", 0.5*(sMin_ + sMax_), {sMin_, sMax_, false, false},
        "m along direction, within the mesh"
    );
    averagingWindow_ = cd.number
    (
        "averagingWindow", 0.1*span, {0, GREAT, true, true}, "s, the steady test's window"
    );
    steadyTolerance_ = cd.number
    (
        "steadyTolerance", 0.02, {0, 1, true, false}, "relative difference of two windows"
    );
    startupTime_ = cd.number
    (
        "startupTime", time_.startTime().value(), {0, GREAT, false, true},
        "s, ignored by both detectors before"
    );
    referenceTime_ = cd.number
    (
        "referenceTime", 0.1*span, {0, GREAT, true, true}, "s, the reference flux's window"
    );
    clogFraction_ = cd.number
    (
        "clogFraction", 0.1, {0, 1, true, false}, "a clog: the flux below this of the reference"
    );
    clogDuration_ = cd.number
    (
        "clogDuration", 0.1*span, {0, GREAT, true, true}, "s, a clog lasts this long"
    );
    stopAtClog_ = cd.onOff("stopAtClog", false);
    stopAtSteady_ = cd.onOff("stopAtSteady", false);
    projectDrift_ = cd.onOff("projectDrift", true);
    progress_ = cd.onOff("progress", false);
    nBins_ = cd.integer("nBins", 20, 1, 1000000, "bins along direction for the clog's stretch");
    cd.checkUnknown();
    steadyStart_ = startupTime_;
    warnUndetectable(dict);

    Info<< type() << ' ' << name() << ": window " << window_
        << ", section at " << section_ << " along " << direction_
        << ", averaging window " << averagingWindow_ << " s (tolerance "
        << steadyTolerance_ << "), clog below " << clogFraction_
        << " of the reference flux (" << startupTime_ << " to "
        << startupTime_ + referenceTime_ << " s) for " << clogDuration_
        << " s" << (stopAtClog_ ? ", stop at clog" : "")
        << (stopAtSteady_ ? ", stop at steady state" : "") << nl << endl;
    return true;
}


void Foam::functionObjects::channelStats::warnUndetectable(const dictionary& dict) const
{
    // Legal (a short run of a long case), but the detector would stay
    // silent: no steady state or no clog can be found before endTime
    const scalar end = time_.endTime().value();
    const scalar start = max(startupTime_, time_.startTime().value());
    const scalar tol = 1e-9*max(mag(end), averagingWindow_);
    // Two windows to compare, and a third for the drift (projectDrift)
    const label windows = projectDrift_ ? 3 : 2;
    if (start + windows*averagingWindow_ > end + tol)
    {
        IOWarningInFunction(dict)
            << type() << ' ' << name() << " in " << dict.name() << ": startupTime "
            << startupTime_ << " s + " << windows << " x averagingWindow " << averagingWindow_
            << " s is beyond endTime " << end << " s: the steady state needs " << windows
            << " whole windows" << (projectDrift_ ? " (projectDrift)" : "") << " and cannot be"
            << " found in this run" << (stopAtSteady_ ? " (stopAtSteady will not stop it)" : "")
            << ". For it: averagingWindow at most " << max((end - start)/windows, scalar(0))
            << " s, or a later endTime" << endl;
    }
    if (start + referenceTime_ + clogDuration_ > end + tol)
    {
        IOWarningInFunction(dict)
            << type() << ' ' << name() << " in " << dict.name() << ": startupTime "
            << startupTime_ << " s + referenceTime " << referenceTime_ << " s + clogDuration "
            << clogDuration_ << " s is beyond endTime " << end << " s: no clog can be found in"
            << " this run" << (stopAtClog_ ? " (stopAtClog will not stop it)" : "")
            << ". For it: referenceTime + clogDuration at most " << max(end - start, scalar(0))
            << " s, or a later endTime" << endl;
    }
}


bool Foam::functionObjects::channelStats::execute()
{
    const scalar t = time_.value();
    const scalar dt = time_.deltaTValue();

    // Fluid: porosity-weighted interstitial velocity over the window cells
    {
        const volVectorField& U = lookupObject<volVectorField>("U");
        const scalarField* epsPtr = nullptr;
        if (foundObject<volScalarField>("porosity"))
        {
            epsPtr = &lookupObject<volScalarField>("porosity").primitiveField();
        }
        const vectorField& C = mesh_.C().primitiveField();
        const scalarField& V = mesh_.V();
        scalar sumEpsUV = 0, sumEpsV = 0;
        forAll(C, celli)
        {
            if (!window_.contains(C[celli])) continue;
            const scalar epsV = (epsPtr ? (*epsPtr)[celli] : 1.0)*V[celli];
            sumEpsUV += epsV*(U[celli] & direction_);
            sumEpsV += epsV;
        }
        reduce(sumEpsUV, sumOp<scalar>());
        reduce(sumEpsV, sumOp<scalar>());
        fluidVelocity_ = sumEpsV > 0 ? sumEpsUV/sumEpsV : 0;
    }

    // Sand
    pointField x;
    vectorField v;
    const bool haveCloud = foundObject<slurry::demCloud>("particles");
    if (haveCloud)
    {
        const auto& cloud = lookupObject<slurry::demCloud>("particles");
        x = gatherOnMaster(cloud.positions());
        v = gatherOnMaster(cloud.velocities());
        const scalarField r(gatherOnMaster(cloud.radii()));
        const labelList ids(gatherOnMaster(cloud.ids()));
        scalar stepVolume = 0;
        if (Pstream::master())
        {
            stepVolume = measure(x, v, r, ids, true);
        }
        Pstream::scatter(stepVolume);
        Pstream::scatter(sandVelocity_);
        detectSteady(t, dt);
        detectClog(t, dt, stepVolume, x, v);
    }
    else if (!warnedNoParticles_)
    {
        warnedNoParticles_ = true;
        Info<< type() << ' ' << name() << ": no particles in this case:"
            << " fluid only, clog detection off" << endl;
        detectSteady(t, dt);
    }
    else
    {
        detectSteady(t, dt);
    }

    return true;
}


bool Foam::functionObjects::channelStats::write()
{
    const scalar t = time_.value();
    const scalar interval = t - lastWriteTime_;
    const scalar volumeFlux = interval > 0 ? crossedVolume_/interval : 0;
    const scalar particleFlux = interval > 0 ? crossings_/interval : 0;
    crossedVolume_ = 0;
    crossings_ = 0;
    lastWriteTime_ = t;

    labelPair contacts(0, 0);
    label nLeft = 0, nRecycled = 0;
    if (foundObject<slurry::demCloud>("particles"))
    {
        const auto& cloud = lookupObject<slurry::demCloud>("particles");
        // Per processor in parallel runs: summed (a contact between
        // processors is counted by one of them)
        contacts = cloud.contactCounts();
        nLeft = returnReduce(cloud.nLeft(), sumOp<label>());
        nRecycled = returnReduce(cloud.nRecycled(), sumOp<label>());
        reduce(contacts.first(), sumOp<label>());
        reduce(contacts.second(), sumOp<label>());
    }
    const scalar ratio =
        mag(fluidVelocity_) > VSMALL ? sandVelocity_/fluidVelocity_ : 0;

    if (Pstream::master() && writeToFile())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        os  << tab << sandVelocity_ << tab << fluidVelocity_ << tab << ratio
            << tab << nWindow_ << tab << cv_;
        if (twoD_) os << tab << areaFraction_;
        os  << tab << volumeFlux << tab << particleFlux
            << tab << contacts.first() << tab << contacts.second()
            << tab << nLeft << tab << nRecycled << endl;
    }
    if (log)
    {
        Info<< type() << ' ' << name() << ": sand " << sandVelocity_
            << " fluid " << fluidVelocity_ << " ratio " << ratio
            << " N " << nWindow_ << " cv " << cv_ << " sand flux "
            << volumeFlux << " m3/s" << nl << endl;
    }
    if (progress_) reportProgress(t);
    return true;
}


void Foam::functionObjects::channelStats::reportProgress(const scalar t) const
{
    const scalar endTime = time_.endTime().value();
    const scalar wall = time_.elapsedClockTime() - startClock_;
    const scalar simulated = t - startSimTime_;
    const scalar wallPerSim = simulated > 0 ? wall/simulated : 0;

    // Simulated time still needed: to endTime, or, once two window
    // differences shrink, the windows a geometric decrease still needs
    scalar simLeft = endTime - t;
    bool extrapolated = false;
    // The difference the test needs: steadyTolerance, and with
    // projectDrift small enough that its continuation q d/(1 - q) is too
    const scalar q = prevDiff_ > 0 ? lastDiff_/prevDiff_ : 1;
    const scalar target = projectDrift_ && q > 0
      ? steadyTolerance_*min(scalar(1), (1 - q)/q)
      : steadyTolerance_;
    if (!steadyFound_ && lastDiff_ > target && q < 1 && target > 0)
    {
        const scalar windows = std::ceil(std::log(target/lastDiff_)/std::log(q));
        const scalar nextClose = steadyStart_ + averagingWindow_;
        const scalar toSteady = nextClose - t + (windows - 1)*averagingWindow_;
        extrapolated = toSteady < simLeft;
        simLeft = min(simLeft, toSteady);
    }

    OStringStream line;
    line<< type() << ' ' << name() << " progress: t = " << t << " s of "
        << endTime << ", last window difference ";
    if (lastDiff_ < 0)
    {
        line<< "- (first comparison at t = "
            << (nSteadyWindows_ ? steadyStart_ : startupTime_)
             + (nSteadyWindows_ ? 1 : 2)*averagingWindow_ << " s)";
    }
    else
    {
        line<< 100*lastDiff_ << " % (tolerance " << 100*steadyTolerance_ << " %)";
    }
    line<< ", wall " << label(wall + 0.5) << " s, est. left "
        << label(max(simLeft, scalar(0))*wallPerSim + 0.5) << " s"
        << (extrapolated ? " (to the steady state, extrapolated)" : " (to endTime)");
    Info<< line.str().c_str() << endl;
}


// ************************************************************************* //
