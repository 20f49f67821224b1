/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl in parallel runs (mpirun -np N slurryDemFoam -parallel):
    the distribution of the particles at start-up, the physical patch and
    particle cells near processor boundaries, and the gathering for
    output.

    The exchange itself (migration, ghosts) is demCloudDomainExchange.C.

    Included by demCloudImpl.C (one translation unit, one instantiation).

\*---------------------------------------------------------------------------*/

#include "processorPolyPatch.H"

// * * * * * * * * * * * * * * Private Functions * * * * * * * * * * * * * //

template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::distributeAtStart()
{
    // Every processor read all particles of the undecomposed file (in the
    // file's order); each keeps those in its cells, the lowest rank if a
    // centre is found by two
    const label n = label(system_->size());
    const label me = Pstream::myProcNo();
    labelList owner(n, labelMax);
    std::vector<std::size_t> others;
    for (label i = 0; i < n; ++i)
    {
        const point x = toFoamPoint(system_->positions()[i]);
        const label c = search_.findCell(x, -1, true);
        if (c >= 0)
        {
            owner[i] = me;
            cellOfId_[system_->ids()[i]] = c;
        }
    }
    Pstream::listCombineGather(owner, minEqOp<label>());
    Pstream::listCombineScatter(owner);
    label nOutside = 0, firstOutside = -1;
    for (label i = 0; i < n; ++i)
    {
        if (owner[i] == labelMax)
        {
            if (firstOutside < 0) firstOutside = i;
            if (nOutside++ < 5)
            {
                SeriousErrorInFunction
                    << "particle id " << system_->ids()[i] << " at "
                    << toFoamPoint(system_->positions()[i]) << " is outside the mesh" << endl;
            }
        }
        if (owner[i] != me)
        {
            others.push_back(std::size_t(i));
            cellOfId_[system_->ids()[i]] = -1;
        }
    }
    if (nOutside)
    {
        FatalErrorInFunction
            << nOutside << " of " << n << " particles of "
            << mesh_.time().globalPath()/mesh_.time().timeName()/"particles"
            << " are outside the mesh (no processor's cells hold them), the first particle id "
            << system_->ids()[firstOutside] << " at " << toFoamPoint(system_->positions()[firstOutside])
            << "." << nl << "    Move or remove them, or seed again (seedParticles); the mesh"
            << " is the processor directories' (decomposePar -force after blockMesh)"
            << exit(FatalError);
    }
    system_->handOverParticles(others);
    globalCount_ = n;
    const label kept = returnReduce(label(system_->size()), sumOp<label>());
    if (kept != n)
    {
        FatalErrorInFunction
            << "distributing the " << n << " particles of " << mesh_.time().timeName()
            << "/particles over " << Pstream::nProcs() << " processors kept " << kept
            << exit(FatalError);
    }
    // Only the master carries the counters of the file (sums are global)
    if (!Pstream::master())
    {
        nLeft_ = 0;
    }

    exchange_.reset(new exchange(*this));
    system_->setDomainExchange(exchange_.get());
    system_->importContactHistory(startHistory_);
    startHistory_.clear();
    system_->redistribute();
    Info<< "DEM parallel: " << n << " particles over " << Pstream::nProcs()
        << " processors (" << returnReduce(label(system_->size()), minOp<label>()) << " to "
        << returnReduce(label(system_->size()), maxOp<label>()) << " per processor), ghost range "
        << exchange_->range() << " m, "
        << returnReduce(label(system_->ghostCount()), sumOp<label>()) << " ghosts" << endl;
}


