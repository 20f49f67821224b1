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
      - divided: the volume split over sample points filling the sphere
        (a 5x5x5 lattice, the points inside it), each in its own cell, so
        particles straddling cells are shared between them;
      - diffusion: centreCell smoothed by a conservative diffusion over a
        length of `bandwidth` particle diameters (diffusionCoeffs), for
        cells as small as or smaller than particles.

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
    //  and centre cells (search: for locating sample points).
    //  Parallel runs pass placed: spheres with cell -1 are then ghosts
    //  (centre on another processor) that add the parts of their volume
    //  inside local cells; parts of owned spheres outside the local mesh
    //  are left out (not given to the centre cell); placed[i] returns the
    //  volume of sphere i mapped here. Collective (every processor calls)
    virtual void solidVolume
    (
        const UList<point>& centres,
        const UList<scalar>& radii,
        const labelUList& cells,
        const meshSearch& search,
        scalarField& volume,
        scalarList* placed = nullptr
    ) const = 0;
};

} // End namespace slurry
} // End namespace Foam

#endif
