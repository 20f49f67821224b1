/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "semiImplicit.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace slurry
{
namespace momentumCouplings
{
    defineTypeNameAndDebug(semiImplicit, 0);
    addToRunTimeSelectionTable(momentumCoupling, semiImplicit, dictionary);
}
}
}


Foam::slurry::momentumCouplings::semiImplicit::semiImplicit
(
    const dictionary&, const fvMesh& mesh
)
:
    momentumCoupling(mesh)
{}


// ************************************************************************* //
