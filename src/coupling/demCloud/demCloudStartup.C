/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: reading the particles and the start-up checks (overlaps,
    boundaries, particle states).
    Included by demCloudImpl.C (one translation unit, one instantiation).

\*---------------------------------------------------------------------------*/

template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::readParticles()
{
    // A truncated or garbled file stops with its name and the previous
    // complete time, not only the parser's complaint
    // Parallel runs read the undecomposed <case>/<time>/particles
    const fileName path(mesh_.time().globalPath()/mesh_.time().timeName()/"particles");
    if (Pstream::parRun() && returnReduce(isFile(mesh_.time().timePath()/"particles"), orOp<bool>()))
    {
        FatalErrorInFunction
            << "a processor directory has a particles file (" << mesh_.time().timePath()/"particles"
            << " or another processor's): parallel runs read and write the undecomposed "
            << path << " only." << nl << "    Remove processor*/" << mesh_.time().timeName()
            << "/particles" << exit(FatalError);
    }
    checkDuplicates(path);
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
            IOobject
            (
                "particles",
                // parallel: the case's time directory (an absolute instance)
                Pstream::parRun() ? fileName(path.path()) : fileName(mesh_.time().timeName()),
                mesh_, IOobject::MUST_READ, IOobject::NO_WRITE, false
            )
        ));
        const dictionary& f = filePtr();
        id = f.get<labelList>("id");
        position = f.get<vectorField>("position");
        velocity = f.get<vectorField>("velocity");
        omega = f.getOrDefault<vectorField>("angularVelocity", vectorField(id.size(), Zero));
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

    // The file as a whole: every keyword known, counts integers and
    // consistent, ids unique, every value in range (restart state too)
    checkedDict pf(file);
    n = pf.integer("nParticles", -1, 0, labelMax/2, "number of particles");
    nextId_ = pf.integer("nextId", -1, 0, labelMax/2, "the next free particle id, > every id");
    for (const char* key :
    {
        "nParticles", "nextId", "id", "position", "velocity", "angularVelocity", "radius",
        "waitingId", "waitingPosition", "waitingVelocity", "waitingRadius", "historyParticle",
        "historyPartner", "historyIsWall", "historyStretch", "force", "torque",
        "referencePosition", "forcesValid", "demTime"
    })
    {
        if (!pf.found(key) && (word(key) == "nParticles" || word(key) == "nextId"))
        {
            FatalIOErrorInFunction(file)
                << "missing keyword " << key << " in " << path << ": the file is truncated or"
                << " corrupt" << nl << restartHint(mesh_.time()).c_str() << exit(FatalIOError);
        }
        pf.allow(key);
    }
    pf.allow("statistics");
    pf.allow("feedState");
    pf.checkUnknown();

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

    checkedDict stats(pf.optionalSubDict("statistics"));
    nLeft_ = stats.integer("left", 0, 0, labelMax/2, "particles that left so far");
    stats.integer("recycled", 0, 0, labelMax/2, "particles re-injected so far");
    stats.integer("fed", 0, 0, labelMax/2, "particles fed at the inlet so far");
    const label nWaitingStat = stats.integer("waiting", -1, 0, labelMax/2, "particles waiting for re-injection");
    stats.checkUnknown();

    // Ids unique (a repeated id would merge two grains' histories)
    {
        labelHashSet seen(2*n);
        forAll(id, i)
        {
            if (!seen.insert(id[i]))
            {
                FatalIOErrorInFunction(file)
                    << "particle id " << id[i] << " appears twice in " << path << " (entries "
                    << id.find(id[i]) << " and " << i << "): ids must be unique; renumber the"
                    << " particles or seed again (seedParticles)" << exit(FatalIOError);
            }
        }
    }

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
                << " (valid [" << minRadius << ", " << maxRadius << "] m)" << exit(FatalIOError);
        }
        if (radius[i] < minRadius || radius[i] > maxRadius)
        {
            FatalIOErrorInFunction(file)
                << "particle id " << id[i] << " has radius " << radius[i] << " m: out of range,"
                << " valid [" << minRadius << ", " << maxRadius << "] m (sand grains; below a"
                << " micrometre the DEM step would vanish)" << exit(FatalIOError);
        }
        // (components: a magnitude would overflow on absurd values)
        const scalar spin = cmptMax(cmptMag(omega[i]));
        if (!std::isfinite(spin) || spin*radius[i] > runawaySpeed)
        {
            FatalIOErrorInFunction(file)
                << "particle id " << id[i] << " has angularVelocity " << omega[i] << " rad/s: its"
                << " surface speed " << spin*radius[i] << " m/s (largest component) is faster than "
                << runawaySpeed << " m/s; valid: |angularVelocity| radius below " << runawaySpeed
                << " m/s" << exit(FatalIOError);
        }
        if (!finiteVector(position[i]) || runaway(velocity[i]) || !finiteVector(omega[i]))
        {
            FatalIOErrorInFunction(file)
                << "particle id " << id[i] << " has position " << position[i] << ", velocity "
                << velocity[i] << ", angularVelocity " << omega[i] << ": not finite or faster than "
                << runawaySpeed << " m/s; valid: finite values, speed below " << runawaySpeed << " m/s"
                << exit(FatalIOError);
        }
        if (Dim == 2)
        {
            // The 2D DEM moves in the slab's mid-plane: a position off the
            // slab, a velocity along z or a spin about x or y was dropped
            // in silence
            const boundBox& bb = mesh_.bounds();
            const scalar tol = 1e-9*max(bb.mag(), SMALL);
            const bool inSlab = position[i].z() >= bb.min().z() - tol
                && position[i].z() <= bb.max().z() + tol;
            if (!inSlab || velocity[i].z() != 0 || omega[i].x() != 0 || omega[i].y() != 0)
            {
                FatalIOErrorInFunction(file)
                    << "particle id " << id[i] << " has position " << position[i]
                    << ", velocity " << velocity[i] << ", angularVelocity " << omega[i]
                    << " in " << path << ": in this 2D mesh (z the empty direction) valid: z of"
                    << " the position in [" << bb.min().z() << ", " << bb.max().z()
                    << "] (the slab), velocity z component 0, angularVelocity about z only"
                    << " (x and y components 0)" << exit(FatalIOError);
            }
        }
        if (id[i] < 0 || id[i] >= nextId_)
        {
            FatalIOErrorInFunction(file)
                << "particle id " << id[i] << " outside [0, nextId = " << nextId_ << ")" << exit(FatalIOError);
        }
        point x = position[i];
        if (Dim == 2) x.z() = zMid_;
        // Parallel: every processor adds all particles; distributeAtStart
        // keeps each processor's own and checks that none is outside
        const label c = Pstream::parRun() ? -2 : locate(x, -1);
        if (c == -1)
        {
            if (nOutside++ < 5)
            {
                SeriousErrorInFunction << "particle id " << id[i] << " at " << x << " is outside the mesh" << endl;
            }
            continue;
        }
        cellOfId_[id[i]] = max(c, label(-1));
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
            << nOutside << " of " << n << " particles are outside the mesh (the ids and"
            << " positions above)." << nl << "    Move or remove them, or seed again"
            << " (seedParticles)" << exit(FatalIOError);
    }

    // Waiting for re-injection
    if (file.found("waitingId"))
    {
        const labelList wId(readList<labelList>(file, "waitingId"));
        const vectorField wX(readList<vectorField>(file, "waitingPosition"));
        const vectorField wV(readList<vectorField>(file, "waitingVelocity"));
        const scalarField wR(readList<scalarField>(file, "waitingRadius"));
        auto checkWaiting = [&](const char* name, label size)
        {
            if (size != wId.size())
            {
                FatalIOErrorInFunction(file)
                    << "list " << name << " has " << size << " entries, waitingId has "
                    << wId.size() << " in " << path << ": the waiting lists must be equally long;"
                    << " the file is truncated or corrupt" << nl
                    << restartHint(mesh_.time()).c_str() << exit(FatalIOError);
            }
        };
        checkWaiting("waitingPosition", wX.size());
        checkWaiting("waitingVelocity", wV.size());
        checkWaiting("waitingRadius", wR.size());
        if (nWaitingStat >= 0) checkWaiting("statistics.waiting (the count)", nWaitingStat);
        labelHashSet seen(id);
        forAll(wId, i)
        {
            if (wId[i] < 0 || wId[i] >= nextId_ || !seen.insert(wId[i]))
            {
                FatalIOErrorInFunction(file)
                    << "waiting particle id " << wId[i] << " in " << path << " is "
                    << (wId[i] < 0 || wId[i] >= nextId_ ? "outside [0, nextId)" : "also a particle or"
                    " waiting twice") << ": ids must be unique, in [0, nextId = " << nextId_ << ")"
                    << exit(FatalIOError);
            }
            if (!(wR[i] >= minRadius && wR[i] <= maxRadius) || !finiteVector(wX[i]) || runaway(wV[i]))
            {
                FatalIOErrorInFunction(file)
                    << "waiting particle id " << wId[i] << " in " << path << " has radius " << wR[i]
                    << ", position " << wX[i] << ", velocity " << wV[i] << "; valid: radius in ["
                    << minRadius << ", " << maxRadius << "] m, finite position, speed below "
                    << runawaySpeed << " m/s" << exit(FatalIOError);
            }
        }
    }
    else if (nWaitingStat > 0)
    {
        FatalIOErrorInFunction(file)
            << "statistics.waiting is " << nWaitingStat << " but " << path << " has no waitingId"
            << " list: the file is truncated or corrupt" << nl << restartHint(mesh_.time()).c_str()
            << exit(FatalIOError);
    }

    // The boundary model's own state (waiting list, feed), validated above;
    // in parallel the master carries the file's counts (distributeAtStart)
    boundary_->readState(file, !Pstream::parRun() || Pstream::master());

    // Tangential contact history, for an exact restart
    if (file.found("historyParticle"))
    {
        const labelList hp(readList<labelList>(file, "historyParticle"));
        const labelList hq(readList<labelList>(file, "historyPartner"));
        const boolList hw(readList<boolList>(file, "historyIsWall"));
        const vectorField hs(readList<vectorField>(file, "historyStretch"));
        if (hq.size() != hp.size() || hw.size() != hp.size() || hs.size() != hp.size())
        {
            FatalIOErrorInFunction(file)
                << "the contact history lists in " << path << " differ in length (historyParticle "
                << hp.size() << ", historyPartner " << hq.size() << ", historyIsWall " << hw.size()
                << ", historyStretch " << hs.size() << "): the file is truncated or corrupt" << nl
                << restartHint(mesh_.time()).c_str() << exit(FatalIOError);
        }
        const labelHashSet present(id);
        const label nWalls = label(system_->config().walls.size());
        std::vector<dem::ContactHistoryRecord> records(hp.size());
        forAll(hp, i)
        {
            const bool partnerOk = hw[i] ? (hq[i] >= 0 && hq[i] < nWalls) : present.found(hq[i]);
            if (!present.found(hp[i]) || !partnerOk || !finiteVector(hs[i]) || cmptMax(cmptMag(hs[i])) > 1)
            {
                FatalIOErrorInFunction(file)
                    << "contact history entry " << i << " in " << path << ": particle " << hp[i]
                    << ", partner " << hq[i] << (hw[i] ? " (a wall)" : "") << ", stretch " << hs[i]
                    << "; valid: a particle id of the file, a partner particle id of the file or"
                    << " a wall index in [0, " << nWalls << "), a finite stretch below 1 m" << nl
                    << restartHint(mesh_.time()).c_str() << exit(FatalIOError);
            }
            records[i] = {hp[i], hq[i], bool(hw[i]), {hs[i].x(), hs[i].y(), hs[i].z()}};
        }
        // Parallel: contacts between processors need the ghosts
        if (Pstream::parRun()) startHistory_ = records;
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
            for (label i = 0; i < n; ++i)
            {
                if (!finiteVector(force[i]) || !finiteVector(torque[i]))
                {
                    FatalIOErrorInFunction(file)
                        << "particle id " << id[i] << " in " << path << " has force " << force[i]
                        << ", torque " << torque[i] << ": not finite" << nl
                        << restartHint(mesh_.time()).c_str() << exit(FatalIOError);
                }
            }
            state.forcesValid = pf.onOff("forcesValid", false, "the forces belong to the positions");
            state.time = pf.requiredNumber("demTime", {0, GREAT, false, false}, "DEM time, s");
            // The grains' clock is the fluid's: a particles file copied
            // from another time (or another run) would restart the grains
            // of that time under these fields, in silence
            const scalar t = mesh_.time().value();
            const scalar tol = 0.5*mesh_.time().deltaTValue() + 1e-6*mag(t);
            if (!frozen_ && mag(state.time - t) > tol)
            {
                FatalIOErrorInFunction(file)
                    << "keyword demTime = " << state.time << " in " << path << " is not the"
                    << " time " << t << " of its directory (within " << tol << " s): the"
                    << " file belongs to another time or another run." << nl
                    << "    Put back the particles written at " << mesh_.time().timeName()
                    << ", or start from the time the file belongs to; a file without demTime"
                    << " (seedParticles') starts the grains afresh" << exit(FatalIOError);
            }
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
void Foam::slurry::demCloudImpl<Dim>::checkGravity(const uniformDimensionedVectorField& g) const
{
    const vector& v = g.value();
    if (!finiteVector(v) || cmptMax(cmptMag(v)) > 1e3)
    {
        FatalErrorInFunction
            << "gravity: keyword value = " << v << " in " << g.objectPath() << " is out of range: valid"
            << " finite components, each within 1000 m/s2" << exit(FatalError);
    }
    if (Dim == 2 && v.z() != 0)
    {
        FatalErrorInFunction
            << "gravity: keyword value = " << v << " in " << g.objectPath() << " has a component "
            << v.z() << " m/s2 along z, the empty direction of this 2D mesh: the grains"
            << " move in the x-y plane only and that component would be dropped." << nl
            << "    Give g in the plane of the mesh (e.g. (0 -9.81 0)), or use a 3D mesh"
            << exit(FatalError);
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::checkWallOverlaps() const
{
    // Every grain against every wall (once, at start or restart): a grain
    // inside a wall would be flung out at the first step, one wider than
    // the gap would run clipped. The contact law allows overlapTolerance.
    const fileName file(mesh_.time().globalPath()/mesh_.time().timeName()/"particles");
    const auto& walls = system_->config().walls;
    if (walls.empty()) return;
    const auto& x = system_->positions();
    const auto& r = system_->radii();
    const auto& ids = system_->ids();
    label nBad = 0;
    for (std::size_t i = 0; i < system_->size(); ++i)
    {
        // the deepest wall, and the deepest of those on the other side
        scalar d1 = GREAT, d2 = GREAT;
        DemVec n1 = DemVec::Zero();
        for (const auto& w : walls)
        {
            const DemVec dx = x[i] - dem::closestPoint(w, x[i]);
            if (dx.norm() < min(d1, r[i]))
            {
                d1 = dx.norm();
                n1 = dx;
            }
        }
        for (const auto& w : walls)
        {
            const DemVec dx = x[i] - dem::closestPoint(w, x[i]);
            if (dx.dot(n1) < 0 && dx.norm() < min(d2, r[i])) d2 = dx.norm();
        }
        if (d1 == GREAT) continue;
        const scalar overlap = r[i] - d1;
        if (d2 < GREAT && d1 + d2 < 2*r[i]*(1 - overlapTolerance_))
        {
            FatalErrorInFunction
                << "particle id " << ids[i] << " in " << file << " at " << toFoamPoint(x[i])
                << " has diameter " << 2*r[i] << " m, wider than the gap between the walls"
                << " there (" << d1 + d2 << " m): no grain may be wider than the channel." << nl
                << "    Seed smaller grains (seedParticles, system/seedParticlesDict) or widen"
                << " the channel (system/blockMeshDict)" << exit(FatalError);
        }
        if (overlap > overlapTolerance_*r[i])
        {
            if (nBad++ < 5)
            {
                SeriousErrorInFunction
                    << "particle id " << ids[i] << " at " << toFoamPoint(x[i]) << " (radius "
                    << r[i] << " m) overlaps a wall by " << overlap << " m (" << overlap/r[i]
                    << " of its radius)" << endl;
            }
        }
    }
    if (nBad)
    {
        FatalErrorInFunction
            << nBad << " particles in " << file << " overlap a wall by more than overlapTolerance "
            << overlapTolerance_ << " of their radius (constant/demProperties, valid [0, 1])." << nl
            << "    Move them inside the channel, or seed again (seedParticles: wallGap keeps"
            << " grains off the walls)" << exit(FatalError);
    }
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
                if (d.norm() <= 1e-9*(r[i] + r[j]))
                {
                    if (!result.coincident++)
                    {
                        result.coincidentA = min(ids[i], ids[j]);
                        result.coincidentB = max(ids[i], ids[j]);
                    }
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
    const fileName file(mesh_.time().globalPath()/mesh_.time().timeName()/"particles");
    const overlapSummary start(findOverlaps(*system_, overlapTolerance_));
    if (start.coincident)
    {
        FatalErrorInFunction
            << start.coincident << " pairs of particles in " << file << " sit at one point,"
            << " e.g. particle ids " << start.coincidentA << " and " << start.coincidentB
            << ": two grains at one point have no contact direction, not even relaxOverlaps"
            << " can push them apart." << nl << "    Remove one of each pair or seed again"
            << " (seedParticles)" << exit(FatalError);
    }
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
        // (parallel: distributeAtStart locates them all)
        const label c = Pstream::parRun() ? -2 : locate(toFoamPoint(xNew), cellOfId_[idi]);
        if (c == -1)
        {
            FatalErrorInFunction
                << "relaxOverlaps pushed particle id " << idi << " out of the mesh, to "
                << toFoamPoint(xNew) << ": seed fewer particles (seedParticles)" << exit(FatalError);
        }
        cellOfId_[idi] = max(c, label(-1));
    }
    Info<< "relaxOverlaps: " << start.count << " pairs overlapped by more than overlapTolerance "
        << overlapTolerance_ << " (largest " << start.relative << " of the smaller radius, ids "
        << start.idA << " and " << start.idB << "); pushed apart in " << chunks*chunk
        << " DEM steps without fluid (restitution 0.1, velocities zeroed every " << chunk
        << " steps): largest overlap now " << findOverlaps(*system_, 0).relative
        << " of the smaller radius, largest displacement " << moved << " radii" << nl << endl;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::checkParticleStates
(
    const char* when,
    const bool injected
) const
{
    const auto& ids = system_->ids();
    label bad = -1;
    for (std::size_t i = 0; i < system_->size() && bad < 0; ++i)
    {
        const point x = toFoamPoint(system_->positions()[i]);
        const vector v = toFoam(system_->velocities()[i]);
        if (!finiteVector(x) || runaway(v)) bad = label(i);
    }
    // Parallel: the stop decided by all processors together (one
    // reduction, every call is at the same point on all of them), the
    // master printing the message of the first processor holding such a
    // particle (parallelStop.H)
    if (Pstream::parRun() ? !returnReduce(bad >= 0, orOp<bool>()) : bad < 0) return;
    const char* function = FUNCTION_NAME;
    stopTogether
    (
        bad >= 0,
        [&]()
        {
            const std::size_t i = std::size_t(bad);
            const point x = toFoamPoint(system_->positions()[i]);
            const vector v = toFoam(system_->velocities()[i]);
            const label c = cellOfId_[ids[i]];
            FatalErrorIn(function)
                << "particle id " << ids[i] << " at position " << x << " has velocity " << v
                << ": not finite or faster than " << runawaySpeed << " m/s, at time "
                << mesh_.time().timeName() << " " << when << "; last located in cell " << c;
            if (c >= 0) FatalError << " (centre " << mesh_.C()[c] << ", fluid velocity " << fields_.U[c] << ")";
            if (injected)
            {
                // Checked before the substeps that follow: the grain came in so
                FatalError
                    << "." << nl << "    The particle boundary model put it there: check the"
                    << " velocity of particleBoundaryModel " << boundary_->type() << " ("
                    << boundary_->type() << "Coeffs in constant/couplingProperties; valid: finite,"
                    << " at most " << runawaySpeed << " m/s)" << exit(FatalError);
            }
            FatalError
                << "." << nl << "    The run is diverging: reduce deltaT (system/controlDict) or raise"
                << " nSubsteps (constant/couplingProperties), check the contact stiffness and"
                << " the driving pressure"
                << coupling_->divergenceHint() << exit(FatalError);
        }
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //
