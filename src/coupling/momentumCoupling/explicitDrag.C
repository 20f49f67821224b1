/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "explicitDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"

namespace Foam
{
namespace slurry
{
namespace momentumCouplings
{
    defineTypeNameAndDebug(explicitDrag, 0);
    addToRunTimeSelectionTable(momentumCoupling, explicitDrag, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::slurry::momentumCouplings::explicitDrag::explicitDrag
(
    const dictionary&, const fvMesh& mesh
)
:
    momentumCoupling(mesh),
    ratio_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::slurry::momentumCouplings::explicitDrag::grow
(
    DynamicList<held>& list, label nIds
)
{
    if (list.size() < nIds) list.setSize(nIds, held{Zero, Zero, 0});
}


void Foam::slurry::momentumCouplings::explicitDrag::checkStability
(
    const grain& g, scalar ratio, scalar tauP, scalar tauM
)
{
    // The fingerprint of the explicit instability: the slip overshoots,
    // reversing its direction, and grows, step after step. Only counted
    // beyond the linear limit (ratio > 1), where it cannot be physical.
    held& h = held_[g.id];
    const vector previous = h.slip;
    const bool flipGrew = (g.slip & previous) < 0 && magSqr(g.slip) > magSqr(previous);
    h.flips = (ratio > 1 && flipGrew) ? h.flips + 1 : 0;
    h.slip = g.slip;
    const label nFlips = 3;
    if (h.flips < nFlips) return;

    const scalar dt = mesh_.time().deltaTValue();
    FatalErrorInFunction
        << "the explicit drag coupling (dragCoupling explicit in constant/couplingProperties)"
        << " is diverging at time " << mesh_.time().timeName() << ": particle id " << g.id
        << " at " << g.position << " (cell " << g.cell << ", centre "
        << mesh_.C()[g.cell] << ", porosity " << g.porosity << ") has a slip velocity"
        << " u_f - v = " << g.slip << " m/s (" << mag(g.slip) << " m/s, " << mag(previous)
        << " m/s the step before) that reversed its direction and grew in each of the last "
        << nFlips << " fluid steps." << nl
        << "    deltaT " << dt << " s is " << ratio << " times the explicit limit 2 tau_m = "
        << 2*tauM << " s there (drag response time m/K = " << tauP << " s of the particle, "
        << tauM << " s with its share of the fluid)." << nl
        << "    Set dragCoupling semiImplicit in constant/couplingProperties (stable at any"
        << " deltaT), or reduce deltaT in system/controlDict below " << 2*tauM << " s"
        << exit(FatalError);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slurry::momentumCouplings::explicitDrag::startStep(label nIds)
{
    if (held_.size() != nIds) held_.setSize(nIds, held{Zero, Zero, 0});
    ratio_ = 0;
}


Foam::slurry::momentumCoupling::substepForces
Foam::slurry::momentumCouplings::explicitDrag::substeps
(
    const grain& g, const vector& otherForces
)
{
    // The drag now, held as a force over the substeps; the stability of
    // forward Euler on the slip against the mixture response time tau_m
    const vector drag(g.K*g.slip);
    held_[g.id].drag = drag;
    const scalar m = g.mass;
    const scalar tauP = g.K > 0 ? m/g.K : GREAT;
    const scalar eps = g.porosity;
    const scalar tauM = tauP/(1 + (m/g.volume)*(1 - eps)/(g.rhoFluid*eps));
    const scalar ratio = mesh_.time().deltaTValue()/(2*tauM);
    ratio_ = max(ratio_, ratio);
    checkStability(g, ratio, tauP, tauM);
    return {0, otherForces + drag};
}


void Foam::slurry::momentumCouplings::explicitDrag::added(label id, label nIds)
{
    grow(held_, nIds);
    held_[id] = held{Zero, Zero, 0};
}


void Foam::slurry::momentumCouplings::explicitDrag::writeGrain
(
    Ostream& os, label id
) const
{
    const held& h = held_[id];
    os << h.drag << h.slip << h.flips;
}


void Foam::slurry::momentumCouplings::explicitDrag::readGrain
(
    Istream& is, label id, label nIds
)
{
    grow(arriving_, nIds);
    held& h = arriving_[id];
    is >> h.drag >> h.slip >> h.flips;
}


void Foam::slurry::momentumCouplings::explicitDrag::kept(label id, label nIds)
{
    grow(held_, nIds);
    held_[id] = arriving_[id];
}


void Foam::slurry::momentumCouplings::explicitDrag::report() const
{
    Info<< "DEM: explicit drag, largest deltaT/(2 tau_m) "
        << returnReduce(ratio_, maxOp<scalar>()) << " (stable below 1)" << nl;
}


// ************************************************************************* //
