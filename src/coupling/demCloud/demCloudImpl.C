/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demCloudImpl.H"
#include "demSettings.H"
#include "fvc.H"
#include "interpolation.H"
#include "wallPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "emptyPolyPatch.H"
#include "uniformDimensionedFields.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <array>
#include <cmath>

#include "slurryDem/contact/ContactSettings.hpp"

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

// The latest time before the current one with a particles file (a
// complete time directory), or "" if none
Foam::word previousCompleteTime(const Foam::Time& runTime)
{
    const Foam::instantList times(runTime.times());
    Foam::word prev;
    for (const Foam::instant& t : times)
    {
        if
        (
            t.value() < runTime.value() - 0.5*Foam::SMALL*Foam::mag(runTime.value())
         && Foam::isFile(runTime.path()/t.name()/"particles")
        )
        {
            prev = t.name();
        }
    }
    return prev;
}

Foam::string restartHint(const Foam::Time& runTime)
{
    const Foam::word prev(previousCompleteTime(runTime));
    if (prev.empty())
    {
        return "    No earlier time has a particles file: seed the particles"
            " again (seedParticles, system/seedParticlesDict).";
    }
    return "    The previous complete time is " + prev + ": remove "
        + runTime.timePath() + " to restart from it (startFrom latestTime), or"
        " set startFrom startTime; startTime " + prev + "; in system/controlDict.";
}

// Spin as a Foam vector: 2D spin is the z component
Foam::vector spinToFoam(double w) { return Foam::vector(0, 0, w); }
Foam::vector spinToFoam(const slurry::dem::Vec3& w) { return Foam::vector(w[0], w[1], w[2]); }
void spinFromFoam(const Foam::vector& w, double& s) { s = w.z(); }
void spinFromFoam(const Foam::vector& w, slurry::dem::Vec3& s) { s = slurry::dem::Vec3(w.x(), w.y(), w.z()); }
}


