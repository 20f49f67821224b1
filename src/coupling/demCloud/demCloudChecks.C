/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: the start-up checks: gravity, grains against walls and
    boundaries, overlaps between grains, the particle states.
    Included by demCloudImpl.C (one translation unit, one instantiation).

\*---------------------------------------------------------------------------*/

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
void Foam::slurry::demCloudImpl<Dim>::checkSkin(const dem::SystemConfig<Dim>& config) const
{
    // (every processor holds all grains here: the same answer on each)
    scalar apparent = 0, reach = 0;
    for (const double a : system_->apparentRadii()) apparent = max(apparent, a);
    const std::vector<double>& reachRadii =
        config.contact.lubrication ? system_->apparentRadii() : system_->radii();
    for (const double a : reachRadii) reach = max(reach, a);
    if (!(apparent > 0)) return;
    const bool automatic = !(config.skin > 0);
    if (!automatic && config.skin > 10*apparent)
    {
        FatalIOErrorInFunction(demDict_)
            << "keyword skin = " << config.skin << " m in " << demDict_.objectPath()
            << " is more than 10 apparent radii of the grains (the largest " << apparent
            << " m): the neighbour list would hold far more pairs than can touch, and"
            << " every substep tests them; valid (0, " << 10*apparent << "] m, or 0 for"
            << " automatic (" << system_->automaticSkin() << " m here)" << exit(FatalIOError);
    }
    const scalar skin = automatic ? system_->automaticSkin() : config.skin;
    const char* axis[3] = {"x", "y", "z"};
    for (int k = 0; k < Dim; ++k)
    {
        if (!config.periodic[k]) continue;
        const scalar length = config.boxUpper[k] - config.boxLower[k];
        const scalar needed = 2*(2*reach + skin);
        if (length >= needed) continue;
        if (!automatic)
        {
            FatalIOErrorInFunction(demDict_)
                << "keyword skin = " << config.skin << " m in " << demDict_.objectPath()
                << " is too large for the periodic length " << length << " m along "
                << axis[k] << ": the neighbour list needs it to hold twice its reach,"
                << " 2 (2 x " << reach << " + skin) = " << needed << " m (" << reach
                << " m the largest " << (config.contact.lubrication ? "apparent " : "")
                << "radius); valid (0, " << 0.5*length - 2*reach << "] m, or 0 for automatic"
                << exit(FatalIOError);
        }
        FatalErrorInFunction
            << "the periodic length " << length << " m along " << axis[k] << " (the mesh's"
            << " cyclic patches) is too short for grains of " << reach << " m "
            << (config.contact.lubrication ? "apparent " : "") << "radius: the neighbour"
            << " list needs it to hold twice its reach, 2 (2 x " << reach << " + skin) = "
            << needed << " m with the smallest automatic skin (" << skin << " m, a quarter"
            << " of the apparent radius). Lengthen the periodic box to at least " << needed
            << " m (system/blockMeshDict)" << exit(FatalError);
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


// ************************************************************************* //
