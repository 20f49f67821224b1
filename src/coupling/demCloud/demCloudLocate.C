/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: where the grains are in the mesh. The convex cells (the
    exact porosity split's condition), locating a point from a seed cell,
    the wall faces and the distance to them, grains found outside the mesh
    after a step (left through an open patch, or through a wall: a stop),
    and the overlap test of an insertion. Included by demCloudImpl.C (one
    translation unit, one instantiation).

\*---------------------------------------------------------------------------*/

template<int Dim>
Foam::boolList Foam::slurry::demCloudImpl<Dim>::findConvexCells() const
{
    const vectorField& Sf = mesh_.faceAreas();
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& own = mesh_.faceOwner();
    const pointField& pts = mesh_.points();
    boolList convex(mesh_.nCells(), true);
    forAll(convex, c)
    {
        const labelList& cellPts = mesh_.cellPoints()[c];
        const scalar tol = 1e-8*Foam::cbrt(mesh_.V()[c]);
        for (const label f : mesh_.cells()[c])
        {
            const vector n = (own[f] == c ? 1 : -1)*Sf[f]/mag(Sf[f]);
            for (const label p : cellPts)
            {
                if (((pts[p] - Cf[f]) & n) > tol) convex[c] = false;
            }
        }
    }
    return convex;
}


template<int Dim>
Foam::label Foam::slurry::demCloudImpl<Dim>::locate(const point& x, label seed) const
{
    // Most grains stay in their cell from one fluid step to the next: in a
    // convex cell with planar faces, strictly inside every face plane is
    // inside the cell, which the search's tetrahedra would find too (at a
    // dozen times the cost)
    const auto insideConvex = [this](const point& p, const label c)
    {
        if (!convexCell_[c]) return false;
        const vectorField& Sf = mesh_.faceAreas();
        const vectorField& Cf = mesh_.faceCentres();
        const labelList& own = mesh_.faceOwner();
        for (const label f : mesh_.cells()[c])
        {
            if (((p - Cf[f]) & (own[f] == c ? Sf[f] : -Sf[f])) >= 0) return false;
        }
        return true;
    };
    if (seed >= 0 && insideConvex(x, seed)) return seed;
    if (seed < 0)
    {
        // No seed (start-up, a re-injection): the cell of the nearest
        // centre, or one of its neighbours, holds most points; the octree
        // of cells tests each candidate by its tetrahedra (about 1.8e5
        // instructions a grain on the 4 mm channel, a fifth of a short
        // run's start-up)
        const label nearest = search_.findNearestCell(x, -1, true);
        if (nearest >= 0)
        {
            if (insideConvex(x, nearest)) return nearest;
            for (const label c : mesh_.cellCells()[nearest])
            {
                if (insideConvex(x, c)) return c;
            }
        }
        // the octree, not a linear search over all cells
        return search_.findCell(x, -1, true);
    }
    label c = search_.findCell(x, seed, false);
    if (c < 0) c = search_.findCell(x, -1, true);
    return c;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::findWallFaces()
{
    wallFaces_.setSize(mesh_.nCells());
    const pointField& pts = mesh_.points();
    for (const fvPatch& patch : mesh_.boundary())
    {
        if (!isA<wallPolyPatch>(patch.patch())) continue;
        const scalarField W(channelWalls::width(patch));
        const vectorField n(-patch.nf());
        const labelUList& cells = patch.faceCells();
        forAll(cells, i)
        {
            wallFaceOfCell w{patch.Cf()[i], n[i], W[i], GREAT, -GREAT};
            for (const label p : mesh_.cellPoints()[cells[i]])
            {
                const scalar s = (pts[p] - w.centre) & w.normal;
                w.a = min(w.a, s);
                w.b = max(w.b, s);
            }
            w.a = max(w.a, scalar(0));
            w.b = min(w.b, w.width);
            wallFaces_[cells[i]].append(w);
        }
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::handleParticlesOutsideMesh()
{
    if (exchange_)
    {
        // Particles that moved into another processor's cells since the
        // last rebuild migrate now (the coupling maps each in a local cell)
        bool outside = false;
        for (std::size_t i = 0; i < system_->size() && !outside; ++i)
        {
            const label id = system_->ids()[i];
            const label c = locate(toFoamPoint(system_->positions()[i]), cellOfId_[id]);
            if (c >= 0) cellOfId_[id] = c;
            else outside = true;
        }
        if (returnReduce(outside, orOp<bool>())) system_->redistribute();
    }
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
        // Which boundary did it cross? (not a processor boundary: no
        // processor found it)
        label patchi = -1;
        if (exchange_)
        {
            patchi = physicalPatchNear(xi);
        }
        else
        {
            const label facei = search_.findNearestBoundaryFace(xi, cellOfId_[ids[i]] >= 0 ? mesh_.cells()[cellOfId_[ids[i]]][0] : -1);
            patchi = facei >= 0 ? mesh_.boundaryMesh().whichPatch(facei) : -1;
        }
        const polyPatch* pp = patchi >= 0 ? &mesh_.boundaryMesh()[patchi] : nullptr;
        if (!pp || isA<wallPolyPatch>(*pp) || pp->coupled() || isA<emptyPolyPatch>(*pp))
        {
            FatalErrorInFunction
                << "particle id " << ids[i] << " at " << xi << " (velocity " << toFoam(v[i])
                << ") left the mesh through " << (pp ? "patch " + pp->name() + " of type " + pp->type() : word("no patch"))
                << ", last in cell " << cellOfId_[ids[i]] << nl
                << "    only open patches let particles out; this one crossed a wall:"
                << " reduce deltaT or increase nSubsteps, or check the contact stiffness"
                << coupling_->divergenceHint() << exit(FatalError);
        }
        leaving.push_back(i);
        ++nLeft_;
        boundary_->leaving({label(ids[i]), xi, toFoam(v[i]), r[i], patchi});
        cellOfId_[ids[i]] = -1;
    }
    if (!leaving.empty())
    {
        system_->removeParticles(leaving);
    }
    boundary_->afterLeaving();
}


template<int Dim>
bool Foam::slurry::demCloudImpl<Dim>::overlapsParticle
(
    const point& xp, scalar radius, bool withGhosts
) const
{
    const auto& x = system_->positions();
    const auto& r = system_->radii();
    const DemVec xd = toDem(xp);
    for (std::size_t i = 0; i < (withGhosts ? x.size() : system_->size()); ++i)
    {
        if (!((x[i] - xd).norm() >= r[i] + radius)) return true;
    }
    return false;
}


template<int Dim>
Foam::scalar Foam::slurry::demCloudImpl<Dim>::wallDistance(const point& xp) const
{
    const DemVec xd = toDem(xp);
    scalar d = GREAT;
    for (const dem::Wall<Dim>& w : system_->config().walls)
    {
        d = min(d, scalar((dem::closestPoint(w, xd) - xd).norm()));
    }
    return d;
}


// ************************************************************************* //
