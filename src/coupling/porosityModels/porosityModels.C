/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The porosity mappings: centreCell, divided, diffusion.

\*---------------------------------------------------------------------------*/

#include "porosityModel.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "fvcLaplacian.H"
#include "zeroGradientFvPatchFields.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(porosityModel, 0);
    defineRunTimeSelectionTable(porosityModel, dictionary);

static scalar sphereVolume(scalar r)
{
    return 4.0/3.0*constant::mathematical::pi*r*r*r;
}

//- All of each sphere's volume in the cell of its centre (ghosts, cell
//  -1, have their centre cell on another processor: nothing here)
static void centreCellVolume
(
    const UList<scalar>& radii, const labelUList& cells, scalarField& volume,
    scalarList* placed
)
{
    volume = 0;
    forAll(radii, i)
    {
        if (cells[i] < 0)
        {
            if (placed) (*placed)[i] = 0;
            continue;
        }
        volume[cells[i]] += sphereVolume(radii[i]);
        if (placed) (*placed)[i] = sphereVolume(radii[i]);
    }
}

class centreCell : public porosityModel
{
public:
    TypeName("centreCell");
    centreCell(const dictionary&, const fvMesh& mesh) : porosityModel(mesh) {}

    void solidVolume
    (
        const UList<point>&, const UList<scalar>& radii,
        const labelUList& cells, const meshSearch&, scalarField& volume,
        scalarList* placed
    ) const
    {
        centreCellVolume(radii, cells, volume, placed);
    }
};


class divided : public porosityModel
{
    //- Sample points of the unit sphere (equal volume weights)
    List<vector> offsets_;

public:
    TypeName("divided");

    divided(const dictionary&, const fvMesh& mesh)
    :
        porosityModel(mesh)
    {
        const label n = 5;
        DynamicList<vector> pts;
        for (label i = 0; i < n; ++i)
        for (label j = 0; j < n; ++j)
        for (label k = 0; k < n; ++k)
        {
            const vector x
            (
                (2*i + 1 - n)/scalar(n), (2*j + 1 - n)/scalar(n),
                (2*k + 1 - n)/scalar(n)
            );
            if (magSqr(x) <= 1) pts.append(x);
        }
        offsets_.transfer(pts);
    }

    void solidVolume
    (
        const UList<point>& centres, const UList<scalar>& radii,
        const labelUList& cells, const meshSearch& search,
        scalarField& volume, scalarList* placed
    ) const
    {
        volume = 0;
        // In 2D the points are projected into the plane (the mesh is one
        // cell thick): the sphere's volume is still split exactly
        const bool twoD = mesh_.nSolutionD() == 2;
        const direction emptyDir = twoD ? findMin(mesh_.geometricD()) : 0;
        const vectorField& Sf = mesh_.faceAreas();
        const vectorField& Cf = mesh_.faceCentres();
        const labelList& own = mesh_.faceOwner();
        // Parallel: this processor's cells only (ghost spheres that do
        // not reach them need no search)
        const boundBox local(mesh_.points(), false);
        forAll(radii, i)
        {
            const bool ghost = cells[i] < 0;
            if (placed) (*placed)[i] = 0;
            if (ghost)
            {
                const point nearest = local.nearest(centres[i]);
                vector d = nearest - centres[i];
                if (twoD) d[emptyDir] = 0;
                if (mag(d) >= radii[i]) continue;
            }
            else
            {
                // A sphere inside its cell (the common case) needs no
                // sampling; the empty direction's faces are no boundary to
                // a 2D particle
                bool inside = true;
                for (const label f : mesh_.cells()[cells[i]])
                {
                    const vector n = (own[f] == cells[i] ? 1 : -1)*Sf[f]/mag(Sf[f]);
                    if (twoD && mag(n[emptyDir]) > 0.5) continue;
                    inside = inside && ((Cf[f] - centres[i]) & n) >= radii[i];
                }
                if (inside)
                {
                    volume[cells[i]] += sphereVolume(radii[i]);
                    if (placed) (*placed)[i] = sphereVolume(radii[i]);
                    continue;
                }
            }
            const scalar w = sphereVolume(radii[i])/offsets_.size();
            scalar here = 0;
            for (const vector& o : offsets_)
            {
                point x = centres[i] + radii[i]*o;
                if (twoD) x[emptyDir] = centres[i][emptyDir];
                const label c = ghost ? search.findCell(x, -1, true) : search.findCell(x, cells[i], false);
                if (c >= 0)
                {
                    volume[c] += w;
                    here += w;
                }
                else if (!placed)
                {
                    // Points beyond walls or patches stay with the centre
                    // cell (parallel: the owner adds what no processor
                    // placed)
                    volume[cells[i]] += w;
                }
            }
            if (placed) (*placed)[i] = here;
        }
    }
};


