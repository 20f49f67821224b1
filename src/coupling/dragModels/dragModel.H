/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::dragModel

Description
    Run-time selectable fluid-particle drag law (couplingProperties:
    dragModel). A law supplies only the drag coefficient K [kg/s] of one
    particle, F = K (u_f - v_p); the particle loop lives in demCloud.

    Models: ErgunWenYu (default; Gidaspow switch at eps = 0.8, as the
    reference study) and DiFelice.

\*---------------------------------------------------------------------------*/

#ifndef slurryDragModel_H
#define slurryDragModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace slurry
{

class dragModel
{
public:

    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr, dragModel, dictionary, (const dictionary& dict), (dict)
    );

    dragModel() = default;
    virtual ~dragModel() = default;

    //- Select from couplingProperties (keyword dragModel, default ErgunWenYu)
    static autoPtr<dragModel> New(const dictionary& couplingDict);

    //- The models of the run-time selection table
    static wordList modelNames()
    {
        return dictionaryConstructorTablePtr_->sortedToc();
    }

    //- Drag coefficient K [kg/s] of a sphere of diameter d at fluid
    //  fraction eps and interstitial slip speed |U|
    virtual scalar K
    (
        scalar eps, scalar slip, scalar d, scalar rhoFluid, scalar muFluid
    ) const = 0;
};

} // End namespace slurry
} // End namespace Foam

#endif
