/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The porosity mappings: centreCell, divided, diffusion.

\*---------------------------------------------------------------------------*/

#include "porosityModel.H"
#include "sphereCellSplit.H"
#include "addToRunTimeSelectionTable.H"
#include "checkedDict.H"
#include "volFields.H"
#include "fvcLaplacian.H"
#include "zeroGradientFvPatchFields.H"
#include "processorPolyPatch.H"
#include "syncTools.H"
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

//- All of each sphere's volume in the cell of its centre
class centreCell : public porosityModel
{
public:
    TypeName("centreCell");
    centreCell(const dictionary& coeffs, const fvMesh& mesh)
    :
        porosityModel(mesh)
    {
        checkedDict(coeffs).checkUnknown(" (centreCell has no coefficients)");
    }

    void solidVolume
    (
        const UList<point>&, const UList<scalar>& radii,
        const labelUList& cells, const meshSearch&, scalarField& volume
    ) const
    {
        volume = 0;
        forAll(radii, i)
        {
            volume[cells[i]] += sphereVolume(radii[i]);
        }
    }
};


//- Sample points filling the unit sphere (a 5x5x5 lattice, equal weights)
static List<vector> sphereSamples()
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
    return List<vector>(std::move(pts));
}


//- Each sphere split exactly over the cells it overlaps (sphereCellSplit),
//  by sample points where the exact split does not apply
class divided : public porosityModel
{
    sphereCellSplit exact_;
    List<vector> samples_;
    //- 2D: sample points are projected into the plane (the mesh is one
    //  cell thick), so the sphere's volume is still split exactly
    bool twoD_;
    direction emptyDir_;
    mutable bool warned_;

    //- Add the sample points of sphere (x, r) to the cells holding them,
    //  searched from seed (-1: the tree); a point in no cell goes to
    //  fallback, or nowhere if fallback is -1. Returns the volume added
    scalar sample
    (
        const point& x, scalar r, label seed, label fallback,
        const meshSearch& search, scalarField& volume
    ) const
    {
        const scalar w = sphereVolume(r)/samples_.size();
        scalar added = 0;
        for (const vector& o : samples_)
        {
            point y = x + r*o;
            if (twoD_) y[emptyDir_] = x[emptyDir_];
            label c = search.findCell(y, seed, seed < 0);
            if (c < 0) c = fallback;
            if (c < 0) continue;
            volume[c] += w;
            added += w;
        }
        return added;
    }

    void warnSampled(label nSampled, label n) const
    {
        if (nSampled && !warned_)
        {
            warned_ = true;
            WarningInFunction
                << nSampled << " of " << n << " particles are split"
                << " over cells by sample points, not exactly: their cells are"
                << " thinner than the particle radius, or the mesh is not of"
                << " hexahedra here. Their porosity changes in steps of one"
                << " sample (1/" << samples_.size() << " of a particle) as they"
                << " move; use cells wider than a particle, or porosityModel"
                << " diffusion. (Reported once.)" << endl;
        }
    }

public:
    TypeName("divided");

    divided(const dictionary& coeffs, const fvMesh& mesh, bool checkCoeffs = true)
    :
        porosityModel(mesh),
        exact_(mesh),
        samples_(sphereSamples()),
        twoD_(mesh.nSolutionD() == 2),
        emptyDir_(twoD_ ? findMin(mesh.geometricD()) : 0),
        warned_(false)
    {
        if (checkCoeffs)
        {
            checkedDict(coeffs).checkUnknown(" (divided has no coefficients)");
        }
    }

    void solidVolume
    (
        const UList<point>& centres, const UList<scalar>& radii,
        const labelUList& cells, const meshSearch& search,
        scalarField& volume
    ) const
    {
        volume = 0;
        label nSampled = 0;
        forAll(radii, i)
        {
            if (exact_.split(centres[i], radii[i], cells[i], volume)) continue;
            ++nSampled;
            // Points beyond walls or patches stay with the centre cell
            sample(centres[i], radii[i], cells[i], cells[i], search, volume);
        }
        warnSampled(nSampled, radii.size());
    }

    //- Parallel: owned spheres, the exact split with the parts across
    //  processor faces delivered to the cells on the other side; sampled
    //  spheres place only their points in local cells
    void splitOwned
    (
        const UList<point>& centres, const UList<scalar>& radii,
        const labelUList& cells, const meshSearch& search,
        scalarField& volume, scalarList& placed
    ) const
    {
        volume = 0;
        scalarField remote(mesh_.nBoundaryFaces(), Zero);
        label nSampled = 0;
        forAll(radii, i)
        {
            placed[i] = sphereVolume(radii[i]);
            if (exact_.split(centres[i], radii[i], cells[i], volume, &remote)) continue;
            ++nSampled;
            placed[i] = sample(centres[i], radii[i], cells[i], -1, search, volume);
        }
        // What went across processor faces to the cells there
        syncTools::swapBoundaryFaceList(mesh_, remote);
        for (const polyPatch& pp : mesh_.boundaryMesh())
        {
            if (!isA<processorPolyPatch>(pp)) continue;
            forAll(pp, k)
            {
                volume[pp.faceCells()[k]] += remote[pp.start() - mesh_.nInternalFaces() + k];
            }
        }
        warnSampled(returnReduce(nSampled, sumOp<label>()), returnReduce(radii.size(), sumOp<label>()));
    }

