/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: reading the start particles (a particles file, or the
    restart of a run) and placing them in the mesh.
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
    tetOfId_.setSize(nextId_, -1);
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


// ************************************************************************* //
