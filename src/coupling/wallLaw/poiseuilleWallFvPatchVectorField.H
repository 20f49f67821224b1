/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::poiseuilleWallFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    Coarse-mesh wall law for laminar channel flow: a no-slip wall (U = 0)
    whose wall shear is taken from the sub-grid plane-Poiseuille profile of
    the wall cell instead of the two-point gradient U_P/y_P.

    Derivation. Between walls at s = 0 and s = W the laminar profile is
    u(s) = G/(2 mu) s (W - s), and its wall shear is tau_w = G W/2. The mean
    over the wall cell 0 <= s <= Delta (the finite-volume value U_P) is
        U_P = G/(2 mu) (W Delta/2 - Delta^2/3),
    so, eliminating G, with y_P = Delta/2 the distance of the cell centre
    from the wall (1/deltaCoeffs):
        tau_w = mu U_P/y_P * 3 W/(3 W - 4 y_P).
    This condition multiplies the wall gradient, in the matrix
    (gradientInternalCoeffs, gradientBoundaryCoeffs) and in snGrad, by
    f = 3 W/(3 W - 4 y_P). Between interior cells the central difference of
    cell means of a parabola is exact (a uniform mesh), so with f the
    discrete plane Poiseuille flow has the exact cell means on any number of
    cells across: mean velocity W^2 G/(12 mu), against 1 + 2/N^2 times it
    with noSlip (+50 % on two cells). f = 1.5 on two cells, 3 on one, and
    1 + 4 y_P/(3 W) + ... on fine meshes: the condition reduces to noSlip.

    W is the mesh's: for each face, the distance along its normal to the
    opposite wall (slurry::channelWalls::width, all wall patches of all
    processors), computed once at construction.

    With grains the wall shear is the volume-averaged equations' eps mu
    du/dy (the laplacian's coefficient porosity*nu at the wall, the wall
    cell's porosity): the factor acts on it unchanged, i.e. the wall cell's
    fluid is assumed to carry the parabolic sub-grid shape; grains touching
    the wall take their own wall friction from the DEM walls.

    Laminar carrier only: slurryDemFoam refuses this condition under a RAS
    or LES model (simulationType RAS or LES in constant/turbulenceProperties,
    createTurbulence.H), naming the patch: there the wall function of nut
    gives the wall shear, and the two would count the wall twice. Give the
    patch noSlip and a wall function in 0/nut instead. (The refusal is the
    solver's: another solver that takes this condition with a turbulence
    model is not stopped.)

Usage
    \verbatim
    walls
    {
        type            poiseuilleWall;
    }
    \endverbatim
    It takes no other keyword than value (written for a restart), which
    must be zero: a wall at rest; anything else stops naming the entry.

SourceFiles
    poiseuilleWallFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef slurryPoiseuilleWallFvPatchVectorField_H
#define slurryPoiseuilleWallFvPatchVectorField_H

#include "fixedValueFvPatchFields.H"

namespace Foam
{
namespace slurry
{

class poiseuilleWallFvPatchVectorField
:
    public fixedValueFvPatchVectorField
{
    //- Channel width W at each face (distance to the opposite wall)
    scalarField width_;

    //- The wall-gradient factor 3 W/(3 W - 4 y_P) of each face
    tmp<scalarField> factor() const;

    //- W from the mesh, checked against the wall cells' size
    void setWidth();

public:

    //- Runtime type information
    TypeName("poiseuilleWall");


    // Constructors

        poiseuilleWallFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        poiseuilleWallFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        poiseuilleWallFvPatchVectorField
        (
            const poiseuilleWallFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        poiseuilleWallFvPatchVectorField(const poiseuilleWallFvPatchVectorField&);

        poiseuilleWallFvPatchVectorField
        (
            const poiseuilleWallFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new poiseuilleWallFvPatchVectorField(*this)
            );
        }

        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new poiseuilleWallFvPatchVectorField(*this, iF)
            );
        }


    // Member functions

        //- Channel width at each face [m]
        const scalarField& width() const { return width_; }

        //- Wall-normal gradient from the sub-grid profile
        virtual tmp<vectorField> snGrad() const;

        //- Matrix coefficients of the gradient (the laplacian's wall flux)
        virtual tmp<vectorField> gradientInternalCoeffs() const;
        virtual tmp<vectorField> gradientBoundaryCoeffs() const;

        virtual void write(Ostream&) const;
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
