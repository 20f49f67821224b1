/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "recycleOutflow.H"
#include "demSettings.H"
#include "addToRunTimeSelectionTable.H"
#include "Pstream.H"

namespace Foam
{
namespace slurry
{
namespace particleBoundaryModels
{
    defineTypeNameAndDebug(recycleOutflow, 0);
    addToRunTimeSelectionTable(particleBoundaryModel, recycleOutflow, dictionary);
}
}
}


Foam::slurry::particleBoundaryModels::recycleOutflow::recycleOutflow
(
    const dictionary& coeffs, const dictionary&, const fvMesh& mesh
)
:
    particleBoundaryModel(coeffs, mesh),
    inletPatch_(-1)
{
    checkKeywords(coeffs, {"inletPatch"});
    inletPatch_ = findPatch(coeffs, "inletPatch", "inlet", true);
    // A grain that leaves through the inlet itself would be put back one
    // radius outside it and wait for ever: recycling needs an outlet
    const polyPatch& inlet = mesh_.boundaryMesh()[inletPatch_];
    if (checkInflow(coeffs, "inletPatch", inletPatch_).empty() && !inlet.coupled())
    {
        FatalIOErrorInFunction(coeffs)
            << "keyword inletPatch = " << inlet.name() << " in " << coeffs.name()
            << " is the only open patch of the mesh: grains leave through it alone and"
            << " would be put back outside it, waiting for ever; valid, the inflow patch"
            << " of a channel with an outlet (or a cyclic patch), or particleBoundaryModel"
            << " remove" << exit(FatalIOError);
    }
}


void Foam::slurry::particleBoundaryModels::recycleOutflow::leaving
(
    const leavingParticle& p
)
{
    // Same transverse position at the inlet: shift along the outlet normal
    const polyPatch& pp = mesh_.boundaryMesh()[p.patch];
    const polyPatch& inlet = mesh_.boundaryMesh()[inletPatch_];
    const vector n = pp.faceNormals()[0];
    const scalar shift = (average(inlet.faceCentres()) - p.position) & n;
    // one radius inside the inlet
    (Pstream::parRun() ? newlyWaiting_ : waiting_).append
    (
        {p.id, p.position + (shift + p.radius)*n, p.velocity, p.radius}
    );
}


void Foam::slurry::particleBoundaryModels::recycleOutflow::afterLeaving()
{
    if (!Pstream::parRun()) return;
    // Field by field, in rank order: the same list on every processor
    List<labelList> ids(Pstream::nProcs());
    List<pointField> xs(Pstream::nProcs());
    List<vectorField> vs(Pstream::nProcs());
    List<scalarField> rs(Pstream::nProcs());
    const label me = Pstream::myProcNo();
    ids[me].setSize(newlyWaiting_.size());
    xs[me].setSize(newlyWaiting_.size());
    vs[me].setSize(newlyWaiting_.size());
    rs[me].setSize(newlyWaiting_.size());
    forAll(newlyWaiting_, i)
    {
        ids[me][i] = newlyWaiting_[i].id;
        xs[me][i] = newlyWaiting_[i].position;
        vs[me][i] = newlyWaiting_[i].velocity;
        rs[me][i] = newlyWaiting_[i].radius;
    }
    newlyWaiting_.clear();
    Pstream::gatherList(ids);
    Pstream::scatterList(ids);
    Pstream::gatherList(xs);
    Pstream::scatterList(xs);
    Pstream::gatherList(vs);
    Pstream::scatterList(vs);
    Pstream::gatherList(rs);
    Pstream::scatterList(rs);
    forAll(ids, p)
    {
        forAll(ids[p], i) waiting_.append({ids[p][i], xs[p][i], vs[p][i], rs[p][i]});
    }
}


void Foam::slurry::particleBoundaryModels::recycleOutflow::inject
(
    cloudAccess& cloud
)
{
    if (waiting_.empty()) return;
    const bool par = cloud.parallel();
    const label dim = cloud.dimension();
    // Parallel: the list is the same on all processors; the lowest rank
    // holding a waiting particle's inlet position decides, checking its
    // own particles and ghosts
    const label me = Pstream::myProcNo();
    labelList holder(waiting_.size(), me);
    if (par)
    {
        forAll(waiting_, k)
        {
            point xw = waiting_[k].position;
            if (dim == 2) xw.z() = cloud.zMid();
            holder[k] = cloud.locate(xw) >= 0 ? me : labelMax;
        }
        Pstream::listCombineGather(holder, minEqOp<label>());
        Pstream::listCombineScatter(holder);
    }
    // (max: the size is never negative, but GCC cannot see it and warns)
    boolList injected(max(label(0), waiting_.size()), false);
    DynamicList<waitingParticle> still;
    forAll(waiting_, k)
    {
        const waitingParticle& w = waiting_[k];
        point xw = w.position;
        if (dim == 2) xw.z() = cloud.zMid();
        const bool free = holder[k] == me && cloud.locate(xw) >= 0
            && !cloud.overlapsParticle(xw, w.radius, par);
        if (!free)
        {
            still.append(w);
            continue;
        }
        injected[k] = true;
        cloud.addParticle(w.id, xw, w.velocity, w.radius);
        ++nInjected_;
    }
    if (par)
    {
        Pstream::listCombineGather(injected, orEqOp<bool>());
        Pstream::listCombineScatter(injected);
        still.clear();
        forAll(waiting_, k)
        {
            if (!injected[k]) still.append(waiting_[k]);
        }
    }
    waiting_.transfer(still);
}


void Foam::slurry::particleBoundaryModels::recycleOutflow::readState
(
    const dictionary& file, bool master
)
{
    particleBoundaryModel::readState(file, master);
    // Waiting for re-injection
    if (file.found("waitingId"))
    {
        const labelList wId(file.get<labelList>("waitingId"));
        const vectorField wX(file.get<vectorField>("waitingPosition"));
        const vectorField wV(file.get<vectorField>("waitingVelocity"));
        const scalarField wR(file.get<scalarField>("waitingRadius"));
        forAll(wId, i) waiting_.append({wId[i], wX[i], wV[i], wR[i]});
    }
}


void Foam::slurry::particleBoundaryModels::recycleOutflow::writeState
(
    Ostream& os
) const
{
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
}
