/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::porosityModel

Description
    Run-time selectable mapping of particle volume to cells
    (couplingProperties: porosityModel). Every model conserves the solid
    volume to round-off: the sum over cells of the mapped volume equals the
    particles' total volume.

    Models:
      - centreCell: all of a particle's volume in the cell of its centre;
      - divided: each sphere split exactly over the cells it overlaps
        (caps beyond crossed faces, wedges beyond two; sphereCellSplit),
        a smooth function of the particle position, so the porosity and
        d(porosity)/dt change continuously as grains cross faces. Where
        cells are thinner than the radius (or not hexahedra) the sphere
        is split over sample points instead, with a warning;
      - diffusion: the divided split smoothed by a conservative diffusion
        over a length of `bandwidth` particle diameters (diffusionCoeffs),
        for cells as small as or smaller than particles.
\*---------------------------------------------------------------------------*/

#ifndef slurryPorosityModel_H
#define slurryPorosityModel_H

#include "fvMesh.H"
#include "meshSearch.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace slurry
{

class porosityModel
{
protected:

    const fvMesh& mesh_;

public:

    TypeName("porosityModel");

    declareRunTimeSelectionTable
    (
        autoPtr, porosityModel, dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

    porosityModel(const fvMesh& mesh) : mesh_(mesh) {}
    virtual ~porosityModel() = default;

    //- Select from couplingProperties (keyword porosityModel,
    //  default divided; coefficients in <model>Coeffs)
    static autoPtr<porosityModel> New
    (
        const dictionary& couplingDict, const fvMesh& mesh
    );

    //- Solid volume [m3] per cell of spheres with these centres, radii
    //  and centre cells (search: for locating sample points)
    virtual void solidVolume
    (
        const UList<point>& centres,
        const UList<scalar>& radii,
        const labelUList& cells,
        const meshSearch& search,
        scalarField& volume
    ) const = 0;
};

} // End namespace slurry
} // End namespace Foam

#endif
