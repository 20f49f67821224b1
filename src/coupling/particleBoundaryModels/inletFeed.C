/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "inletFeed.H"
#include "demSettings.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"
#include "volFields.H"
#include "ListListOps.H"
#include "OStringStream.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <numeric>

namespace Foam
{
namespace slurry
{
namespace particleBoundaryModels
{
    defineTypeNameAndDebug(inletFeed, 0);
    addToRunTimeSelectionTable(particleBoundaryModel, inletFeed, dictionary);
}
}
}


namespace
{
Foam::scalar grainVolume(Foam::scalar d)
{
    return Foam::constant::mathematical::pi/6.0*d*d*d;
}

const Foam::dictionary& diameterDict(const Foam::dictionary& coeffs)
{
    if (!coeffs.isDict("diameter"))
    {
        FatalIOErrorInFunction(coeffs)
            << "missing sub-dictionary diameter in " << coeffs.name()
            << " (the fed grains' sizes, as in seedParticlesDict: diameter { type fixed;"
            << " value 0.6e-3; }; valid types fixed, uniform, normal)"
            << Foam::exit(Foam::FatalIOError);
    }
    return coeffs.subDict("diameter");
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleBoundaryModels::inletFeed::inletFeed
(
    const dictionary& coeffs, const dictionary&, const fvMesh& mesh
)
:
    particleBoundaryModel(coeffs, mesh),
    inletPatch_(-1),
    concentration_(0),
    startTime_(0),
    givenVelocity_(coeffs.found("velocity")),
    velocity_(Zero),
    diameter_(diameterDict(coeffs)),
    seed_(1),
    insertionLength_(0),
    maxAttempts_(100),
    setVolume_(0),
    inflowVolume_(0),
    fedVolume_(0),
    pendingVolume_(0),
    nextDiameter_(0),
    blockedSteps_(0),
    lastFed_(0),
    lastInflow_(0),
    lastRamp_(0)
{
    checkKeywords(coeffs, {"inletPatch", "concentration", "startTime", "ramp", "rampCoeffs",
        "velocity", "diameter", "seed", "insertionLength", "maxAttempts"});
    inletPatch_ = findPatch(coeffs, "inletPatch", "inlet");
    concentration_ = readRequiredScalar(coeffs, "concentration", 0, 0.6, true, false,
        "volumetric concentration of the incoming slurry; 2D: sphere volume over slab volume");
    startTime_ = readScalar(coeffs, "startTime", 0, 0, GREAT, false, false, "s, the feed starts then");
    if (coeffs.found("ramp"))
    {
        ramp_ = Function1<scalar>::New("ramp", coeffs);
    }
    if (givenVelocity_)
    {
        velocity_ = coeffs.get<vector>("velocity");
    }
    seed_ = label(readScalar(coeffs, "seed", 1, 0, labelMax/2, false, false, "random seed"));
    insertionLength_ = readScalar(coeffs, "insertionLength", 2*diameter_.maxDiameter(), 0, GREAT,
        true, false, "m, depth of the insertion zone behind the inlet");
    maxAttempts_ = label(readScalar(coeffs, "maxAttempts", 100, 1, 1e6, false, false,
        "positions tried per grain and step"));

    gatherInlet();
    if (givenVelocity_)
    {
        const scalar Q = sum(faceInflow());
        if (!(Q > 0))
        {
            FatalIOErrorInFunction(coeffs)
                << "keyword velocity " << velocity_ << " in " << coeffs.name()
                << " gives an inflow " << Q << " m3/s through patch "
                << mesh_.boundaryMesh()[inletPatch_].name() << ": valid, a velocity into the"
                << " mesh there (-velocity.Sf > 0)" << exit(FatalIOError);
        }
    }
    Random rnd(seed_);
    nextDiameter_ = diameter_.sample(rnd);

    Info<< "particleBoundaryModel feed: cv " << concentration_ << " of the incoming slurry"
        << " (sphere volume over " << (mesh_.nSolutionD() == 2 ? "slab" : "mixture")
        << " volume) through patch " << mesh_.boundaryMesh()[inletPatch_].name()
        << " from t = " << startTime_ << " s" << (ramp_.valid() ? ", ramp " + ramp_->type() : word())
        << ", velocity " << (givenVelocity_ ? "given" : "of the fluid") << ", diameter "
        << diameter_.description().c_str() << ", insertion zone " << insertionLength_
        << " m deep, seed " << seed_ << nl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleBoundaryModels::inletFeed::gatherInlet()
{
    const polyPatch& pp = mesh_.boundaryMesh()[inletPatch_];
    const label nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
    List<pointField> centres(nProcs);
    List<vectorField> areas(nProcs);
    List<List<pointField>> points(nProcs);
    centres[me] = pp.faceCentres();
    areas[me] = pp.faceAreas();
    points[me].setSize(pp.size());
    forAll(pp, facei) points[me][facei] = pp[facei].points(mesh_.points());
    Pstream::gatherList(centres); Pstream::scatterList(centres);
    Pstream::gatherList(areas); Pstream::scatterList(areas);
    Pstream::gatherList(points); Pstream::scatterList(points);

    // All faces, sorted by centre (x, then y, then z)
    DynamicList<point> c;
    DynamicList<label> proc, local;
    forAll(centres, p)
    {
        forAll(centres[p], i)
        {
            c.append(centres[p][i]);
            proc.append(p);
            local.append(i);
        }
    }
    labelList order(identity(c.size()));
    std::stable_sort(order.begin(), order.end(), [&c](label i, label j)
    {
        for (direction k = 0; k < 3; ++k)
        {
            if (c[i][k] != c[j][k]) return c[i][k] < c[j][k];
        }
        return false;
    });
    if (order.empty())
    {
        FatalIOErrorInFunction(coeffs_)
            << "inletPatch " << pp.name() << " has no faces" << exit(FatalIOError);
    }
    faceAreas_.setSize(order.size());
    faceProc_.setSize(order.size());
    faceLocal_.setSize(order.size());
    DynamicList<triangle> tris;
    forAll(order, k)
    {
        const label p = proc[order[k]], i = local[order[k]];
        faceAreas_[k] = areas[p][i];
        faceProc_[k] = p;
        faceLocal_[k] = i;
        const vector n = areas[p][i]/mag(areas[p][i]);
        const pointField& pts = points[p][i];
        const point& fc = centres[p][i];
        forAll(pts, j)
        {
            const point& a = pts[j];
            const point& b = pts[(j + 1) % pts.size()];
            const scalar A = 0.5*mag((a - fc) ^ (b - fc));
            if (A > 0) tris.append({fc, a, b, A, n, k});
        }
    }
    triangles_.transfer(tris);
}


Foam::scalarField
Foam::slurry::particleBoundaryModels::inletFeed::faceInflow() const
{
    scalarField q(faceAreas_.size(), 0);
    if (givenVelocity_)
    {
        forAll(q, k) q[k] = -(velocity_ & faceAreas_[k]);
        return q;
    }
    // phi of this processor's faces, to all processors
    const surfaceScalarField& phi = mesh_.lookupObject<surfaceScalarField>("phi");
    const scalarField& phip = phi.boundaryField()[inletPatch_];
    List<scalarField> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = -phip;
    Pstream::gatherList(all); Pstream::scatterList(all);
    forAll(q, k) q[k] = all[faceProc_[k]][faceLocal_[k]];
    return q;
}


Foam::point Foam::slurry::particleBoundaryModels::inletFeed::candidate
(
    Random& rnd, const scalarField& cdf, scalar r
) const
{
    // A face by the cdf, a triangle of it by area, a point uniform on it
    const scalar u = rnd.sample01<scalar>()*cdf.last();
    const label f = label(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
    const label face = min(f, cdf.size() - 1);
    scalar faceArea = 0;
    for (const triangle& t : triangles_) if (t.face == face) faceArea += t.area;
    scalar s = rnd.sample01<scalar>()*faceArea;
    const triangle* tri = nullptr;
    for (const triangle& t : triangles_)
    {
        if (t.face != face) continue;
        tri = &t;
        if (s < t.area) break;
        s -= t.area;
    }
    scalar b1 = rnd.sample01<scalar>(), b2 = rnd.sample01<scalar>();
    if (b1 + b2 > 1)
    {
        b1 = 1 - b1;
        b2 = 1 - b2;
    }
    const scalar depth = rnd.sample01<scalar>();
    const point onFace = tri->a + b1*(tri->b - tri->a) + b2*(tri->c - tri->a);
    return onFace - (r + depth*insertionLength_)*tri->normal;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::particleBoundaryModels::inletFeed::inject(cloudAccess& cloud)
{
    lastFed_ = 0;
    lastInflow_ = 0;
    lastRamp_ = 0;
    const Time& time = mesh_.time();
    const scalar t = time.value();
    const scalar dt = time.deltaTValue();
    if (t <= startTime_ + 1e-9*dt) return;
    const scalar dtFed = min(dt, t - startTime_);

    lastRamp_ = ramp_.valid() ? ramp_->value(t) : 1;
    if (!(lastRamp_ >= 0 && lastRamp_ <= 1))
    {
        FatalIOErrorInFunction(coeffs_)
            << "keyword ramp in " << coeffs_.name() << " is " << lastRamp_ << " at time "
            << time.timeName() << ": valid [0, 1] (a fraction of concentration "
            << concentration_ << ")" << exit(FatalIOError);
    }
    const scalarField q(faceInflow());
    // Faces by inflow (by area with velocity given: the same), no outflow
    scalarField cdf(q.size());
    scalar Q = 0;
    forAll(q, k)
    {
        Q += max(q[k], scalar(0));
        cdf[k] = Q;
    }
    lastInflow_ = Q;
    if (!(Q > 0)) return;
    const scalar due = concentration_*lastRamp_*Q*dtFed;
    setVolume_ += due;
    inflowVolume_ += Q*dtFed;
    pendingVolume_ += due;

    // The same numbers on every processor, and again after a restart
    Random rnd(seed_ + time.timeIndex());
    const bool par = cloud.parallel();
    const label me = Pstream::myProcNo();
    const label dim = cloud.dimension();
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    while (pendingVolume_ >= 0.5*grainVolume(nextDiameter_))
    {
        const scalar r = 0.5*nextDiameter_;
        label placedBy = labelMax;
        point x(Zero);
        label celli = -1;
        for (label attempt = 0; attempt < maxAttempts_ && placedBy == labelMax; ++attempt)
        {
            x = candidate(rnd, cdf, r);
            if (dim == 2) x.z() = cloud.zMid();
            celli = cloud.locate(x);
            const bool free = celli >= 0 && cloud.wallDistance(x) >= r
                && !cloud.overlapsParticle(x, r, par);
            placedBy = free ? me : labelMax;
            if (par) reduce(placedBy, minOp<label>());
        }
        if (placedBy == labelMax)
        {
            ++blockedSteps_;
            break;
        }
        const label id = cloud.newId();
        if (placedBy == me)
        {
            cloud.addParticle(id, x, givenVelocity_ ? velocity_ : U[celli], r);
            ++nInjected_;
        }
        ++lastFed_;
        const scalar V = grainVolume(nextDiameter_);
        pendingVolume_ -= V;
        fedVolume_ += V;
        nextDiameter_ = diameter_.sample(rnd);
    }
}


void Foam::slurry::particleBoundaryModels::inletFeed::readState
(
    const dictionary& file, bool master
)
{
    const dictionary stats(file.subOrEmptyDict("statistics"));
    nInjected_ = master ? stats.getOrDefault<label>("fed", 0) : 0;
    if (!file.found("feedState")) return;
    const dictionary& s = file.subDict("feedState");
    setVolume_ = s.get<scalar>("setVolume");
    inflowVolume_ = s.get<scalar>("inflowVolume");
    fedVolume_ = s.get<scalar>("fedVolume");
    pendingVolume_ = s.get<scalar>("pendingVolume");
    nextDiameter_ = s.get<scalar>("nextDiameter");
    blockedSteps_ = s.get<label>("blockedSteps");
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
    return os.str();
}