template<int Dim>
Foam::label Foam::slurry::demCloudImpl<Dim>::physicalPatchNear(const point& x) const
{
    // Nearest face centre over the non-processor patches (few particles
    // leave the mesh per step: a plain scan)
    scalar best = GREAT;
    label bestPatch = -1;
    forAll(mesh_.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh_.boundaryMesh()[patchi];
        if (isA<processorPolyPatch>(pp)) continue;
        forAll(pp, facei)
        {
            const scalar d = magSqr(pp.faceCentres()[facei] - x);
            if (d < best)
            {
                best = d;
                bestPatch = patchi;
            }
        }
    }
    // (the particle left through this processor's part of the boundary:
    // it was in one of its cells at the last step)
    return bestPatch;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::particleCellsWithGhosts
(
    List<point>& centres, scalarList& radii, labelList& cells
) const
{
    particleCells(centres, radii, cells);
    const label nOwned = centres.size();
    const label nGhosts = label(system_->ghostCount());
    centres.setSize(nOwned + nGhosts);
    radii.setSize(nOwned + nGhosts);
    cells.setSize(nOwned + nGhosts);
    for (label g = 0; g < nGhosts; ++g)
    {
        const std::size_t k = std::size_t(nOwned + g);
        // As the owner has it (inside the periodic box): a sphere across a
        // periodic seam maps as in a serial run (the part beyond the seam
        // stays in the owner's centre cell)
        centres[nOwned + g] = toFoamPoint(system_->positions()[k]);
        radii[nOwned + g] = system_->radii()[k];
        cells[nOwned + g] = -1;
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::gatherParticles(gathered& g, bool withHistory) const
{
    // Each processor's owned particles (and the contacts it lists, a
    // contact with a ghost from the side of the lower id) to the master,
    // sorted by id there: the file does not depend on the decomposition
    const label nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
    const std::size_t n = system_->size();
    const dem::SystemState<Dim> state(system_->exportState());
    const std::vector<int> contacts(system_->contactsPerParticle());
    List<labelList> id(nProcs), cont(nProcs);
    List<pointField> pos(nProcs);
    List<vectorField> vel(nProcs), om(nProcs), frc(nProcs), trq(nProcs);
    List<scalarField> rad(nProcs);
    id[me].setSize(n); cont[me].setSize(n); pos[me].setSize(n); vel[me].setSize(n);
    om[me].setSize(n); frc[me].setSize(n); trq[me].setSize(n); rad[me].setSize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        id[me][i] = label(system_->ids()[i]);
        pos[me][i] = toFoamPoint(system_->positions()[i]);
        vel[me][i] = toFoam(system_->velocities()[i]);
        om[me][i] = spinToFoam(system_->angularVelocities()[i]);
        rad[me][i] = system_->radii()[i];
        frc[me][i] = toFoam(state.force[i]);
        trq[me][i] = spinToFoam(state.torque[i]);
        cont[me][i] = contacts[i];
    }
    Pstream::gatherList(id); Pstream::gatherList(pos); Pstream::gatherList(vel);
    Pstream::gatherList(om); Pstream::gatherList(rad); Pstream::gatherList(frc);
    Pstream::gatherList(trq); Pstream::gatherList(cont);

    List<labelList> hp(nProcs), hq(nProcs);
    List<boolList> hw(nProcs);
    List<vectorField> hs(nProcs);
    if (withHistory)
    {
        labelList ownedIds(id[me]);
        Foam::sort(ownedIds);
        DynamicList<label> p, q;
        DynamicList<bool> w;
        DynamicList<vector> s;
        for (const dem::ContactHistoryRecord& h : state.contacts)
        {
            const bool partnerOwned = h.isWall
                || std::binary_search(ownedIds.begin(), ownedIds.end(), label(h.partner));
            if (!partnerOwned && h.partner < h.particle) continue;
            p.append(label(h.particle));
            q.append(label(h.partner));
            w.append(h.isWall);
            s.append(vector(h.stretch[0], h.stretch[1], h.stretch[2]));
        }
        hp[me] = p; hq[me] = q; hw[me] = w; hs[me] = s;
        Pstream::gatherList(hp); Pstream::gatherList(hq);
        Pstream::gatherList(hw); Pstream::gatherList(hs);
    }
    if (!Pstream::master()) return;

    const labelList allIds(ListListOps::combine<labelList>(id, accessOp<labelList>()));
    const labelList order(sortedOrder(allIds));
    auto byId = [&order](auto& field, const auto& parts)
    {
        using F = std::decay_t<decltype(field)>;
        const F all(ListListOps::combine<F>(parts, accessOp<F>()));
        field.setSize(all.size());
        forAll(order, k) field[k] = all[order[k]];
    };
    byId(g.position, pos);
    byId(g.velocity, vel);
    byId(g.omega, om);
    byId(g.radius, rad);
    byId(g.force, frc);
    byId(g.torque, trq);
    byId(g.contacts, cont);
    byId(g.id, id);
    if (withHistory)
    {
        g.hp = ListListOps::combine<labelList>(hp, accessOp<labelList>());
        g.hq = ListListOps::combine<labelList>(hq, accessOp<labelList>());
        g.hw = ListListOps::combine<boolList>(hw, accessOp<boolList>());
        g.hs = ListListOps::combine<vectorField>(hs, accessOp<vectorField>());
    }
}


// ************************************************************************* //
