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
        for cells as small as or smaller than particles. With
        `smoothExchange true` the drag exchange is coarse-grained by the
        same diffusion: the drag source (implicit coefficient and explicit
        force) is diffused, and the grains see the fluid velocity diffused
        by the same operator (its adjoint: the drag's work on the fluid is
        the work the grains receive).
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

    //- The models of the run-time selection table
    static wordList modelNames()
    {
        return dictionaryConstructorTablePtr_->sortedToc();
    }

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


    // Parallel runs: the same map in three collective steps, the owned
    // particles' and the ghosts' (copies of particles owned by another
    // processor, centre outside the local mesh) contributions apart; the
    // result equals the serial map to round-off

        //- Owned spheres (centre cells given): placed[i] returns the volume
        //  accounted for (mapped here or sent across processor faces);
        //  sample points outside the local mesh are left out. Default: the
        //  serial map, every sphere placed whole
        virtual void splitOwned
        (
            const UList<point>& centres,
            const UList<scalar>& radii,
            const labelUList& cells,
            const meshSearch& search,
            scalarField& volume,
            scalarList& placed
        ) const;

        //- Ghost spheres their owner did not place whole: the parts inside
        //  local cells (placed[i] returns them). Default: nothing
        virtual void sampleGhosts
        (
            const UList<point>& centres,
            const UList<scalar>& radii,
            const meshSearch& search,
            scalarField& volume,
            scalarList& placed
        ) const;

        //- After all contributions (ownedRadii: this processor's owned
        //  particles): smoothing. Default: nothing
        virtual void finish(const UList<scalar>& ownedRadii, scalarField& volume) const
        {}


    // The drag exchange coarse-grained over the porosity's length
    // (collective in parallel: every processor calls them)

        //- Whether the model coarse-grains the exchange (default: no; the
        //  drag goes to the particle's centre cell and the particle sees
        //  the fluid velocity interpolated at its centre)
        virtual bool smoothsExchange() const
        {
            return false;
        }

        //- Smooth a per-cell density (value per unit volume) in place
        //  over the model's length, conserving its volume integral
        //  (mean particle radius: ownedRadii of every processor). Default:
        //  unchanged
        virtual void smoothDensity(const UList<scalar>& ownedRadii, scalarField& density) const
        {}

        virtual void smoothDensity(const UList<scalar>& ownedRadii, vectorField& density) const
        {}
};

} // End namespace slurry
} // End namespace Foam

#endif
