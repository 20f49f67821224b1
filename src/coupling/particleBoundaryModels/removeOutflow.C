/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "removeOutflow.H"
#include "demSettings.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace slurry
{
namespace particleBoundaryModels
{
    defineTypeNameAndDebug(removeOutflow, 0);
    addToRunTimeSelectionTable(particleBoundaryModel, removeOutflow, dictionary);
}
}
}


Foam::slurry::particleBoundaryModels::removeOutflow::removeOutflow
(
    const dictionary& coeffs, const dictionary&, const fvMesh& mesh
)
:
    particleBoundaryModel(coeffs, mesh)
{
    checkKeywords(coeffs, wordList());
}