    //- Parallel: ghosts' sample points in local cells
    void sampleGhosts
    (
        const UList<point>& centres, const UList<scalar>& radii,
        const meshSearch& search, scalarField& volume, scalarList& placed
    ) const
    {
        const boundBox local(mesh_.points(), false);
        forAll(radii, i)
        {
            placed[i] = 0;
            vector d = local.nearest(centres[i]) - centres[i];
            if (twoD_) d[emptyDir_] = 0;
            if (mag(d) >= radii[i]) continue;
            placed[i] = sample(centres[i], radii[i], -1, -1, search, volume);
        }
    }
};


//- The divided split (smooth in time as grains move), diffused; with
//  smoothExchange the drag exchange diffused by the same operator
class diffusion : public divided
{
    scalar bandwidth_;

    bool smoothExchange_;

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

    //- Diffuse a density for a time T with D = 1, so that the spread
    //  sqrt(2T) is bandwidth mean particle diameters. Explicit steps with
    //  zero-flux walls (coupled patches: cyclic, processor): conservative
    //  to round-off. The step is symmetric in the volume-weighted inner
    //  product, so the operator is its own adjoint: the drag source
    //  diffused and the velocity the grains see diffused keep the
    //  exchange's work consistent.
    template<class Type>
    void diffuse(const UList<scalar>& radii, Field<Type>& density) const
    {
        // (parallel: the mean over all processors' particles, none may
        // return before the collective steps below)
        if (!returnReduce(radii.size(), sumOp<label>())) return;
        const scalar d = 2*gAverage(scalarField(radii));
        const scalar T = 0.5*sqr(bandwidth_*d);
        GeometricField<Type, fvPatchField, volMesh> phi
        (
            IOobject
            (
                "coarseGrained", mesh_.time().timeName(), mesh_,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            ),
            mesh_, dimensioned<Type>(dimless, Zero),
            zeroGradientFvPatchField<Type>::typeName
        );
        phi.primitiveFieldRef() = density;
        phi.correctBoundaryConditions();

        const label nSteps = max(1, label(std::ceil(T/dtStable_)));
        const scalar dt = T/nSteps;
        for (label s = 0; s < nSteps; ++s)
        {
            phi.primitiveFieldRef() += dt*fvc::laplacian(phi)().primitiveField();
            phi.correctBoundaryConditions();
        }
        density = phi.primitiveField();
    }

public:
    TypeName("diffusion");

    diffusion(const dictionary& dict, const fvMesh& mesh)
    :
        divided(dict, mesh, false),
        bandwidth_(0),
        smoothExchange_(false),
        dtStable_(stableStep())
    {
        checkedDict c(dict);
        bandwidth_ = c.number("bandwidth", 2, {0, 20, true, false},
            "smoothing length in particle diameters");
        smoothExchange_ = c.onOff("smoothExchange", false,
            "the drag source and the fluid velocity the grains see diffused too");
        c.checkUnknown();
    }

    void solidVolume
    (
        const UList<point>& centres, const UList<scalar>& radii,
        const labelUList& cells, const meshSearch& search,
        scalarField& volume
    ) const
    {
        divided::solidVolume(centres, radii, cells, search, volume);
        finish(radii, volume);
    }

    void finish(const UList<scalar>& radii, scalarField& volume) const
    {
        scalarField fraction(volume/mesh_.V());
        diffuse(radii, fraction);
        volume = fraction*mesh_.V();
    }

    bool smoothsExchange() const
    {
        return smoothExchange_;
    }

    void smoothDensity(const UList<scalar>& radii, scalarField& density) const
    {
        diffuse(radii, density);
    }

    void smoothDensity(const UList<scalar>& radii, vectorField& density) const
    {
        diffuse(radii, density);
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
    // The coefficients only (an empty dictionary when none are given)
    const dictionary coeffs(modelCoeffs(couplingDict, modelType));
    return cstrIter()(coeffs, mesh);
}


void Foam::slurry::porosityModel::splitOwned
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    const labelUList& cells,
    const meshSearch& search,
    scalarField& volume,
    scalarList& placed
) const
{
    solidVolume(centres, radii, cells, search, volume);
    forAll(radii, i) placed[i] = sphereVolume(radii[i]);
}


void Foam::slurry::porosityModel::sampleGhosts
(
    const UList<point>&,
    const UList<scalar>& radii,
    const meshSearch&,
    scalarField&,
    scalarList& placed
) const
{
    forAll(radii, i) placed[i] = 0;
}
