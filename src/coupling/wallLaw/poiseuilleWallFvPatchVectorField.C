/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "poiseuilleWallFvPatchVectorField.H"
#include "channelWalls.H"
#include "checkedDict.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * Private  * * * * * * * * * * * * * * * * //

void Foam::slurry::poiseuilleWallFvPatchVectorField::setWidth()
{
    width_ = channelWalls::width(patch());
    const scalarField yP(1/patch().deltaCoeffs());
    forAll(width_, facei)
    {
        // The wall cell spans [0, 2 y_P] of the channel [0, W]
        if (width_[facei] < 2*yP[facei]*(1 - 1e-6))
        {
            FatalErrorInFunction
                << "face " << facei << " of patch " << patch().name() << " at "
                << patch().Cf()[facei] << ": the channel width there, " << width_[facei]
                << " m to the opposite wall, is less than the wall cell's size 2 y_P = "
                << 2*yP[facei] << " m; the sub-grid Poiseuille profile needs the"
                << " cell inside the channel" << exit(FatalError);
        }
    }
}


Foam::tmp<Foam::scalarField>
Foam::slurry::poiseuilleWallFvPatchVectorField::factor() const
{
    const scalarField yP(1/patch().deltaCoeffs());
    return 3*width_/(3*width_ - 4*yP);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::poiseuilleWallFvPatchVectorField::poiseuilleWallFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(p, iF, Zero)
{
    setWidth();
}


Foam::slurry::poiseuilleWallFvPatchVectorField::poiseuilleWallFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    poiseuilleWallFvPatchVectorField(p, iF)
{
    // The condition takes no coefficient: any other keyword (a typo, a
    // moving wall's value) would be ignored in silence
    checkedDict c(dict);
    c.allow("type");
    c.allow("patchType");
    c.allow("value");
    c.checkUnknown(" (poiseuilleWall has no coefficients; value is the wall's, zero)");
    if (dict.found("value"))
    {
        // A wall at rest: the value is written for a restart, always zero
        const vectorField value("value", dict, p.size());
        const scalar largest = gMax(mag(value)());
        if (!(largest <= 0))
        {
            FatalIOErrorInFunction(dict)
                << "keyword value in " << dict.name() << " gives the wall a velocity"
                << " (largest magnitude " << largest << " m/s): valid uniform (0 0 0)"
                << " or no value; poiseuilleWall is a wall at rest (for a moving wall:"
                << " movingWallVelocity or fixedValue)"
                << exit(FatalIOError);
        }
    }
}


Foam::slurry::poiseuilleWallFvPatchVectorField::poiseuilleWallFvPatchVectorField
(
    const poiseuilleWallFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchVectorField(p, iF, Zero)
{
    // decomposePar maps the field to each processor's part of the patch in
    // a serial run: the opposite wall may be in another processor's part,
    // which it does not see. The width, a property of the face, maps with
    // the face. Any other mapping (reconstructPar's has no addressing)
    // measures it again on the new patch
    const labelUList& addr = mapper.direct() ? mapper.directAddressing() : labelUList::null();
    if (notNull(addr) && addr.size() == p.size() && !mapper.hasUnmapped())
    {
        width_ = scalarField(ptf.width_, addr);
    }
    else
    {
        setWidth();
    }
}


Foam::slurry::poiseuilleWallFvPatchVectorField::poiseuilleWallFvPatchVectorField
(
    const poiseuilleWallFvPatchVectorField& ptf
)
:
    fixedValueFvPatchVectorField(ptf),
    width_(ptf.width_)
{}


Foam::slurry::poiseuilleWallFvPatchVectorField::poiseuilleWallFvPatchVectorField
(
    const poiseuilleWallFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(ptf, iF),
    width_(ptf.width_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField>
Foam::slurry::poiseuilleWallFvPatchVectorField::snGrad() const
{
    return factor()*patch().deltaCoeffs()*(*this - patchInternalField());
}


Foam::tmp<Foam::vectorField>
Foam::slurry::poiseuilleWallFvPatchVectorField::gradientInternalCoeffs() const
{
    return -pTraits<vector>::one*factor()*patch().deltaCoeffs();
}


Foam::tmp<Foam::vectorField>
Foam::slurry::poiseuilleWallFvPatchVectorField::gradientBoundaryCoeffs() const
{
    return factor()*patch().deltaCoeffs()*(*this);
}


void Foam::slurry::poiseuilleWallFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    writeEntry("value", os);
}


namespace Foam
{
namespace slurry
{
    makePatchTypeField(fvPatchVectorField, poiseuilleWallFvPatchVectorField);
}
}

// ************************************************************************* //
