/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "inletFeed.H"
#include "demSettings.H"
#include "checkedDict.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"
#include "volFields.H"
#include "ListListOps.H"
#include "OStringStream.H"
#include "IStringStream.H"
#include "stringOps.H"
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
    packed_(false),
    momentumFromFluid_(false),
    templateLength_(0),
    inward_(Zero),
    across1_(Zero),
    across2_(Zero),
    corner_(Zero),
    area_(0),
    setVolume_(0),
    inflowVolume_(0),
    fedVolume_(0),
    pendingVolume_(0),
    nextDiameter_(0),
    blockedSteps_(0),
    framePhase_(0),
    templateGrains_(0),
    lastFed_(0),
    lastInflow_(0),
    lastRamp_(0)
{
    checkKeywords(coeffs, {"inletPatch", "concentration", "startTime", "ramp", "rampCoeffs",
        "velocity", "diameter", "seed", "insertionLength", "maxAttempts", "placement",
        "templateLength", "momentum"});
    packed_ = readChoice(coeffs, "placement", "random", {"random", "packed"}) == "packed";
    momentumFromFluid_ =
        readChoice(coeffs, "momentum", "added", {"added", "fromFluid"}) == "fromFluid";
    // The keywords of the other placement would be ignored: refused
    for (const word& key : packed_ ? wordList{"insertionLength", "maxAttempts"} : wordList{"templateLength"})
    {
        if (coeffs.found(key))
        {
            FatalIOErrorInFunction(coeffs)
                << "keyword " << key << " in " << coeffs.name() << " applies to placement "
                << (packed_ ? "random" : "packed") << " only; placement is "
                << (packed_ ? "packed" : "random") << exit(FatalIOError);
        }
    }
    inletPatch_ = findPatch(coeffs, "inletPatch", "inlet", false);
    checkInflow(coeffs, "inletPatch", inletPatch_);
    concentration_ = readRequiredScalar(coeffs, "concentration", 0, 0.6, true, false,
        "volumetric concentration of the incoming slurry; 2D: sphere volume over slab volume");
    startTime_ = readScalar(coeffs, "startTime", 0, 0, GREAT, false, false, "s, the feed starts then");
    if (coeffs.found("ramp"))
    {
        checkRampTokens(coeffs);
        ramp_ = Function1<scalar>::New("ramp", coeffs);
        checkRampValues(coeffs);
    }
    checkedDict cd(coeffs);
    if (givenVelocity_)
    {
        // The limit of the runaway check of a grain (demCloudImpl)
        velocity_ = cd.vectorValue("velocity", Zero, 1e4, "m/s, the fed grains' velocity");
        checkInPlane(coeffs, velocity_);
    }
    seed_ = cd.integer("seed", 1, 0, labelMax/2, "random seed");
    maxAttempts_ = cd.integer("maxAttempts", 100, 1, 1000000, "positions tried per grain and step");
    templateLength_ = readScalar(coeffs, "templateLength", 20*diameter_.maxDiameter(),
        4*diameter_.maxDiameter(), GREAT, false, false,
        "m, least length of the packed template along the flow, 4 largest diameters at least");

    gatherInlet();
    checkGrainsFit(coeffs);
    if (!packed_)
    {
        // The zone must lie in the mesh: a candidate deeper than the mesh
        // is never placed, and the feed would be blocked in silence
        const scalar room = depthBehindInlet() - diameter_.maxDiameter();
        insertionLength_ = cd.number
        (
            "insertionLength", min(2*diameter_.maxDiameter(), room), {0, max(room, SMALL), true, false},
            "m, depth of the insertion zone behind the inlet: at most the mesh's depth behind"
            " the inlet less the largest diameter; default 2 largest diameters"
        );
        if (!(insertionLength_ > 0))
        {
            FatalIOErrorInFunction(coeffs)
                << "the mesh is " << depthBehindInlet() << " m deep behind patch "
                << mesh_.boundaryMesh()[inletPatch_].name() << ", less than the largest fed"
                << " diameter " << diameter_.maxDiameter() << " m (diameter in "
                << coeffs.name() << "): valid, a mesh longer than a grain" << exit(FatalIOError);
        }
    }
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
    if (packed_)
    {
        makeTemplate();
        nextDiameter_ = template_->grains()[0].d;
    }
    else
    {
        Random rnd(seed_);
        nextDiameter_ = diameter_.sample(rnd);
    }

    // A feed that starts at or after endTime feeds nothing in this run
    // (legal: a later restart may go on), said once
    if (mesh_.time().controlDict().getOrDefault<word>("stopAt", "endTime") == "endTime"
     && startTime_ >= mesh_.time().endTime().value())
    {
        WarningInFunction
            << "keyword startTime = " << startTime_ << " in " << coeffs.name() << " is at or after"
            << " endTime " << mesh_.time().endTime().value() << " (" << mesh_.time().controlDict().name()
            << "): this run feeds no sand; valid startTime in [0, endTime) for a feed within it"
            << endl;
    }
    Info<< "particleBoundaryModel feed: cv " << concentration_ << " of the incoming slurry"
        << " (sphere volume over " << (mesh_.nSolutionD() == 2 ? "slab" : "mixture")
        << " volume) through patch " << mesh_.boundaryMesh()[inletPatch_].name()
        << " from t = " << startTime_ << " s";
    // (a string, not a word, would be printed in quotes)
    if (ramp_.valid()) Info<< ", ramp " << ramp_->type().c_str();
    Info<< ", velocity " << (givenVelocity_ ? "given" : "of the fluid") << ", diameter "
        << diameter_.description().c_str();
    if (!packed_) Info<< ", insertion zone " << insertionLength_ << " m deep";
    Info<< ", momentum " << (momentumFromFluid_ ? "from the fluid" : "added");
    Info<< ", seed " << seed_ << nl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::particleBoundaryModels::inletFeed::checkRampTokens
(
    const dictionary& coeffs
) const
{
    // OpenFOAM's Function1 readers stop on nan or inf (a word where a
    // number is due) naming no range, and take 1e999 as inf in silence
    for (const word key : {"ramp", "rampCoeffs"})
    {
        const entry* e = coeffs.findEntry(key, keyType::LITERAL);
        if (!e) continue;
        OStringStream os;
        if (e->isDict()) { os << e->dict(); } else { os << e->stream(); }
        IStringStream is(os.str());
        token tok;
        while (is.good() && !is.read(tok).bad() && tok.good())
        {
            static const wordHashSet notFinite{"nan", "-nan", "inf", "-inf", "infinity"};
            const bool badWord =
                tok.isWord() && notFinite.found(stringOps::lower(tok.wordToken()));
            if (badWord || (tok.isNumber() && !std::isfinite(tok.number())))
            {
                FatalIOErrorInFunction(coeffs)
                    << "keyword " << key << " in " << coeffs.name() << " has the value "
                    << tok << ", not a finite number: valid, a Function1 of time whose"
                    << " values lie in [0, 1] (a fraction of concentration)"
                    << exit(FatalIOError);
            }
        }
    }
    // A ramp of negative or zero duration is 0 or 1 throughout (OpenFOAM
    // takes it): a feed that never starts, in silence
    if (coeffs.isDict("rampCoeffs") && coeffs.subDict("rampCoeffs").found("duration"))
    {
        checkedDict rc(coeffs.subDict("rampCoeffs"));
        rc.number("duration", 1, {0, GREAT, true, false}, "s, the length of the ramp");
    }
}


void Foam::slurry::particleBoundaryModels::inletFeed::checkRampValues
(
    const dictionary& coeffs
) const
{
    // Sampled over the run (a table or a ramp out of [0, 1] at a later
    // time stops now, not hours into the run; inject() checks every step)
    const Time& time = mesh_.time();
    const scalar t0 = max(time.startTime().value(), startTime_);
    const scalar t1 = max(time.endTime().value(), t0);
    const label n = 1000;
    for (label k = 0; k <= n; ++k)
    {
        const scalar t = t0 + (t1 - t0)*k/n;
        const scalar v = ramp_->value(t);
        if (!(v >= 0 && v <= 1))
        {
            FatalIOErrorInFunction(coeffs)
                << "keyword ramp in " << coeffs.name() << " is " << v << " at time " << t
                << " s (sampled over the run, " << t0 << " to " << t1 << " s): valid [0, 1]"
                << " (a fraction of concentration " << concentration_ << ")"
                << exit(FatalIOError);
        }
    }
}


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


Foam::scalar Foam::slurry::particleBoundaryModels::inletFeed::depthBehindInlet() const
{
    const vector inward = -faceAreas_[0]/mag(faceAreas_[0]);
    scalar plane = GREAT;
    for (const triangle& tri : triangles_)
    {
        for (const point& p : {tri.a, tri.b, tri.c}) plane = min(plane, p & inward);
    }
    return gMax(mesh_.points() & inward) - plane;
}


void Foam::slurry::particleBoundaryModels::inletFeed::checkGrainsFit
(
    const dictionary& coeffs
) const
{
    // The inlet's extent across the flow (in a 2D mesh's plane): a grain
    // as wide never finds a place its radius from the walls, and the feed
    // would be blocked at every step
    const vector inward = -faceAreas_[0]/mag(faceAreas_[0]);
    const Vector<label>& D = mesh_.solutionD();
    scalar width = GREAT;
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        if (D[k] < 0) continue;
        vector e(Zero);
        e[k] = 1;
        e -= (e & inward)*inward;
        if (mag(e) < 1e-6) continue;
        e /= mag(e);
        scalar lo = GREAT, hi = -GREAT;
        for (const triangle& tri : triangles_)
        {
            for (const point& p : {tri.a, tri.b, tri.c})
            {
                lo = min(lo, p & e);
                hi = max(hi, p & e);
            }
        }
        width = min(width, hi - lo);
    }
    if (diameter_.maxDiameter() >= width)
    {
        FatalIOErrorInFunction(coeffs)
            << "keyword diameter in " << coeffs.name() << ": the largest fed grain, "
            << diameter_.maxDiameter() << " m, is not narrower than patch "
            << mesh_.boundaryMesh()[inletPatch_].name() << ", " << width << " m across:"
            << " it never finds a place (no grain may be as wide as the channel); valid,"
            << " diameters below " << width << " m" << exit(FatalIOError);
    }
}


