/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: the implicit pressure force (pressureCoupling implicit).
    The DEM substeps give each grain the force -V_p rho grad(p) of the
    pressure of the start of the fluid step; the pressure of the end of
    the step answers the grains' displacement over it. With the force
    explicit, the grains feel that answer one fluid step late. Implicit,
    the pressure equation also moves the grains: their displacement under
    the pressure change p' over the step, dx = -D rho V_p grad(p') with
    their drag relaxation, changes the porosity by div((1 - eps) dx), so
    the mixture's volume balance reads

        laplacian(eps Dp + M, p) = d(eps*)/dt + div(eps phiHbyA)
                                   + laplacian(M, p_seen)

    (M = solidMobility, eps* the porosity after the substeps, p_seen the
    pressure the substeps used), the two phases sharing the
    incompressibility as in a two-fluid model. The grains are then moved
    by dx and their velocities changed by dv (correctForPressure), and the
    porosity is mapped again. Included by demCloudImpl.C.

\*---------------------------------------------------------------------------*/

template<int Dim>
template<class Visit>
void Foam::slurry::demCloudImpl<Dim>::forEachPressureResponse(Visit&& visit) const
{
    // m dv/dt = F - K v: v(dt) = (F/K)(1 - e^-x), x(dt) = (F/K)(dt - (1 -
    // e^-x) m/K), x = K dt/m; dx/F = (dt^2/m) (1 - (1 - e^-x)/x)/x, which
    // tends to dt^2/(2 m) (no drag, or dragCoupling explicit, where the
    // substeps hold the drag as a force: K = 0 for them)
    const scalar dt = mesh_.time().deltaTValue();
    const auto& ids = system_->ids();
    const auto& r = system_->radii();
    for (std::size_t i = 0; i < system_->size(); ++i)
    {
        const label c = cellOfId_[ids[i]];
        if (c < 0) continue;
        const scalar m = system_->particleMass(i);
        const scalar x = system_->dragCoefficient(i)*dt/m;
        scalar dx, dv;
        if (x < 1e-4)
        {
            dx = dt*dt/m*(0.5 - x/6);
            dv = dt/m*(1 - 0.5*x);
        }
        else
        {
            const scalar relaxed = -std::expm1(-x);   // 1 - e^-x
            dx = dt*dt/m*(1 - relaxed/x)/x;
            dv = dt/m*relaxed/x;
        }
        visit(i, c, sphereVolume(r[i]), dx, dv);
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::solidMobility(volScalarField& mobility) const
{
    scalarField& M = mobility.primitiveFieldRef();
    M = 0;
    if (!frozen_)
    {
        const scalar dt = mesh_.time().deltaTValue();
        const scalar rho = fields_.rho.value();
        const scalarField& V = mesh_.V();
        forEachPressureResponse
        (
            [&](std::size_t, label c, scalar Vp, scalar dx, scalar)
            {
                M[c] += pressureTheta_*Vp/V[c]*rho*Vp*dx/dt;
            }
        );
    }
    mobility.correctBoundaryConditions();
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::correctForPressure(const volScalarField& pCorrection)
{
    if (frozen_) return;
    addProfiling(pressure, "demCloud::correctForPressure");
    const volVectorField gradp(fvc::grad(pCorrection));
    const scalar rho = fields_.rho.value();
    // A displacement into a wall is cut where the surfaces touch (the
    // wall's contact would hold the grain there); the log says how often
    label cut = 0;
    scalar largestCut = 0;
    forEachPressureResponse
    (
        [&](std::size_t i, label c, scalar Vp, scalar dx, scalar dv)
        {
            const vector F(-pressureTheta_*rho*Vp*gradp[c]);
            const scalar length = system_->displace(i, toDem(dx*F), toDem(dv*F));
            if (length > 0)
            {
                ++cut;
                largestCut = max(largestCut, length);
            }
        }
    );
    reduce(cut, sumOp<label>());
    reduce(largestCut, maxOp<scalar>());
    if (cut)
    {
        Info<< "DEM: the pressure correction's displacement into a wall cut for " << cut
            << " grains (largest cut " << largestCut << " m): a fluid step this large"
            << " moves grains against the walls within one step" << endl;
    }
    // Located as after the substeps: a grain moved into another
    // processor's cells migrates, one through an open patch leaves
    // (counted), one through a wall stops the run
    const label left0 = nLeft_;
    {
        addProfiling(relocate, "demCloud::correctForPressure: locate");
        handleParticlesOutsideMesh();
    }
    if (Pstream::parRun())
    {
        const label removed = returnReduce(nLeft_ - left0, sumOp<label>());
        globalCount_ -= removed;
        if (removed) system_->redistribute();   // ghosts again, for the map
    }
    checkCounts();
    addProfiling(porosity, "demCloud::correctForPressure: porosity");
    mapPorosity();
}


// ************************************************************************* //
