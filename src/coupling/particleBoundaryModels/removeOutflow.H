/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleBoundaryModels::removeOutflow

Description
    particleBoundaryModel remove (the default): a particle that leaves
    through an open patch is removed and counted (statistics/left of the
    particles file); nothing comes in. No keywords (removeCoeffs, if
    given, must be empty).

\*---------------------------------------------------------------------------*/

#ifndef slurryRemoveOutflow_H
#define slurryRemoveOutflow_H

#include "particleBoundaryModel.H"

namespace Foam
{
namespace slurry
{
namespace particleBoundaryModels
{

class removeOutflow
:
    public particleBoundaryModel
{
public:

    TypeName("remove");

    removeOutflow
    (
        const dictionary& coeffs, const dictionary& couplingDict, const fvMesh& mesh
    );

    void inject(cloudAccess&) {}
};

} // End namespace particleBoundaryModels
} // End namespace slurry
} // End namespace Foam

#endif