class diffusion : public porosityModel
{
    scalar bandwidth_;

    //- Stable explicit diffusion step (D = 1) of this (static) mesh:
    //  dt sum_f(|S_f|/delta_f) <= V/2 for every cell
    scalar dtStable_;

    scalar stableStep() const
    {
        scalarField coeffSum(mesh_.nCells(), Zero);
        const surfaceScalarField& dc = mesh_.deltaCoeffs();
        const surfaceScalarField& magSf = mesh_.magSf();
        forAll(mesh_.owner(), f)
        {
            coeffSum[mesh_.owner()[f]] += dc[f]*magSf[f];
            coeffSum[mesh_.neighbour()[f]] += dc[f]*magSf[f];
        }
        forAll(mesh_.boundary(), patchi)
        {
            const fvPatch& pp = mesh_.boundary()[patchi];
            if (!pp.coupled()) continue;
            forAll(pp, i)
            {
                coeffSum[pp.faceCells()[i]] +=
                    dc.boundaryField()[patchi][i]*magSf.boundaryField()[patchi][i];
            }
        }
        return 0.5*gMin(mesh_.V().field()/coeffSum);
    }

public:
    TypeName("diffusion");

    diffusion(const dictionary& dict, const fvMesh& mesh)
    :
        porosityModel(mesh),
        bandwidth_(dict.getOrDefault<scalar>("bandwidth", 2)),
        dtStable_(stableStep())
    {
        if (bandwidth_ <= 0)
        {
            FatalIOErrorInFunction(dict)
                << "bandwidth " << bandwidth_ << " must be > 0 (smoothing"
                << " length in particle diameters)" << exit(FatalIOError);
        }
    }

    void solidVolume
    (
        const UList<point>&, const UList<scalar>& radii,
        const labelUList& cells, const meshSearch&,
        scalarField& volume, scalarList* placed
    ) const
    {
        // The diffusion below is conservative: each owned sphere counts
        // as placed whole (ghosts add nothing; the fluxes cross processor
        // boundaries)
        centreCellVolume(radii, cells, volume, placed);
        scalar radiusSum = 0;
        label nOwned = 0;
        forAll(radii, i)
        {
            if (cells[i] < 0) continue;
            radiusSum += radii[i];
            ++nOwned;
        }
        reduce(radiusSum, sumOp<scalar>());
        reduce(nOwned, sumOp<label>());
        if (!nOwned) return;

        // Diffuse the solid fraction for a time T with D = 1, so that the
        // spread sqrt(2T) is bandwidth particle diameters. Explicit steps
        // with zero-flux walls: conservative to round-off.
        const scalar d = 2*radiusSum/nOwned;
        const scalar T = 0.5*sqr(bandwidth_*d);
        volScalarField phi
        (
            IOobject("solidFraction", mesh_.time().timeName(), mesh_),
            mesh_, dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        );
        phi.primitiveFieldRef() = volume/mesh_.V();
        phi.correctBoundaryConditions();

        const label nSteps = max(1, label(std::ceil(T/dtStable_)));
        const scalar dt = T/nSteps;
        for (label s = 0; s < nSteps; ++s)
        {
            phi.primitiveFieldRef() += dt*fvc::laplacian(phi)().primitiveField();
            phi.correctBoundaryConditions();
        }
        volume = phi.primitiveField()*mesh_.V();
    }
};

    defineTypeNameAndDebug(centreCell, 0);
    addToRunTimeSelectionTable(porosityModel, centreCell, dictionary);
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(porosityModel, divided, dictionary);
    defineTypeNameAndDebug(diffusion, 0);
    addToRunTimeSelectionTable(porosityModel, diffusion, dictionary);
}
}


Foam::autoPtr<Foam::slurry::porosityModel>
Foam::slurry::porosityModel::New
(
    const dictionary& couplingDict, const fvMesh& mesh
)
{
    const word modelType
    (
        couplingDict.getOrDefault<word>("porosityModel", "divided")
    );
    Info<< "Selecting porosityModel " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(couplingDict)
            << "Unknown porosityModel " << modelType << nl << nl
            << "Valid porosityModels :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    return cstrIter()(couplingDict.optionalSubDict(modelType + "Coeffs"), mesh);
}
