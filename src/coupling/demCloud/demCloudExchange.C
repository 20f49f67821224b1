/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: the exchange with the fluid after the DEM substeps (solid
    volume to porosity, time-averaged drag to the particle source) and its
    report (volume and momentum checks, drag coupling number). Included by
    demCloudImpl.C.

\*---------------------------------------------------------------------------*/

namespace
{
    //- Largest drag coupling number before the warning (see reportExchange)
    constexpr Foam::scalar couplingNumberLimit = 0.1;
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::reportExchange() const
{
    Info<< "DEM: solid volume mapped " << mappedVolume_ << " of " << particleVolume_
        << " m3, relative error " << (mappedVolume_ - particleVolume_)/max(particleVolume_, VSMALL)
        << " (clipped at porosityMin " << clippedVolume_ << "), momentum exchange imbalance "
        << momentumImbalance_ << nl
        << "DEM: drag coupling number deltaT K/(rho eps) " << couplingNumber_ << endl;
    if (couplingNumber_ > couplingNumberLimit && !couplingWarned_)
    {
        couplingWarned_ = true;
        WarningInFunction
            << "drag coupling number deltaT K/(rho eps) = " << couplingNumber_
            << " in cell " << couplingNumberCell_ << " at "
            << mesh_.C()[couplingNumberCell_] << " (time " << mesh_.time().timeName()
            << ") is above " << couplingNumberLimit << ":" << nl
            << "    the fluid step is not short against the fluid's drag"
            << " relaxation time, and the splitting of the exchange (the DEM"
            << " substeps see the fluid of the start of the step) biases the"
            << " mean velocities: +4 % at 0.07 and +19 % at 0.14 on the 4 mm"
            << " periodic segment (tests/benchmarks/pareto)." << nl
            << "    Reduce deltaT in system/controlDict to at most "
            << mesh_.time().deltaTValue()*0.5*couplingNumberLimit/couplingNumber_
            << " s (keeping the DEM step: nSubsteps in constant/couplingProperties"
            << " in proportion). (Reported once.)" << endl;
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::updateCouplingFields()
{
    mapPorosity();
    mapSource();
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::particleCells
(
    List<point>& centres, scalarList& radii, labelList& cells
) const
{
    const std::size_t n = system_->size();
    const auto& ids = system_->ids();
    centres.setSize(n);
    radii.setSize(n);
    cells.setSize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        centres[i] = toFoamPoint(system_->positions()[i]);
        radii[i] = system_->radii()[i];
        cells[i] = cellOfId_[ids[i]];
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::mapPorosity()
{
    List<point> centres;
    scalarList radii;
    labelList cells;
    const scalarField& V = mesh_.V();
    scalarField solid(mesh_.nCells(), Zero);
    const label nOwned = label(system_->size());
    if (exchange_)
    {
        // Owned particles (exactly split, also across processor faces, or
        // sampled in local cells), then the ghosts whose owner could not
        // place them whole (sampled in local cells), what no processor
        // placed (outside the whole mesh) to the owner's centre cell as
        // in serial, then the model's smoothing
        particleCells(centres, radii, cells);
        scalarList placed(nOwned, Zero);
        porosity_->splitOwned(centres, radii, cells, search_, solid, placed);
        scalarList unplaced(nOwned, Zero);
        for (label i = 0; i < nOwned; ++i)
        {
            unplaced[i] = placed[i] < (1 - 1e-12)*sphereVolume(radii[i]) ? 1 : 0;
        }
        scalarList ghostUnplaced;
        exchange_->toGhosts(unplaced, ghostUnplaced);
        List<point> gCentres;
        scalarList gRadii;
        labelList gCells;
        particleCellsWithGhosts(gCentres, gRadii, gCells);
        DynamicList<point> sc;
        DynamicList<scalar> sr;
        DynamicList<label> which;
        forAll(ghostUnplaced, g)
        {
            if (ghostUnplaced[g] == 0) continue;
            sc.append(gCentres[nOwned + g]);
            sr.append(gRadii[nOwned + g]);
            which.append(g);
        }
        scalarList sampledPlaced(sc.size(), Zero);
        porosity_->sampleGhosts(sc, sr, search_, solid, sampledPlaced);
        scalarList ghostPlaced(ghostUnplaced.size(), Zero);
        forAll(which, k) ghostPlaced[which[k]] = sampledPlaced[k];
        scalarList remote(nOwned, Zero);
        exchange_->sumToOwners(ghostPlaced, remote);
        for (label i = 0; i < nOwned; ++i)
        {
            const scalar Vp = sphereVolume(radii[i]);
            const scalar rest = Vp - placed[i] - remote[i];
            if (unplaced[i] != 0 && rest > 1e-12*Vp) solid[cells[i]] += rest;
        }
        porosity_->finish(radii, solid);
    }
    else
    {
        particleCells(centres, radii, cells);
        porosity_->solidVolume(centres, radii, cells, search_, solid);
    }
    mappedVolume_ = gSum(solid);
    particleVolume_ = 0;
    for (label i = 0; i < nOwned; ++i) particleVolume_ += sphereVolume(radii[i]);
    reduce(particleVolume_, sumOp<scalar>());

    scalarField& eps = fields_.porosity.primitiveFieldRef();
    eps = 1 - solid/V;
    clippedVolume_ = gSum(max(porosityMin_ - eps, scalar(0))*V);
    eps = max(eps, porosityMin_);
    fields_.porosity.correctBoundaryConditions();
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::mapSource()
{
    const std::size_t n = system_->size();
    const auto& ids = system_->ids();
    const scalarField& V = mesh_.V();
    labelList cells(n);
    for (std::size_t i = 0; i < n; ++i) cells[i] = cellOfId_[ids[i]];

    // Time-averaged drag of the last advance to the fluid, split so that
    // at the current U it is exactly minus the sum of particle drags
    scalarField& Kc = fields_.particleDragCoeff.primitiveFieldRef();
    vectorField& Fc = fields_.particleForceExplicit.primitiveFieldRef();
    vectorField dragSum(mesh_.nCells(), Zero);
    scalarField KSum(mesh_.nCells(), Zero);
    vector totalDrag(Zero);
    if (system_->time() > 0 || frozen_)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            // The drag the scheme held, else the substeps' time average
            vector F;
            if (!coupling_->heldDrag(ids[i], F))
            {
                F = frozen_
                  ? vector(KOfId_[ids[i]]*(uFluidOfId_[ids[i]] - toFoam(system_->velocities()[i])))
                  : toFoam(system_->averageDragForce(i));
            }
            dragSum[cells[i]] += F;
            totalDrag += F;
            KSum[cells[i]] += KOfId_[ids[i]];
        }
    }
    // Grains placed in this step with their momentum taken from the
    // water: the fluid's impulse over the step, with the drag
    {
        const scalar dtFluid = mesh_.time().deltaTValue();
        forAll(placedImpulse_, celli)
        {
            if (placedImpulse_[celli] == vector::zero) continue;
            const vector F(placedImpulse_[celli]/dtFluid);
            dragSum[celli] += F;
            totalDrag += F;
        }
        placedImpulse_ = Zero;
    }
    KSum /= V;
    vectorField dragDensity(dragSum/V);
    if (porosity_->smoothsExchange())
    {
        // The source coarse-grained over the porosity's length (the
        // volume integrals kept: the momentum balance stays exact)
        const scalarList radii(system_->radii().begin(), system_->radii().end());
        porosity_->smoothDensity(radii, KSum);
        porosity_->smoothDensity(radii, dragDensity);
    }
    // The implicit part as the coupling scheme has it (explicit: none)
    coupling_->implicitCoeff(KSum, Kc);
    const vectorField& U = fields_.U.primitiveField();
    Fc = -dragDensity + Kc*U;
    fields_.particleDragCoeff.correctBoundaryConditions();
    fields_.particleForceExplicit.correctBoundaryConditions();

    const vector fluidTotal = gSum((Fc - Kc*U)*V);
    reduce(totalDrag, sumOp<vector>());
    momentumImbalance_ = mag(fluidTotal + totalDrag)/max(mag(totalDrag), VSMALL);

    // The fluid step against the fluid's drag relaxation time rho eps/K
    const scalarField number
    (
        mesh_.time().deltaTValue()*KSum
       /(fields_.rho.value()*fields_.porosity.primitiveField())
    );
    couplingNumberCell_ = number.size() ? findMax(number) : -1;
    couplingNumber_ = couplingNumberCell_ >= 0 ? number[couplingNumberCell_] : 0;
}


// ************************************************************************* //
