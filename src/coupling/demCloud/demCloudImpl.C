/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demCloudImpl.H"
#include "checkedDict.H"
#include "parallelStop.H"
#include "fvc.H"
#include "interpolation.H"
#include "interpolationCellPoint.H"
#include "channelWalls.H"
#include "polyMeshTetDecomposition.H"
#include "wallPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "ListListOps.H"
#include "emptyPolyPatch.H"
#include "uniformDimensionedFields.H"
#include "zeroGradientFvPatchFields.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <array>
#include <cmath>

#include "slurryDem/contact/ContactSchema.hpp"
#include "slurryDem/contact/ContactSettings.hpp"
#include "slurryDem/walls/Wall.hpp"

// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * //

namespace
{
using Foam::scalar;

scalar sphereVolume(scalar r)
{
    return 4.0/3.0*Foam::constant::mathematical::pi*r*r*r;
}

// Speed beyond any slurry flow [m/s]: a particle this fast means the run
// is diverging (caught before the drag arithmetic overflows)
const scalar runawaySpeed = 1e4;

bool finiteVector(const Foam::vector& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

bool runaway(const Foam::vector& v)
{
    return !finiteVector(v) || Foam::cmptMax(Foam::cmptMag(v)) > runawaySpeed;
}

// Grain radii the DEM accepts [m]: below a micrometre the critical step
// vanishes (and Brownian motion, not contact, would matter)
const scalar minRadius = 1e-6;
const scalar maxRadius = 0.1;

// A list of the particles file, its parse errors told as such
template<class ListType>
ListType readList(const Foam::dictionary& file, const Foam::word& key)
{
    const bool threw = Foam::FatalIOError.throwExceptions();
    const bool threwF = Foam::FatalError.throwExceptions();
    ListType l;
    try
    {
        l = file.get<ListType>(key);
    }
    catch (const Foam::error& e)
    {
        Foam::FatalIOError.throwExceptions(threw);
        Foam::FatalError.throwExceptions(threwF);
        FatalIOErrorInFunction(file)
            << "cannot read the list " << key << " of " << file.name() << ": "
            << e.message().c_str() << "; the file is truncated or corrupt"
            << Foam::exit(Foam::FatalIOError);
    }
    Foam::FatalIOError.throwExceptions(threw);
    Foam::FatalError.throwExceptions(threwF);
    return l;
}

// Spin as a Foam vector: 2D spin is the z component
Foam::vector spinToFoam(double w) { return Foam::vector(0, 0, w); }
Foam::vector spinToFoam(const slurry::dem::Vec3& w) { return Foam::vector(w[0], w[1], w[2]); }
void spinFromFoam(const Foam::vector& w, double& s) { s = w.z(); }
void spinFromFoam(const Foam::vector& w, slurry::dem::Vec3& s) { s = slurry::dem::Vec3(w.x(), w.y(), w.z()); }
}


// * * * * * * * * * * * * * * Private Functions * * * * * * * * * * * * * //

#include "demCloudRestart.C"
#include "demCloudGeometry.C"
#include "demCloudLocate.C"
#include "demCloudDomainExchange.C"
#include "demCloudParallel.C"
#include "demCloudRead.C"
#include "demCloudChecks.C"
#include "demCloudIO.C"
#include "demCloudExchange.C"
#include "demCloudPressure.C"
#include "demCloudConfig.C"
#include "demCloudFluidForces.C"


template<int Dim>
typename Foam::slurry::demCloudImpl<Dim>::DemVec
Foam::slurry::demCloudImpl<Dim>::toDem(const vector& v) const
{
    DemVec d;
    for (int k = 0; k < Dim; ++k) d[k] = v[k];
    return d;
}


template<int Dim>
Foam::vector Foam::slurry::demCloudImpl<Dim>::toFoam(const DemVec& d) const
{
    vector v(Zero);
    for (int k = 0; k < Dim; ++k) v[k] = d[k];
    return v;
}


template<int Dim>
Foam::point Foam::slurry::demCloudImpl<Dim>::toFoamPoint(const DemVec& d) const
{
    point x(toFoam(d));
    if (Dim == 2) x.z() = zMid_;
    return x;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::addParticle
(
    label id, const point& xp, const vector& vp, scalar radius
)
{
    system_->addParticle(id, toDem(xp), toDem(vp), radius, apparentRadiusRatio_*radius, density_);
    cellOfId_[id] = locate(xp, -1);
    KOfId_[id] = 0;  // it took no part in the last advance
    tetOfId_[id] = -1;
    coupling_->added(id, KOfId_.size());
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::takeFromFluid(label celli, const vector& impulse)
{
    placedImpulse_[celli] += impulse;
}


template<int Dim>
Foam::label Foam::slurry::demCloudImpl<Dim>::newId()
{
    const label id = nextId_++;
    cellOfId_.setSize(nextId_, -1);
    KOfId_.setSize(nextId_, 0);
    uFluidOfId_.setSize(nextId_, Zero);
    tetOfId_.setSize(nextId_, -1);
    return id;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::checkCounts() const
{
    const label total = returnReduce(label(system_->size()), sumOp<label>());
    const label left = returnReduce(nLeft_, sumOp<label>()) - startLeft_;
    const label in = returnReduce(boundary_->nInjected(), sumOp<label>()) - startInjected_;
    const label expected = startCount_ + in - left;
    Info<< "DEM counts: inside " << total << ", in " << in << ", out " << left
        << " since the start (" << startCount_ << " then): "
        << (total == expected ? "balanced" : "NOT balanced") << nl;
    if (total != expected)
    {
        FatalErrorInFunction
            << "at time " << mesh_.time().timeName() << " the mesh holds " << total
            << " particles, " << expected << " expected (" << startCount_ << " at the start of"
            << " this run, " << in << " came in, " << left << " left): a particle was lost or"
            << " doubled" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

template<int Dim>
Foam::slurry::demCloudImpl<Dim>::demCloudImpl(const fluidFields& fields)
:
    demCloud
    (
        IOobject("particles", fields.U.time().timeName(), fields.U.mesh(),
            IOobject::NO_READ, IOobject::NO_WRITE)
    ),
    mesh_(fields.U.mesh()),
    fields_(fields),
    demDict_(IOobject("demProperties", mesh_.time().constant(), mesh_, IOobject::MUST_READ, IOobject::NO_WRITE)),
    couplingDict_(IOobject("couplingProperties", mesh_.time().constant(), mesh_, IOobject::MUST_READ, IOobject::NO_WRITE)),
    nSubsteps_(100),
    porosityMin_(0.2),
    interpolationScheme_("cellPoint"),
    wallProfile_(false),
    density_(0),
    apparentRadiusRatio_(1),
    collisionTime_(0),
    overlapTolerance_(0.01),
    relaxOverlaps_(false),
    freshStart_(true),
    drag_(dragModel::New(couplingDict_)),
    porosity_(porosityModel::New(couplingDict_, mesh_)),
    search_(mesh_),
    convexCell_(findConvexCells()),
    cellTets_(mesh_.nCells()),
    zMid_(0.5*(mesh_.bounds().min().z() + mesh_.bounds().max().z())),
    nextId_(0),
    nLeft_(0),
    startCount_(0),
    startLeft_(0),
    startInjected_(0),
    mappedVolume_(0),
    particleVolume_(0),
    clippedVolume_(0),
    momentumImbalance_(0),
    placedImpulse_(fields.U.mesh().nCells(), Zero),
    couplingNumber_(0),
    couplingNumberCell_(-1),
    couplingWarned_(false),
    frozen_(false),
    implicitPressure_(false),
    pressureTheta_(1),
    globalCount_(0)
{
    // A keyword given twice stops (OpenFOAM lets the last one win)
    checkDuplicates(demDict_.objectPath());
    checkDuplicates(couplingDict_.objectPath());
    checkedDict cd(couplingDict_);
    nSubsteps_ = cd.integer("nSubsteps", 100, 1, 10000000, "DEM substeps per fluid step");
    porosityMin_ = cd.number("porosityMin", 0.2, {0, 1, true, true}, "eps_min, the porosity clip");
    interpolationScheme_ = cd.choice("interpolation", "cellPoint", {"cell", "cellPoint", "cellPointFace"});
    wallProfile_ = cd.onOff("wallProfile", false);
    if (wallProfile_) findWallFaces();
    if (wallProfile_ && porosity_->smoothsExchange())
    {
        FatalIOErrorInFunction(couplingDict_)
            << "wallProfile on and a coarse-grained exchange (porosityModel "
            << porosity_->type() << " with smoothExchange) exclude each other in "
            << couplingDict_.name() << ": with smoothExchange the grains see the"
            << " fluid velocity averaged over the coarse-graining length, not"
            << " the wall cell's sub-grid profile; switch one of them off"
            << exit(FatalIOError);
    }
    frozen_ = cd.onOff("frozenParticles", false);
    cd.choice("dragCoupling", "semiImplicit", momentumCoupling::modelNames());
    coupling_ = momentumCoupling::New(couplingDict_, mesh_);
    // The default is implicit with theta 0.75, the cheapest scheme within
    // 2 % of the converged sand velocity on the full channel and the
    // segment (tests/benchmarks/pareto: explicit is 11.5 % fast at the
    // tutorials' step); explicit for grains held fixed, which nothing moves
    implicitPressure_ =
        cd.choice("pressureCoupling", frozen_ ? "explicit" : "implicit", {"explicit", "implicit"}) == "implicit";
    pressureTheta_ = cd.number("pressureImplicitness", 0.75, {0, 1, false, false}, "theta, the share of the end-of-step pressure in the grains' force");
    // theta of an explicit force, or an implicit one on grains held fixed
    // (their mobility is 0), would be ignored in silence
    if (!implicitPressure_ && cd.found("pressureImplicitness"))
    {
        FatalIOErrorInFunction(couplingDict_)
            << "keyword pressureImplicitness = " << pressureTheta_ << " in "
            << couplingDict_.objectPath() << " applies to pressureCoupling implicit only;"
            << " pressureCoupling is explicit: valid, pressureCoupling"
            << " implicit with pressureImplicitness in [0, 1], or no pressureImplicitness"
            << exit(FatalIOError);
    }
    if (implicitPressure_ && frozen_)
    {
        FatalIOErrorInFunction(couplingDict_)
            << "keyword pressureCoupling = implicit in " << couplingDict_.objectPath()
            << " with frozenParticles true: the grains are held fixed, nothing moves"
            << " them under the pressure and the scheme would act as explicit; valid,"
            << " pressureCoupling explicit with frozenParticles true" << exit(FatalIOError);
    }
    // The models and their coefficient dictionaries, from the run-time
    // selection tables: <model>Coeffs only for the selected models (the
    // models check the keywords inside)
    const word dragName(cd.choice("dragModel", "ErgunWenYu", dragModel::modelNames()));
    const word porosityName(cd.choice("porosityModel", "divided", porosityModel::modelNames()));
    wordList models(dragModel::modelNames());
    models.append(porosityModel::modelNames());
    for (const word& m : models)
    {
        cd.allow(m + "Coeffs");
        if (cd.found(m + "Coeffs") && m != dragName && m != porosityName)
        {
            FatalIOErrorInFunction(couplingDict_)
                << "keyword " << m << "Coeffs in " << couplingDict_.name() << " is for the model "
                << m << ", which is not selected (dragModel " << dragName << ", porosityModel "
                << porosityName << "): select " << m << " or remove " << m << "Coeffs"
                << exit(FatalIOError);
        }
    }
    // The particle boundary model's keywords (it checks its own <type>Coeffs)
    for (const word& k : particleBoundaryModel::keywords())
    {
        cd.allow(k);
    }
    cd.checkUnknown();
    boundary_ = particleBoundaryModel::New(couplingDict_, mesh_);

    if (Dim == 2 && (mesh_.nSolutionD() != 2 || mesh_.geometricD()[2] != -1))
    {
        FatalErrorInFunction
            << "2D DEM needs a mesh one cell thick along z with empty front and"
            << " back patches; this mesh has solution directions " << mesh_.solutionD()
            << exit(FatalError);
    }
    if (Dim == 2)
    {
        // Empty front and back do not make a mesh one cell thick: internal
        // faces facing z mean layers of cells
        label nLayerFaces = 0;
        for (label facei = 0; facei < mesh_.nInternalFaces(); ++facei)
        {
            const vector& S = mesh_.faceAreas()[facei];
            if (mag(S.z()) > 0.5*mag(S)) ++nLayerFaces;
        }
        if (returnReduce(nLayerFaces, sumOp<label>()))
        {
            FatalErrorInFunction
                << "2D DEM needs a mesh one cell thick along z with empty front and"
                << " back patches; this mesh has empty patches (solution directions "
                << mesh_.solutionD() << ") but " << returnReduce(nLayerFaces, sumOp<label>())
                << " internal faces facing z, i.e. more than one cell layers along z."
                << nl << "    Give the blocks one cell along z (system/blockMeshDict)"
                << exit(FatalError);
        }
    }

    dem::SystemConfig<Dim> config;
    buildConfig(config);
    // The linear law by collision time: stiffness for the mean particle
    // is only known once particles are read; read them with a provisional
    // system, then rebuild with the final settings.
    system_.reset(new dem::System<Dim>(config));
    readParticles();
    globalCount_ = label(system_->size());
    // (parallel: every processor read the whole file; the master's
    // counters are the file's)
    startCount_ = globalCount_;
    startLeft_ = nLeft_;
    startInjected_ = returnReduce(boundary_->nInjected(), sumOp<label>());
    if (Pstream::parRun() && !(config.skin > 0))
    {
        // The automatic skin (as in serial), fixed at start: every
        // processor must use the same
        config.skin = returnReduce(system_->automaticSkin(), maxOp<scalar>());
        if (!(config.skin > 0))
        {
            FatalErrorInFunction
                << "a parallel run without particles needs an explicit skin (keyword skin, m,"
                << " in constant/demProperties)" << exit(FatalError);
        }
        const dem::SystemState<Dim> state(system_->exportState());
        system_.reset(new dem::System<Dim>(config));
        system_->importState(state);
    }
    if (collisionTime_ > 0 && system_->size())
    {
        scalar mSum = 0;
        for (std::size_t i = 0; i < system_->size(); ++i) mSum += system_->particleMass(i);
        const scalar mEff = 0.5*mSum/system_->size();
        config.contact.normalStiffness = dem::linearStiffnessFromCollisionTime
        (
            collisionTime_, config.contact.restitution, mEff
        );
        const dem::SystemState<Dim> state(system_->exportState());
        system_.reset(new dem::System<Dim>(config));
        system_->importState(state);
    }
    checkBoundaries(config);
    checkSkin(config);
    checkWallOverlaps();
    if (freshStart_) checkOverlaps(config);
    // Parallel: each processor read all particles; it keeps its own
    if (Pstream::parRun()) distributeAtStart();

    const dem::TimeStepLimit limit(system_->criticalTimeStep());
    Info<< "DEM (" << Dim << "D): " << returnReduce(label(system_->size()), sumOp<label>())
        << " particles, " << config.walls.size() << " walls, substep "
        << mesh_.time().deltaTValue()/nSubsteps_ << " s (" << nSubsteps_
        << " per fluid step), critical step "
        << returnReduce(limit.criticalStep, minOp<scalar>()) << " s ("
        << limit.mechanism.c_str() << ")" << nl;
    if (implicitPressure_)
    {
        Info<< "DEM: pressureCoupling implicit, pressureImplicitness " << pressureTheta_
            << " (the grains' displacement shares the pressure equation)" << nl;
    }
    Info<< endl;

    // Continue an existing particle series (restart), dropping later files
    const fileName seriesFile(mesh_.time().globalPath()/"VTK"/"particles"/"particles.vtp");
    series_.load(seriesFile);
    series_.removeNewer(mesh_.time().value() + 0.5*mesh_.time().deltaTValue());

    // The source fields of a restart are read with the fluid fields
    mapPorosity();
    if (mesh_.time().timeIndex() == 0) writeVtk();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::evolve()
{
    const scalar dt = mesh_.time().deltaTValue();
    // Sections for OpenFOAM's profiling (controlDict: profiling { active
    // true; }): <time>/uniform/profiling gives the time of each
    {
        addProfiling(fluidForces, "demCloud::setFluidForces");
        setFluidForces();
    }
    if (frozen_)
    {
        updateCouplingFields();
        Info<< "DEM: " << returnReduce(label(system_->size()), sumOp<label>())
            << " particles held fixed" << nl;
        reportExchange();
        return;
    }
    try
    {
        addProfiling(substeps, "demCloud::DEM substeps");
        system_->advance(dt, nSubsteps_);
    }
    catch (const dem::UnstableTimeStep& e)
    {
        // (in floating point: a viscosity or density far from sand in
        // water asks for more substeps than a label holds)
        const scalar needed = std::ceil(dt/e.criticalStep());
        const scalar maxSubsteps = 1e7;
        FatalErrorInFunction
            << "DEM substep " << e.requestedStep() << " s (deltaT " << dt << " / nSubsteps "
            << nSubsteps_ << ") exceeds the critical step " << e.criticalStep() << " s of the "
            << e.mechanism().c_str() << "." << nl;
        if (needed <= maxSubsteps)
        {
            FatalError
                << "    Raise nSubsteps in constant/couplingProperties to at least "
                << label(needed) << " (valid [1, 1e7]) or reduce deltaT in system/controlDict";
        }
        else
        {
            FatalError
                << "    It would take " << needed << " substeps per fluid step, more than"
                << " nSubsteps' valid maximum 1e7 (constant/couplingProperties): reduce deltaT in"
                << " system/controlDict to at most " << maxSubsteps*e.criticalStep() << " s,"
                << " or check what sets that step: the particle density ("
                << density_ << " kg/m3, constant/demProperties), the fluid's nu and rho"
                << " (constant/transportProperties) and the contact stiffness, against sand"
                << " (2650 kg/m3) in water (nu 1e-6 m2/s, rho 1000 kg/m3)";
        }
        if (e.mechanism().find("lubrication") != std::string::npos)
        {
            // The squeeze-film step grows in proportion to h_min
            const scalar rr = system_->config().contact.roughnessRatio;
            const scalar rrNeeded = rr*e.requestedStep()/e.criticalStep();
            if (rrNeeded <= 1)
            {
                FatalError
                    << ";" << nl << "    or raise roughnessRatio (now " << rr << ", h_min as a fraction"
                    << " of the radius; contact subdictionary of constant/demProperties, valid (0, 1])"
                    << " to at least " << rrNeeded << ", or switch lubrication off there";
            }
            else
            {
                FatalError
                    << ";" << nl << "    roughnessRatio (now " << rr << ", contact subdictionary of"
                    << " constant/demProperties) would have to be " << rrNeeded << ", beyond its"
                    << " valid range (0, 1]: switch lubrication off there, or fix the cause above";
            }
        }
        FatalError << "." << exit(FatalError);
    }
    checkParticleStates("after the DEM substeps");
    try
    {
        system_->checkFinite();
    }
    catch (const dem::NonFiniteState& e)
    {
        FatalErrorInFunction
            << "DEM state is not finite at time " << mesh_.time().timeName() << ": " << e.what()
            << exit(FatalError);
    }
    const label left0 = nLeft_, injected0 = boundary_->nInjected();
    {
        addProfiling(boundary, "demCloud::outflow and injection");
        handleParticlesOutsideMesh();
        boundary_->inject(*this);
    }
    // A grain injected with a runaway state stops here, blamed on the
    // model (the kinetic energy of the log line would overflow first)
    checkParticleStates("after the particle boundary model's injection", true);
    if (Pstream::parRun())
    {
        // Removed or injected particles: the count to check migrations
        // against, and ghosts made again for the porosity map
        const label removed = returnReduce(nLeft_ - left0, sumOp<label>());
        const label injected = returnReduce(boundary_->nInjected() - injected0, sumOp<label>());
        globalCount_ += injected - removed;
        if (removed + injected) system_->redistribute();
        // Every fluid step: the particles on all processors are those of
        // the start, less those removed, plus those re-injected
        const label total = returnReduce(label(system_->size()), sumOp<label>());
        if (total != globalCount_)
        {
            FatalErrorInFunction
                << "at time " << mesh_.time().timeName() << " the processors hold " << total
                << " particles, " << globalCount_ << " expected (" << removed << " removed and "
                << injected << " re-injected in this step): a particle was lost or doubled"
                << exit(FatalError);
        }
    }
    checkCounts();
    {
        addProfiling(couplingFields, "demCloud::porosity and sources");
        updateCouplingFields();
    }

    const dem::ContactCounts cc(system_->contactCounts());
    Info<< "DEM: " << returnReduce(label(system_->size()), sumOp<label>())
        << " particles, contacts " << returnReduce(label(cc.particleParticle), sumOp<label>())
        << " particle-particle " << returnReduce(label(cc.particleWall), sumOp<label>())
        << " particle-wall, left " << returnReduce(nLeft_, sumOp<label>())
        << " recycled " << returnReduce(boundary_->nInjected(), sumOp<label>())
        << " waiting " << boundary_->nWaiting()
        << ", kinetic energy " << returnReduce(system_->kineticEnergy(), sumOp<scalar>()) << " J" << nl;
    if (system_->config().exactFreeFlight)
    {
        // This step's share of grain substeps taken in closed form
        const auto& flight = system_->freeFlightStatistics();
        const scalar frozen = returnReduce(scalar(flight.frozenSubsteps), sumOp<scalar>());
        const scalar all = returnReduce(scalar(flight.particleSubsteps), sumOp<scalar>());
        Info<< "DEM: exact free flight for " << (all > 0 ? 100*frozen/all : 0)
            << " % of the grain substeps, early releases "
            << returnReduce(label(flight.earlyReleases), sumOp<label>()) << " (rebuild "
            << returnReduce(label(flight.releasesForRebuild), sumOp<label>()) << ", at substep "
            << returnReduce(flight.releasedAtSubstep, sumOp<scalar>()) << ")" << nl;
        system_->resetFreeFlightStatistics();
    }
    const string feedLine(boundary_->report());
    if (!feedLine.empty()) Info<< feedLine.c_str() << nl;
    coupling_->report();
    if (exchange_)
    {
        const typename exchange::counters& c = exchange_->stats;
        const scalar steps = returnReduce(scalar(c.substeps), maxOp<scalar>());
        Info<< "DEM parallel: migrated " << returnReduce(c.migrated, sumOp<label>())
            << ", rebuilds " << c.rebuilds << ", per substep "
            << returnReduce(c.ghostBytes, sumOp<scalar>())/max(steps, scalar(1)) << " ghost bytes in "
            << returnReduce(c.ghostMessages, sumOp<scalar>())/max(steps, scalar(1)) << " messages; rebuilds "
            << returnReduce(c.migrateBytes, sumOp<scalar>()) << " bytes in "
            << returnReduce(c.migrateMessages, sumOp<scalar>()) << " messages; "
            << c.reductions << " reductions per processor; "
            << returnReduce(c.seconds, maxOp<scalar>()) << " s in the exchange (the slowest"
            << " processor, waiting included; since start)" << nl;
    }
    reportExchange();
}


// * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(demCloud, 0);
    template class demCloudImpl<2>;
    template class demCloudImpl<3>;
}
}


Foam::autoPtr<Foam::slurry::demCloud>
Foam::slurry::demCloud::New(const fluidFields& fields)
{
    if (fields.U.mesh().nSolutionD() == 2)
    {
        return autoPtr<demCloud>(new demCloudImpl<2>(fields));
    }
    return autoPtr<demCloud>(new demCloudImpl<3>(fields));
}
