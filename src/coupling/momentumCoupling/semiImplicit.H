/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::momentumCouplings::semiImplicit

Description
    dragCoupling semiImplicit (the default): the DEM applies K (u_f - v)
    with the grain velocity of every substep, integrated exactly, so a
    fluid step above the grain response time m/K stays stable at dense
    packing; the fluid gets the substeps' time-averaged drag, split into
    the implicit coefficient K per volume and the explicit rest (so that
    at the current U it is exactly minus the sum of the grains' drags).

SourceFiles
    semiImplicit.C

\*---------------------------------------------------------------------------*/

#ifndef slurrySemiImplicitCoupling_H
#define slurrySemiImplicitCoupling_H

#include "momentumCoupling.H"

namespace Foam
{
namespace slurry
{
namespace momentumCouplings
{

class semiImplicit
:
    public momentumCoupling
{
public:

    TypeName("semiImplicit");

    semiImplicit(const dictionary& couplingDict, const fvMesh& mesh);

    substepForces substeps(const grain& g, const vector& otherForces)
    {
        return {g.K, otherForces};
    }

    void implicitCoeff(const scalarField& KSum, scalarField& coeff) const
    {
        coeff = KSum;
    }
};

} // End namespace momentumCouplings
} // End namespace slurry
} // End namespace Foam

#endif