void Foam::slurry::particleBoundaryModels::inletFeed::checkInPlane
(
    const dictionary& coeffs, const vector& v
) const
{
    if (mesh_.nSolutionD() != 2) return;
    const Vector<label>& D = mesh_.solutionD();
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        if (D[k] < 0 && v[k] != 0)
        {
            FatalIOErrorInFunction(coeffs)
                << "keyword velocity = " << v << " in " << coeffs.name() << " has a component "
                << v[k] << " m/s along " << vector::componentNames[k] << ", the empty direction"
                << " of this 2D mesh: valid, a velocity in the mesh's plane ("
                << vector::componentNames[k] << " component 0)" << exit(FatalIOError);
        }
    }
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


Foam::label Foam::slurry::particleBoundaryModels::inletFeed::placer
(
    cloudAccess& cloud, const point& x, const scalar r, label& celli
) const
{
    const bool par = cloud.parallel();
    celli = cloud.locate(x);
    const bool free = celli >= 0 && cloud.wallDistance(x) >= r
        && !cloud.overlapsParticle(x, r, par);
    label placedBy = free ? Pstream::myProcNo() : labelMax;
    if (par) reduce(placedBy, minOp<label>());
    return placedBy;
}


void Foam::slurry::particleBoundaryModels::inletFeed::add
(
    cloudAccess& cloud, const label placedBy, const point& x, const label celli,
    const scalar d
)
{
    const label id = cloud.newId();
    if (placedBy == Pstream::myProcNo())
    {
        const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
        const vector v(givenVelocity_ ? velocity_ : U[celli]);
        cloud.addParticle(id, x, v, 0.5*d);
        if (momentumFromFluid_)
        {
            cloud.takeFromFluid(celli, cloud.particleDensity()*grainVolume(d)*v);
        }
        ++nInjected_;
    }
    ++lastFed_;
    const scalar V = grainVolume(d);
    pendingVolume_ -= V;
    fedVolume_ += V;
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
    if (packed_)
    {
        // (due/(cv A): the template moves at ramp x the mixture's speed)
        injectPacked(cloud, lastRamp_*Q*dtFed/area_);
        return;
    }

    // The same numbers on every processor, and again after a restart
    Random rnd(seed_ + time.timeIndex());
    const label dim = cloud.dimension();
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
            placedBy = placer(cloud, x, r, celli);
        }
        if (placedBy == labelMax)
        {
            ++blockedSteps_;
            break;
        }
        add(cloud, placedBy, x, celli, nextDiameter_);
        nextDiameter_ = diameter_.sample(rnd);
    }
}


// ************************************************************************* //