// * * * * * * * * * * * * * * Private Functions * * * * * * * * * * * * * //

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
void Foam::slurry::demCloudImpl<Dim>::addWalls(dem::SystemConfig<Dim>& config) const
{
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const pointField& pts = mesh_.points();
    for (const polyPatch& pp : patches)
    {
        if (!isA<wallPolyPatch>(pp) || pp.empty()) continue;

        if (Dim == 2)
        {
            // Faces on one line become one segment (a contact at a joint of
            // two segments would otherwise be counted twice)
            struct line { vector n; scalar offset, smin, smax, length; };
            DynamicList<line> lines;
            bool merged = true;
            forAll(pp, facei)
            {
                const vector n = pp.faceNormals()[facei];
                const vector t(-n.y(), n.x(), 0);
                const point c = pp.faceCentres()[facei];
                scalar smin = GREAT, smax = -GREAT;
                for (const label pi : pp[facei])
                {
                    smin = min(smin, pts[pi] & t);
                    smax = max(smax, pts[pi] & t);
                }
                label k = -1;
                forAll(lines, j)
                {
                    if (mag(lines[j].n - n) < 1e-8
                     && mag(lines[j].offset - (c & n)) < 1e-9*(smax - smin)) k = j;
                }
                if (k < 0)
                {
                    lines.append({n, c & n, smin, smax, smax - smin});
                }
                else
                {
                    lines[k].smin = min(lines[k].smin, smin);
                    lines[k].smax = max(lines[k].smax, smax);
                    lines[k].length += smax - smin;
                }
            }
            for (const line& l : lines)
            {
                merged = merged && mag(l.smax - l.smin - l.length) < 1e-9*l.length;
            }
            if (merged)
            {
                for (const line& l : lines)
                {
                    const vector t(-l.n.y(), l.n.x(), 0);
                    const point o = l.offset*l.n;
                    config.walls.push_back(dem::Wall<Dim>::segment
                    (
                        toDem(o + l.smin*t), toDem(o + l.smax*t)
                    ));
                }
                continue;
            }
        }

        // A flat patch becomes one plane (3D)
        const vectorField& nf = pp.faceNormals();
        bool flat = true;
        for (const vector& n : nf)
        {
            flat = flat && mag(n - nf[0]) < 1e-8;
        }
        if (flat && Dim == 3)
        {
            config.walls.push_back(dem::Wall<Dim>::plane
            (
                toDem(pp.faceCentres()[0]), toDem(nf[0])
            ));
            continue;
        }
        for (const face& f : pp)
        {
            if (Dim == 2)
            {
                // The face's edge in the plane: its two lowest-z points
                labelList order(f.size());
                scalarField z(f.size());
                forAll(f, i) z[i] = pts[f[i]].z();
                sortedOrder(z, order);
                config.walls.push_back(dem::Wall<Dim>::segment
                (
                    toDem(pts[f[order[0]]]), toDem(pts[f[order[1]]])
                ));
            }
            else
            {
                for (label i = 1; i + 1 < f.size(); ++i)
                {
                    config.walls.push_back(dem::Wall<Dim>::triangle
                    (
                        toDem(pts[f[0]]), toDem(pts[f[i]]), toDem(pts[f[i + 1]])
                    ));
                }
            }
        }
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::addPeriodicity(dem::SystemConfig<Dim>& config) const
{
    const boundBox& bb = mesh_.bounds();
    config.boxLower = toDem(bb.min());
    config.boxUpper = toDem(bb.max());
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (!isA<cyclicPolyPatch>(pp) || pp.empty()) continue;
        const vector n = pp.faceNormals()[0];
        label axis = -1;
        for (int k = 0; k < Dim; ++k)
        {
            if (mag(mag(n[k]) - 1) < 1e-8) axis = k;
        }
        if (axis < 0)
        {
            FatalErrorInFunction
                << "cyclic patch " << pp.name() << " has normal " << n
                << ": the DEM supports periodicity along the coordinate axes"
                << " only" << exit(FatalError);
        }
        config.periodic[axis] = true;
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::buildConfig(dem::SystemConfig<Dim>& config)
{
    const dictionary& d = demDict_;
    checkKeywords(d, {"FoamFile", "density", "apparentRadiusRatio", "rotation", "skin", "contact",
        "overlapTolerance", "relaxOverlaps"});
    density_ = readRequiredScalar(d, "density", 0, GREAT, true, false, "particle density, kg/m3");
    apparentRadiusRatio_ = readScalar(d, "apparentRadiusRatio", 1.0, 1.0, 100.0, false, false,
        "lubrication reach R_I/R_T, 1 for none");
    config.rotation = d.getOrDefault<bool>("rotation", true);
    config.skin = readScalar(d, "skin", 0, 0, GREAT, false, false, "neighbour-list skin, m; 0 for automatic");
    overlapTolerance_ = readScalar(d, "overlapTolerance", 0.01, 0, 1, false, false,
        "largest particle overlap at start, a fraction of the smaller radius");
    relaxOverlaps_ = d.getOrDefault<bool>("relaxOverlaps", false);

    const uniformDimensionedVectorField g
    (
        IOobject("g", mesh_.time().constant(), mesh_, IOobject::READ_IF_PRESENT, IOobject::NO_WRITE),
        dimensionedVector(dimAcceleration, Zero)
    );
    config.gravity = toDem(g.value());
    config.fluidDensity = fields_.rho.value();
    config.fluidViscosity = fields_.rho.value()*gAverage(fields_.nu.primitiveField());
    // p excludes the hydrostatic part: buoyancy is applied by the DEM
    config.buoyancy = true;

    const dictionary& c = d.subDict("contact");
    checkKeywords(c, {"normalModel", "restitution", "normalStiffness", "collisionTime",
        "tangentialStiffnessRatio", "youngModulus", "poissonRatio", "tangentialModel",
        "frictionCoefficient", "lubrication", "roughnessRatio", "elastohydrodynamicGap",
        "maximumImpactSpeed", "stepsPerCollision"});
    dem::ContactSettings& s = config.contact;
    s.normalModel = readChoice(c, "normalModel", "linear", {"linear", "hertz"}) == "hertz"
        ? dem::NormalModel::hertz : dem::NormalModel::linear;
    s.restitution = readScalar(c, "restitution", 0.9, 0, 1, true, false, "dry normal restitution");
    s.normalStiffness = readScalar(c, "normalStiffness", 1e4, 0, GREAT, true, false, "linear spring, N/m");
    s.tangentialStiffnessRatio = readScalar(c, "tangentialStiffnessRatio", 2.0/7.0, 0, 10, true, false);
    s.youngModulus = readScalar(c, "youngModulus", 7e10, 0, GREAT, true, false, "Pa");
    s.poissonRatio = readScalar(c, "poissonRatio", 0.25, 0, 0.5, false, true);
    s.tangentialModel = readChoice(c, "tangentialModel", "coulombSpring", {"coulombSpring", "frictionless"})
        == "frictionless" ? dem::TangentialModel::frictionless : dem::TangentialModel::coulombSpring;
    s.frictionCoefficient = readScalar(c, "frictionCoefficient", 0.5, 0, 10, false, false);
    s.lubrication = c.getOrDefault<bool>("lubrication", true);
    s.roughnessRatio = readScalar(c, "roughnessRatio", 1e-3, 0, 1, true, false,
        "h_min as a fraction of the radius");
    s.elastohydrodynamicGap = c.getOrDefault<bool>("elastohydrodynamicGap", true);
    s.maximumImpactSpeed = readScalar(c, "maximumImpactSpeed", 1, 0, GREAT, true, false, "m/s");
    config.timeStepGuard.stepsPerCollision =
        readScalar(c, "stepsPerCollision", config.timeStepGuard.stepsPerCollision, 1, 1000);
    collisionTime_ = readScalar(c, "collisionTime", 0, 0, GREAT, false, false,
        "linear law: collision time, s; 0 to use normalStiffness");

    addWalls(config);
    addPeriodicity(config);
}


template<int Dim>
Foam::label Foam::slurry::demCloudImpl<Dim>::locate(const point& x, label seed) const
{
    label c = search_.findCell(x, seed, false);
    if (c < 0) c = search_.findCell(x, -1, true);
    return c;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::readParticles()
{
    // A truncated or garbled file stops with its name and the previous
    // complete time, not only the parser's complaint
    const fileName path(mesh_.time().timePath()/"particles");
    autoPtr<IOdictionary> filePtr;
    label n = 0;
    labelList id;
    vectorField position, velocity, omega;
    scalarField radius;
    const bool threw = FatalError.throwExceptions();
    const bool threwIO = FatalIOError.throwExceptions();
    try
    {
        filePtr.reset(new IOdictionary
        (
            IOobject("particles", mesh_.time().timeName(), mesh_, IOobject::MUST_READ, IOobject::NO_WRITE, false)
        ));
        const dictionary& f = filePtr();
        n = f.get<label>("nParticles");
        nextId_ = f.get<label>("nextId");
        id = f.get<labelList>("id");
        position = f.get<vectorField>("position");
        velocity = f.get<vectorField>("velocity");
        omega = f.getOrDefault<vectorField>("angularVelocity", vectorField(n, Zero));
        radius = f.get<scalarField>("radius");
        if (f.found("force"))
        {
            // parse the restart state here too, so garbage there is caught
            f.get<vectorField>("force");
            f.get<vectorField>("torque");
            f.get<vectorField>("referencePosition");
        }
    }
    catch (const Foam::error& e)
    {
        FatalError.throwExceptions(threw);
        FatalIOError.throwExceptions(threwIO);
        FatalErrorInFunction
            << "cannot read the particles file " << path << ":" << nl << "    " << e.message().c_str() << nl
            << "    the file is truncated or corrupt." << nl << restartHint(mesh_.time()).c_str()
            << exit(FatalError);
    }
    FatalError.throwExceptions(threw);
    FatalIOError.throwExceptions(threwIO);
    const IOdictionary& file = filePtr();
    freshStart_ = !file.found("demTime");

    auto checkSize = [&](const char* name, label size)
    {
        if (size != n)
        {
            FatalIOErrorInFunction(file)
                << "list " << name << " has " << size << " entries, nParticles is " << n
                << ": the file is truncated or corrupt" << nl << restartHint(mesh_.time()).c_str()
                << exit(FatalIOError);
        }
    };
    checkSize("id", id.size());
    checkSize("position", position.size());
    checkSize("velocity", velocity.size());
    checkSize("angularVelocity", omega.size());
    checkSize("radius", radius.size());

    const dictionary stats(file.subOrEmptyDict("statistics"));
    nLeft_ = stats.getOrDefault<label>("left", 0);
    nRecycled_ = stats.getOrDefault<label>("recycled", 0);

    cellOfId_.setSize(nextId_, -1);
    KOfId_.setSize(nextId_, 0);
    uFluidOfId_.setSize(nextId_, Zero);
    label nOutside = 0;
    for (label i = 0; i < n; ++i)
    {
        if (!(radius[i] > 0))
        {
            FatalIOErrorInFunction(file)
                << "particle id " << id[i] << " has radius " << radius[i] << "; radius must be > 0"
                << exit(FatalIOError);
        }
        if (!finiteVector(position[i]) || runaway(velocity[i]) || !finiteVector(omega[i]))
        {
            FatalIOErrorInFunction(file)
                << "particle id " << id[i] << " has position " << position[i] << ", velocity "
                << velocity[i] << ", angularVelocity " << omega[i] << ": not finite or faster than "
                << runawaySpeed << " m/s; valid: finite values, speed below " << runawaySpeed << " m/s"
                << exit(FatalIOError);
        }
        if (id[i] < 0 || id[i] >= nextId_)
        {
            FatalIOErrorInFunction(file)
                << "particle id " << id[i] << " outside [0, nextId = " << nextId_ << ")" << exit(FatalIOError);
        }
        point x = position[i];
        if (Dim == 2) x.z() = zMid_;
        const label c = locate(x, -1);
        if (c < 0)
        {
            if (nOutside++ < 5)
            {
                SeriousErrorInFunction << "particle id " << id[i] << " at " << x << " is outside the mesh" << endl;
            }
            continue;
        }
        cellOfId_[id[i]] = c;
        const dem::Index k = system_->addParticle
        (
            id[i], toDem(x), toDem(velocity[i]), radius[i], apparentRadiusRatio_*radius[i], density_
        );
        dem::Spin<Dim> w;
        spinFromFoam(omega[i], w);
        system_->setAngularVelocity(k, w);
    }
    if (nOutside)
    {
        FatalIOErrorInFunction(file)
            << nOutside << " of " << n << " particles are outside the mesh" << exit(FatalIOError);
    }

    // Waiting for re-injection
    if (file.found("waitingId"))
    {
        const labelList wId(file.get<labelList>("waitingId"));
        const vectorField wX(file.get<vectorField>("waitingPosition"));
        const vectorField wV(file.get<vectorField>("waitingVelocity"));
        const scalarField wR(file.get<scalarField>("waitingRadius"));
        forAll(wId, i) waiting_.append({wId[i], wX[i], wV[i], wR[i]});
    }

    // Tangential contact history, for an exact restart
    if (file.found("historyParticle"))
    {
        const labelList hp(file.get<labelList>("historyParticle"));
        const labelList hq(file.get<labelList>("historyPartner"));
        const boolList hw(file.get<boolList>("historyIsWall"));
        const vectorField hs(file.get<vectorField>("historyStretch"));
        std::vector<dem::ContactHistoryRecord> records(hp.size());
        forAll(hp, i)
        {
            records[i] = {hp[i], hq[i], bool(hw[i]), {hs[i].x(), hs[i].y(), hs[i].z()}};
        }
        if (file.found("force"))
        {
            // The integrator's own state too: the restart continues
            // bitwise as the uninterrupted run (same order, forces,
            // neighbour-list reference positions)
            dem::SystemState<Dim> state(system_->exportState());
            const vectorField force(file.get<vectorField>("force"));
            const vectorField torque(file.get<vectorField>("torque"));
            const vectorField reference(file.get<vectorField>("referencePosition"));
            checkSize("force", force.size());
            checkSize("torque", torque.size());
            if (reference.size()) checkSize("referencePosition", reference.size());
            state.referencePosition.resize(reference.size());
            for (label i = 0; i < n; ++i)
            {
                state.force[i] = toDem(force[i]);
                spinFromFoam(torque[i], state.torque[i]);
            }
            forAll(reference, i) state.referencePosition[i] = toDem(reference[i]);
            state.forcesValid = file.get<bool>("forcesValid");
            state.time = file.get<scalar>("demTime");
            state.contacts = records;
            system_->importState(state);
        }
        else
        {
            system_->importContactHistory(records);
        }
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::setFluidForces()
{
    checkParticleStates("before the DEM substeps");
    const volVectorField& U = fields_.U;
    autoPtr<interpolation<vector>> UInterp(interpolation<vector>::New(interpolationScheme_, U));
    const volVectorField gradp(fvc::grad(fields_.p));
    const scalar rho = fields_.rho.value();
    const vector G = fields_.drivingPressureGradient.value();
    const scalarField& eps = fields_.porosity.primitiveField();
    const scalarField& nu = fields_.nu.primitiveField();

    const auto& ids = system_->ids();
    const auto& x = system_->positions();
    const auto& v = system_->velocities();
    const auto& r = system_->radii();
    for (std::size_t i = 0; i < system_->size(); ++i)
    {
        const label c = cellOfId_[ids[i]];
        const vector uf = UInterp->interpolate(toFoamPoint(x[i]), c);
        const scalar slip = mag(uf - toFoam(v[i]));
        const scalar Vp = sphereVolume(r[i]);
        const scalar K = drag_->K(eps[c], slip, 2*r[i], rho, rho*nu[c]);
        // Model A: pressure-gradient force and the mean driving gradient
        const vector F = Vp*(G - rho*gradp[c]);
        system_->setFluidForce(i, K, toDem(uf), toDem(F));
        KOfId_[ids[i]] = K;
        uFluidOfId_[ids[i]] = uf;
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::handleParticlesOutsideMesh()
{
    const auto& ids = system_->ids();
    const auto& x = system_->positions();
    const auto& v = system_->velocities();
    const auto& r = system_->radii();
    std::vector<std::size_t> leaving;
    for (std::size_t i = 0; i < system_->size(); ++i)
    {
        const point xi = toFoamPoint(x[i]);
        const label c = locate(xi, cellOfId_[ids[i]]);
        if (c >= 0)
        {
            cellOfId_[ids[i]] = c;
            continue;
        }
        // Which boundary did it cross?
        const label facei = search_.findNearestBoundaryFace(xi, cellOfId_[ids[i]] >= 0 ? mesh_.cells()[cellOfId_[ids[i]]][0] : -1);
        const label patchi = facei >= 0 ? mesh_.boundaryMesh().whichPatch(facei) : -1;
        const polyPatch* pp = patchi >= 0 ? &mesh_.boundaryMesh()[patchi] : nullptr;
        if (!pp || isA<wallPolyPatch>(*pp) || pp->coupled() || isA<emptyPolyPatch>(*pp))
        {
            FatalErrorInFunction
                << "particle id " << ids[i] << " at " << xi << " (velocity " << toFoam(v[i])
                << ") left the mesh through " << (pp ? "patch " + pp->name() + " of type " + pp->type() : word("no patch"))
                << ", last in cell " << cellOfId_[ids[i]] << nl
                << "    only open patches let particles out; this one crossed a wall:"
                << " reduce deltaT or increase nSubsteps, or check the contact stiffness"
                << exit(FatalError);
        }
        leaving.push_back(i);
        ++nLeft_;
        if (recycle_)
        {
            // Same transverse position at the inlet: shift along the outlet normal
            const polyPatch& inlet = mesh_.boundaryMesh()[inletPatch_];
            const vector n = pp->faceNormals()[0];
            const scalar shift = (average(inlet.faceCentres()) - xi) & n;
            // one radius inside the inlet
            waiting_.append({label(ids[i]), xi + (shift + r[i])*n, toFoam(v[i]), r[i]});
        }
        cellOfId_[ids[i]] = -1;
    }
    if (!leaving.empty())
    {
        system_->removeParticles(leaving);
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::reinjectWaiting()
{
    if (waiting_.empty()) return;
    const auto& x = system_->positions();
    const auto& r = system_->radii();
    DynamicList<waitingParticle> still;
    for (const waitingParticle& w : waiting_)
    {
        point xw = w.position;
        if (Dim == 2) xw.z() = zMid_;
        const DemVec xd = toDem(xw);
        bool free = locate(xw, -1) >= 0;
        for (std::size_t i = 0; free && i < system_->size(); ++i)
        {
            free = (x[i] - xd).norm() >= r[i] + w.radius;
        }
        if (!free)
        {
            still.append(w);
            continue;
        }
        system_->addParticle(w.id, xd, toDem(w.velocity), w.radius, apparentRadiusRatio_*w.radius, density_);
        cellOfId_[w.id] = locate(xw, -1);
        KOfId_[w.id] = 0;  // it took no part in the last advance
        ++nRecycled_;
    }
    waiting_.transfer(still);
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::writeVtk() const
{
    // VTK XML PolyData, one vertex per particle, beside foamToVTK's VTK/
    const fileName dir(mesh_.time().globalPath()/"VTK"/"particles");
    mkDir(dir);
    const word name("particles_" + Foam::name(mesh_.time().timeIndex()) + ".vtp");
    const label n = system_->size();
    const auto& x = system_->positions();
    const auto& v = system_->velocities();
    const auto& r = system_->radii();
    const auto& ids = system_->ids();
    const std::vector<int> contacts(system_->contactsPerParticle());

    OFstream os(dir/name);
    os.precision(10);
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<PolyData>\n<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\">\n"
        << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i)
    {
        const point p = toFoamPoint(x[i]);
        os << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    os  << "</DataArray></Points>\n<Verts>\n"
        << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << i << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << i + 1 << '\n';
    os  << "</DataArray>\n</Verts>\n<PointData Scalars=\"radius\" Vectors=\"velocity\">\n"
        << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << r[i] << '\n';
    os  << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i)
    {
        const vector u = toFoam(v[i]);
        os << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
    }
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << ids[i] << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int32\" Name=\"contacts\" format=\"ascii\">\n";
    for (label i = 0; i < n; ++i) os << contacts[i] << '\n';
    os  << "</DataArray>\n</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";

    series_.append(mesh_.time().value(), name);
    series_.write(dir/"particles.vtp");
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::checkBoundaries(const dem::SystemConfig<Dim>& config) const
{
    // A channel needs walls: a mesh without any wall patch and not periodic
    // in every direction lets particles out through open patches where the
    // user surely meant walls (e.g. side walls left of type patch)
    if (!config.walls.empty()) return;
    wordList open;
    for (int k = 0; k < Dim; ++k)
    {
        if (!config.periodic[k]) open.append(word(k == 0 ? "x" : k == 1 ? "y" : "z"));
    }
    if (open.empty()) return;
    FatalErrorInFunction
        << "the mesh has no wall patch and is not periodic (cyclic) along " << open
        << ": particles would leave through the open patches " << mesh_.boundaryMesh().names()
        << " where a channel has walls." << nl
        << "    Give the channel walls type wall (system/blockMeshDict), or make"
        << " the directions without walls cyclic" << exit(FatalError);
}


template<int Dim>
typename Foam::slurry::demCloudImpl<Dim>::overlapSummary
Foam::slurry::demCloudImpl<Dim>::findOverlaps
(
    const dem::System<Dim>& system,
    scalar tolerance
) const
{
    overlapSummary result;
    const std::size_t n = system.size();
    if (!n) return result;
    const auto& x = system.positions();
    const auto& r = system.radii();
    const auto& ids = system.ids();
    const dem::SystemConfig<Dim>& cfg = system.config();
    scalar rMax = 0;
    for (const double ri : r) rMax = max(rMax, ri);

    // Cell list of cells at least a diameter wide over the periodic box
    // (the mesh bounds), minimum image along periodic axes
    std::array<long, Dim> nc;
    DemVec L, h;
    for (int k = 0; k < Dim; ++k)
    {
        L[k] = cfg.boxUpper[k] - cfg.boxLower[k];
        nc[k] = std::max(1L, long(std::floor(L[k]/(2*rMax))));
        h[k] = L[k]/nc[k];
    }
    auto cellOf = [&](const DemVec& xi, int k)
    {
        return std::min(nc[k] - 1, std::max(0L, long(std::floor((xi[k] - cfg.boxLower[k])/h[k]))));
    };
    auto key = [&](const std::array<long, Dim>& c)
    {
        long kk = 0;
        for (int k = Dim - 1; k >= 0; --k) kk = kk*nc[k] + c[k];
        return kk;
    };
    std::vector<std::pair<long, std::size_t>> sorted(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        std::array<long, Dim> c;
        for (int k = 0; k < Dim; ++k) c[k] = cellOf(x[i], k);
        sorted[i] = {key(c), i};
    }
    std::sort(sorted.begin(), sorted.end());

    // Neighbour cell offsets per axis, wrapped and without duplicates
    for (std::size_t i = 0; i < n; ++i)
    {
        std::array<std::vector<long>, Dim> cells;
        for (int k = 0; k < Dim; ++k)
        {
            const long ci = cellOf(x[i], k);
            for (long o = -1; o <= 1; ++o)
            {
                long c = ci + o;
                if (cfg.periodic[k]) c = ((c % nc[k]) + nc[k]) % nc[k];
                if (c < 0 || c >= nc[k]) continue;
                if (std::find(cells[k].begin(), cells[k].end(), c) == cells[k].end()) cells[k].push_back(c);
            }
        }
        std::array<std::size_t, Dim> at{};
        while (true)
        {
            std::array<long, Dim> c;
            for (int k = 0; k < Dim; ++k) c[k] = cells[k][at[k]];
            const long kc = key(c);
            auto lo = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(kc, std::size_t(0)));
            for (auto it = lo; it != sorted.end() && it->first == kc; ++it)
            {
                const std::size_t j = it->second;
                if (j <= i) continue;
                DemVec d = x[j] - x[i];
                for (int k = 0; k < Dim; ++k)
                {
                    if (cfg.periodic[k]) d[k] -= L[k]*std::round(d[k]/L[k]);
                }
                const scalar overlap = r[i] + r[j] - d.norm();
                const scalar relative = overlap/min(r[i], r[j]);
                if (relative > tolerance)
                {
                    ++result.count;
                    if (relative > result.relative)
                    {
                        result.relative = relative;
                        result.overlap = overlap;
                        result.idA = min(ids[i], ids[j]);
                        result.idB = max(ids[i], ids[j]);
                    }
                }
            }
            int k = 0;
            while (k < Dim && ++at[k] == cells[k].size()) at[k++] = 0;
            if (k == Dim) break;
        }
    }
    return result;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::checkOverlaps(const dem::SystemConfig<Dim>& config)
{
    const fileName file(mesh_.time().timePath()/"particles");
    const overlapSummary start(findOverlaps(*system_, overlapTolerance_));
    if (!start.count) return;
    if (!relaxOverlaps_)
    {
        FatalErrorInFunction
            << start.count << " pairs of particles overlap by more than overlapTolerance "
            << overlapTolerance_ << " of the smaller radius in " << file << ";" << nl
            << "    largest overlap " << start.overlap << " m (" << start.relative
            << " of the smaller radius), particle ids " << start.idA << " and " << start.idB << "." << nl
            << "    Move or remove them, seed again (seedParticles), raise overlapTolerance"
            << " (valid [0, 1]) or set relaxOverlaps true in constant/demProperties to push"
            << " them apart before the run" << exit(FatalError);
    }

    // Push them apart with the DEM alone: no fluid, gravity or lubrication,
    // strong damping, velocities zeroed every chunk; walls and periodicity
    // as in the run
    dem::SystemConfig<Dim> rc(config);
    rc.gravity = DemVec::Zero();
    rc.buoyancy = false;
    rc.rotation = false;
    rc.contact.lubrication = false;
    rc.contact.restitution = 0.1;
    rc.contact.tangentialModel = dem::TangentialModel::frictionless;
    dem::System<Dim> relax(rc);
    for (std::size_t i = 0; i < system_->size(); ++i)
    {
        relax.addParticle(system_->ids()[i], system_->positions()[i], DemVec::Zero(),
            system_->radii()[i], system_->radii()[i], density_);
    }
    const scalar step = 0.5*relax.criticalTimeStep().criticalStep;
    const int chunk = 50, maxChunks = 200;
    int chunks = 0;
    overlapSummary now(start);
    while (now.count && chunks < maxChunks)
    {
        relax.advance(chunk*step, chunk);
        for (std::size_t i = 0; i < relax.size(); ++i) relax.setVelocity(i, DemVec::Zero());
        ++chunks;
        now = findOverlaps(relax, 0.5*overlapTolerance_);
    }
    const overlapSummary after(findOverlaps(relax, overlapTolerance_));
    if (after.count)
    {
        FatalErrorInFunction
            << "relaxOverlaps: " << start.count << " pairs overlapped by more than overlapTolerance "
            << overlapTolerance_ << " in " << file << "; after " << chunks*chunk
            << " DEM steps without fluid " << after.count << " still do (largest " << after.relative
            << " of the smaller radius, ids " << after.idA << " and " << after.idB << ")." << nl
            << "    The packing is too dense: seed fewer particles (seedParticles)"
            << exit(FatalError);
    }

    // Back to the run's system, by id; every particle must still be inside
    scalar moved = 0;
    std::vector<std::size_t> at(nextId_, 0);
    for (std::size_t j = 0; j < relax.size(); ++j) at[relax.ids()[j]] = j;
    for (std::size_t i = 0; i < system_->size(); ++i)
    {
        const label idi = system_->ids()[i];
        const DemVec xNew = relax.positions()[at[idi]];
        moved = max(moved, scalar((xNew - system_->positions()[i]).norm()/system_->radii()[i]));
        system_->setPosition(i, xNew);
        const label c = locate(toFoamPoint(xNew), cellOfId_[idi]);
        if (c < 0)
        {
            FatalErrorInFunction
                << "relaxOverlaps pushed particle id " << idi << " out of the mesh, to "
                << toFoamPoint(xNew) << ": seed fewer particles (seedParticles)" << exit(FatalError);
        }
        cellOfId_[idi] = c;
    }
    Info<< "relaxOverlaps: " << start.count << " pairs overlapped by more than overlapTolerance "
        << overlapTolerance_ << " (largest " << start.relative << " of the smaller radius, ids "
        << start.idA << " and " << start.idB << "); pushed apart in " << chunks*chunk
        << " DEM steps without fluid (restitution 0.1, velocities zeroed every " << chunk
        << " steps): largest overlap now " << findOverlaps(*system_, 0).relative
        << " of the smaller radius, largest displacement " << moved << " radii" << nl << endl;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::checkParticleStates(const char* when) const
{
    const auto& ids = system_->ids();
    for (std::size_t i = 0; i < system_->size(); ++i)
    {
        const point x = toFoamPoint(system_->positions()[i]);
        const vector v = toFoam(system_->velocities()[i]);
        if (finiteVector(x) && !runaway(v)) continue;
        const label c = cellOfId_[ids[i]];
        FatalErrorInFunction
            << "particle id " << ids[i] << " at position " << x << " has velocity " << v
            << ": not finite or faster than " << runawaySpeed << " m/s, at time "
            << mesh_.time().timeName() << " " << when << "; last located in cell " << c;
        if (c >= 0) FatalError << " (centre " << mesh_.C()[c] << ", fluid velocity " << fields_.U[c] << ")";
        FatalError
            << "." << nl << "    The run is diverging: reduce deltaT (system/controlDict) or raise"
            << " nSubsteps (constant/couplingProperties), check the contact stiffness and"
            << " the driving pressure" << exit(FatalError);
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
    recycle_(false),
    inletPatch_(-1),
    density_(0),
    apparentRadiusRatio_(1),
    collisionTime_(0),
    overlapTolerance_(0.01),
    relaxOverlaps_(false),
    freshStart_(true),
    drag_(dragModel::New(couplingDict_)),
    porosity_(porosityModel::New(couplingDict_, mesh_)),
    search_(mesh_),
    zMid_(0.5*(mesh_.bounds().min().z() + mesh_.bounds().max().z())),
    nextId_(0),
    nLeft_(0),
    nRecycled_(0),
    mappedVolume_(0),
    particleVolume_(0),
    clippedVolume_(0),
    momentumImbalance_(0),
    frozen_(false)
{
    const dictionary& cd = couplingDict_;
    checkKeywords(cd, {"FoamFile", "nSubsteps", "dragModel", "porosityModel", "porosityMin",
        "interpolation", "recycleOutflow", "inletPatch", "frozenParticles", "dividedCoeffs",
        "diffusionCoeffs", "centreCellCoeffs", "ErgunWenYuCoeffs", "DiFeliceCoeffs"});
    nSubsteps_ = label(readScalar(cd, "nSubsteps", 100, 1, 1e7, false, false, "DEM substeps per fluid step"));
    porosityMin_ = readScalar(cd, "porosityMin", 0.2, 0, 1, true, true, "eps_min, the porosity clip");
    interpolationScheme_ = readChoice(cd, "interpolation", "cellPoint", {"cell", "cellPoint", "cellPointFace"});
    recycle_ = cd.getOrDefault<bool>("recycleOutflow", false);
    frozen_ = cd.getOrDefault<bool>("frozenParticles", false);
    if (recycle_)
    {
        const word inletName(cd.getOrDefault<word>("inletPatch", "inlet"));
        inletPatch_ = mesh_.boundaryMesh().findPatchID(inletName);
        if (inletPatch_ < 0)
        {
            FatalIOErrorInFunction(cd)
                << "inletPatch " << inletName << " is not a patch of the mesh; patches: "
                << mesh_.boundaryMesh().names() << exit(FatalIOError);
        }
    }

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
    if (freshStart_) checkOverlaps(config);

    const dem::TimeStepLimit limit(system_->criticalTimeStep());
    Info<< "DEM (" << Dim << "D): " << system_->size() << " particles, "
        << config.walls.size() << " walls, substep "
        << mesh_.time().deltaTValue()/nSubsteps_ << " s (" << nSubsteps_
        << " per fluid step), critical step " << limit.criticalStep << " s ("
        << limit.mechanism.c_str() << ")" << nl << endl;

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
    setFluidForces();
    if (frozen_)
    {
        updateCouplingFields();
        Info<< "DEM: " << system_->size() << " particles held fixed" << nl;
        reportExchange();
        return;
    }
    try
    {
        system_->advance(dt, nSubsteps_);
    }
    catch (const dem::UnstableTimeStep& e)
    {
        FatalErrorInFunction
            << "DEM substep " << e.requestedStep() << " s (deltaT " << dt << " / nSubsteps "
            << nSubsteps_ << ") exceeds the critical step " << e.criticalStep() << " s of the "
            << e.mechanism().c_str() << "." << nl << "    Raise nSubsteps in constant/couplingProperties to at least "
            << label(std::ceil(dt/e.criticalStep())) << " or reduce deltaT in system/controlDict."
            << exit(FatalError);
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
    handleParticlesOutsideMesh();
    reinjectWaiting();
    updateCouplingFields();

    const dem::ContactCounts cc(system_->contactCounts());
    Info<< "DEM: " << system_->size() << " particles, contacts " << cc.particleParticle
        << " particle-particle " << cc.particleWall << " particle-wall, left " << nLeft_
        << " recycled " << nRecycled_ << " waiting " << waiting_.size()
        << ", kinetic energy " << system_->kineticEnergy() << " J" << nl;
    reportExchange();
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::reportExchange() const
{
    Info<< "DEM: solid volume mapped " << mappedVolume_ << " of " << particleVolume_
        << " m3, relative error " << (mappedVolume_ - particleVolume_)/max(particleVolume_, VSMALL)
        << " (clipped at porosityMin " << clippedVolume_ << "), momentum exchange imbalance "
        << momentumImbalance_ << endl;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::updateCouplingFields()
{
    mapPorosity();
    mapSource();
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::particleCells
(
    List<point>& centres, scalarList& radii, labelList& cells
) const
{
    const std::size_t n = system_->size();
    const auto& ids = system_->ids();
    centres.setSize(n);
    radii.setSize(n);
    cells.setSize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        centres[i] = toFoamPoint(system_->positions()[i]);
        radii[i] = system_->radii()[i];
        cells[i] = cellOfId_[ids[i]];
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::mapPorosity()
{
    List<point> centres;
    scalarList radii;
    labelList cells;
    particleCells(centres, radii, cells);
    const scalarField& V = mesh_.V();
    scalarField solid(mesh_.nCells(), Zero);
    porosity_->solidVolume(centres, radii, cells, search_, solid);
    mappedVolume_ = sum(solid);
    particleVolume_ = 0;
    for (const scalar r : radii) particleVolume_ += sphereVolume(r);

    scalarField& eps = fields_.porosity.primitiveFieldRef();
    eps = 1 - solid/V;
    clippedVolume_ = sum(max(porosityMin_ - eps, scalar(0))*V);
    eps = max(eps, porosityMin_);
    fields_.porosity.correctBoundaryConditions();
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::mapSource()
{
    const std::size_t n = system_->size();
    const auto& ids = system_->ids();
    const scalarField& V = mesh_.V();
    labelList cells(n);
    for (std::size_t i = 0; i < n; ++i) cells[i] = cellOfId_[ids[i]];

    // Time-averaged drag of the last advance to the fluid, split so that
    // at the current U it is exactly minus the sum of particle drags
    scalarField& Kc = fields_.particleDragCoeff.primitiveFieldRef();
    vectorField& Fc = fields_.particleForceExplicit.primitiveFieldRef();
    Kc = 0;
    vectorField dragSum(mesh_.nCells(), Zero);
    vector totalDrag(Zero);
    if (system_->time() > 0 || frozen_)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            const vector F = frozen_
              ? vector(KOfId_[ids[i]]*(uFluidOfId_[ids[i]] - toFoam(system_->velocities()[i])))
              : toFoam(system_->averageDragForce(i));
            dragSum[cells[i]] += F;
            totalDrag += F;
            Kc[cells[i]] += KOfId_[ids[i]];
        }
    }
    const vectorField& U = fields_.U.primitiveField();
    Kc /= V;
    Fc = (-dragSum)/V + Kc*U;
    fields_.particleDragCoeff.correctBoundaryConditions();
    fields_.particleForceExplicit.correctBoundaryConditions();

    const vector fluidTotal = sum((Fc - Kc*U)*V);
    momentumImbalance_ = mag(fluidTotal + totalDrag)/max(mag(totalDrag), VSMALL);
}


template<int Dim>
Foam::labelList Foam::slurry::demCloudImpl<Dim>::ids() const
{
    labelList l(system_->size());
    forAll(l, i) l[i] = label(system_->ids()[i]);
    return l;
}


template<int Dim>
Foam::pointField Foam::slurry::demCloudImpl<Dim>::positions() const
{
    pointField l(system_->size());
    forAll(l, i) l[i] = toFoamPoint(system_->positions()[i]);
    return l;
}


template<int Dim>
Foam::vectorField Foam::slurry::demCloudImpl<Dim>::velocities() const
{
    vectorField l(system_->size());
    forAll(l, i) l[i] = toFoam(system_->velocities()[i]);
    return l;
}


template<int Dim>
Foam::scalarField Foam::slurry::demCloudImpl<Dim>::radii() const
{
    scalarField l(system_->size());
    forAll(l, i) l[i] = system_->radii()[i];
    return l;
}


template<int Dim>
Foam::labelList Foam::slurry::demCloudImpl<Dim>::contactsPerParticle() const
{
    const std::vector<int> c(system_->contactsPerParticle());
    labelList l(c.size());
    forAll(l, i) l[i] = c[i];
    return l;
}


template<int Dim>
Foam::labelPair Foam::slurry::demCloudImpl<Dim>::contactCounts() const
{
    const dem::ContactCounts c(system_->contactCounts());
    return labelPair(label(c.particleParticle), label(c.particleWall));
}


template<int Dim>
bool Foam::slurry::demCloudImpl<Dim>::writeData(Ostream& os) const
{
    os.precision(17);
    const std::size_t n = system_->size();
    const auto& ids = system_->ids();
    labelList id(n);
    vectorField position(n), velocity(n), omega(n);
    scalarField radius(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        id[i] = ids[i];
        position[i] = toFoamPoint(system_->positions()[i]);
        velocity[i] = toFoam(system_->velocities()[i]);
        omega[i] = spinToFoam(system_->angularVelocities()[i]);
        radius[i] = system_->radii()[i];
    }
    os.writeEntry("nParticles", label(n));
    os.writeEntry("nextId", nextId_);
    os.writeEntry("id", id);
    os.writeEntry("position", position);
    os.writeEntry("velocity", velocity);
    os.writeEntry("angularVelocity", omega);
    os.writeEntry("radius", radius);

    os.beginBlock("statistics");
    os.writeEntry("left", nLeft_);
    os.writeEntry("recycled", nRecycled_);
    os.writeEntry("waiting", waiting_.size());
    os.endBlock();

    labelList wId(waiting_.size());
    vectorField wX(waiting_.size()), wV(waiting_.size());
    scalarField wR(waiting_.size());
    forAll(waiting_, i)
    {
        wId[i] = waiting_[i].id; wX[i] = waiting_[i].position;
        wV[i] = waiting_[i].velocity; wR[i] = waiting_[i].radius;
    }
    os.writeEntry("waitingId", wId);
    os.writeEntry("waitingPosition", wX);
    os.writeEntry("waitingVelocity", wV);
    os.writeEntry("waitingRadius", wR);

    const std::vector<dem::ContactHistoryRecord> h(system_->exportContactHistory());
    labelList hp(h.size()), hq(h.size());
    boolList hw(h.size());
    vectorField hs(h.size());
    forAll(hp, i)
    {
        hp[i] = h[i].particle; hq[i] = h[i].partner; hw[i] = h[i].isWall;
        hs[i] = vector(h[i].stretch[0], h[i].stretch[1], h[i].stretch[2]);
    }
    os.writeEntry("historyParticle", hp);
    os.writeEntry("historyPartner", hq);
    os.writeEntry("historyIsWall", hw);
    os.writeEntry("historyStretch", hs);

    // Integrator state for an exact restart
    const dem::SystemState<Dim> state(system_->exportState());
    vectorField force(n), torque(n);
    // Empty when the neighbour list is to be rebuilt anyway
    vectorField reference(state.referencePosition.size());
    for (std::size_t i = 0; i < n; ++i)
    {
        force[i] = toFoam(state.force[i]);
        torque[i] = spinToFoam(state.torque[i]);
    }
    forAll(reference, i) reference[i] = toFoamPoint(state.referencePosition[i]);
    os.writeEntry("force", force);
    os.writeEntry("torque", torque);
    os.writeEntry("referencePosition", reference);
    os.writeEntry("forcesValid", state.forcesValid);
    os.writeEntry("demTime", state.time);
    return os.good();
}


template<int Dim>
bool Foam::slurry::demCloudImpl<Dim>::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    writeVtk();
    // ASCII with round-trip precision: the restart reads back the same
    // doubles (binary lists inside a dictionary do not read back in v1912).
    // Written to particles.tmp and renamed when complete: a killed run
    // leaves no particles file that looks valid (see checkStartTime)
    // Into the current time directory, as regIOobject::writeObject does
    const_cast<demCloudImpl<Dim>&>(*this).instance() = mesh_.time().timeName();
    mkDir(path());
    const word ext(cmp == IOstream::COMPRESSED ? ".gz" : "");
    const fileName file(objectPath());
    const fileName tmp(file + ".tmp");
    bool ok = false;
    {
        OFstream os(tmp, IOstream::ASCII, ver, cmp);
        ok = os.good() && writeHeader(os) && writeData(os);
        IOobject::writeEndDivider(os);
        ok = ok && os.good();
    }
    if (!ok)
    {
        FatalErrorInFunction
            << "could not write " << tmp << ext << exit(FatalError);
    }
    if (!Foam::mv(tmp + ext, file + ext))
    {
        FatalErrorInFunction
            << "could not rename " << tmp << ext << " to " << file << ext << exit(FatalError);
    }
    return true;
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


void Foam::slurry::demCloud::checkStartTime(const Time& runTime)
{
    const fileName file(runTime.timePath()/"particles");
    if (isFile(file)) return;
    const word prev(previousCompleteTime(runTime));
    if (prev.empty())
    {
        FatalErrorInFunction
            << "no particles file " << file << " at the start time " << runTime.timeName()
            << " (the case has constant/demProperties)." << nl
            << "    Seed the particles first: seedParticles (system/seedParticlesDict)"
            << exit(FatalError);
    }
    FatalErrorInFunction
        << "time directory " << runTime.timePath() << " has no particles file: it is"
        << " incomplete (a run stopped while writing it; slurryDemFoam writes the"
        << " particles last, under a temporary name" << (isFile(file + ".tmp") ? ", left there" : "")
        << ")." << nl << restartHint(runTime).c_str() << exit(FatalError);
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
