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
    // (parallel: the master carries the file's counts, see distributeAtStart)
    boundary_->readState(file, !Pstream::parRun() || Pstream::master());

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
            << nOutside << " of " << n << " particles are outside the mesh" << exit(FatalIOError);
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
    const fileName file(mesh_.time().globalPath()/mesh_.time().timeName()/"particles");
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
            << " the driving pressure"
            << (explicitDrag_ ? "; with dragCoupling explicit (constant/couplingProperties),"
                " try dragCoupling semiImplicit" : "") << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //
