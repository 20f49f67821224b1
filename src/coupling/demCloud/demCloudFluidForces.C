/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: the fluid's forces on the grains before the DEM substeps:
    the fluid velocity at each grain and the drag coefficients.
    Included by demCloudImpl.C (one translation unit, one instantiation).

\*---------------------------------------------------------------------------*/

template<int Dim>
Foam::vector Foam::slurry::demCloudImpl<Dim>::interpolateU
(
    const interpolation<vector>& UInterp, const point& x, label c, label& tetHint
)
{
    // wallProfile in a wall cell: the cell mean shaped by the laminar
    // profile across the channel, from the nearest wall plane (the
    // profile's mean over the cell is 1: the cell's fluid is unchanged)
    if (wallProfile_ && !wallFaces_[c].empty())
    {
        const wallFaceOfCell* nearest = nullptr;
        scalar sNearest = GREAT;
        for (const wallFaceOfCell& w : wallFaces_[c])
        {
            const scalar s = (x - w.centre) & w.normal;
            if (s < sNearest)
            {
                sNearest = s;
                nearest = &w;
            }
        }
        return fields_.U[c]
           *channelWalls::profileRatio(sNearest, nearest->a, nearest->b, nearest->width);
    }
    // cellPoint as OpenFOAM's cellPointWeight does it (the first of the
    // cell's tetrahedra that holds the point, the same tolerance, the same
    // sums: bitwise the same value), with the cell's tetrahedra decomposed
    // once instead of at every call; any other case goes to OpenFOAM's
    const auto* cellPoint = dynamic_cast<const interpolationCellPoint<vector>*>(&UInterp);
    if (!cellPoint) return UInterp.interpolate(x, c);
    List<tetIndices>& tets = cellTets_[c];
    if (tets.empty()) tets = polyMeshTetDecomposition::cellTetIndices(mesh_, c);
    const scalar V = mesh_.cellVolumes()[c];
    const scalar tol = cellPointWeight::tol;
    barycentric w;
    // t holds x with every barycentric coordinate above -slack (OpenFOAM's
    // test with slack tol)
    const auto holds = [&](const tetIndices& t, const scalar slack)
    {
        const scalar det = t.tet(mesh_).pointToBarycentric(x, w);
        return mag(det/V) > tol && w[0] + slack > 0 && w[1] + slack > 0 && w[2] + slack > 0
            && w[0] + w[1] + w[2] < 1 + slack;
    };
    // The hint first, taken only where it gives the tetrahedron the search
    // below would: in a convex cell its tetrahedra do not overlap, so a
    // point inside one by a margin of 1e-9 in every barycentric coordinate
    // (1e6 times tol) is outside every other by more than tol, unless two
    // neighbouring tetrahedra's heights differ a million-fold. The result
    // does not depend on the hint (restarts and parallel runs, where it
    // starts afresh, stay bitwise the same)
    constexpr scalar margin = 1e-9;
    if (tetHint >= 0 && tetHint < tets.size() && convexCell_[c] && holds(tets[tetHint], -margin))
    {
        return cellPoint->interpolate(w, tets[tetHint]);
    }
    forAll(tets, k)
    {
        if (holds(tets[k], tol))
        {
            tetHint = k;
            return cellPoint->interpolate(w, tets[k]);
        }
    }
    tetHint = -1;
    return UInterp.interpolate(x, c);  // outside all: OpenFOAM's nearest tet
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::setFluidForces()
{
    checkParticleStates("before the DEM substeps");
    // The fluid velocity the grains see: U, or with a coarse-grained
    // exchange U smoothed by the operator that spreads the drag source
    // (its adjoint), zero-gradient at walls: the grains see the mean over
    // the coarse-graining length, not the mesh's sub-grid drop to the wall
    tmp<volVectorField> tU(fields_.U);
    if (porosity_->smoothsExchange())
    {
        tU = tmp<volVectorField>::New
        (
            IOobject
            (
                "UCoarseGrained", mesh_.time().timeName(), mesh_,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            ),
            mesh_, dimensionedVector(fields_.U.dimensions(), Zero),
            zeroGradientFvPatchVectorField::typeName
        );
        volVectorField& Uc = tU.ref();
        Uc.primitiveFieldRef() = fields_.U.primitiveField();
        const scalarList radii(system_->radii().begin(), system_->radii().end());
        porosity_->smoothDensity(radii, Uc.primitiveFieldRef());
        Uc.correctBoundaryConditions();
    }
    const volVectorField& U = tU();
    autoPtr<interpolation<vector>> UInterp(interpolation<vector>::New(interpolationScheme_, U));
    const volVectorField gradp(fvc::grad(fields_.p));
    const scalar rho = fields_.rho.value();
    const vector G = fields_.drivingPressureGradient.value();
    const scalarField& eps = fields_.porosity.primitiveField();
    const scalarField& nu = fields_.nu.primitiveField();

    const auto& ids = system_->ids();
    const auto& x = system_->positions();
    const auto& v = system_->velocities();
    const auto& r = system_->radii();
    coupling_->startStep(KOfId_.size());
    for (std::size_t i = 0; i < system_->size(); ++i)
    {
        const label c = cellOfId_[ids[i]];
        const point xi = toFoamPoint(x[i]);
        const vector uf = interpolateU(UInterp(), xi, c, tetOfId_[ids[i]]);
        const vector slipVector(uf - toFoam(v[i]));
        const scalar slip = mag(slipVector);
        const scalar Vp = sphereVolume(r[i]);
        const scalar K = drag_->K(eps[c], slip, 2*r[i], rho, rho*nu[c]);
        // Model A: pressure-gradient force and the mean driving gradient
        const vector F = Vp*(G - rho*gradp[c]);
        // The drag as the coupling scheme hands it to the substeps
        const momentumCoupling::substepForces s
        (
            coupling_->substeps
            (
                {label(ids[i]), K, slipVector, system_->particleMass(i), Vp, xi, c, eps[c], rho},
                F
            )
        );
        system_->setFluidForce(i, s.K, toDem(uf), toDem(s.force));
        KOfId_[ids[i]] = K;
        uFluidOfId_[ids[i]] = uf;
    }
}


// ************************************************************************* //
