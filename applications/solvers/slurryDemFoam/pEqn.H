/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Pressure corrector of the volume-averaged equations: the continuity
    equation d(eps)/dt + div(eps U) = 0 gives the pressure.

\*---------------------------------------------------------------------------*/

{
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + porosityf*rAUf*fvc::ddtCorr(U, phi)
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    phiHbyA += phiForces;

    // Flux-consistent pressure boundary conditions
    constrainPressure(p, U, phiHbyA, Dp);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(porosityf*Dp, p)
         ==
            fvc::ddt(porosity) + fvc::div(porosityf*phiHbyA)
        );

        // pressureCoupling implicit: the grains' displacement shares the
        // volume balance (demCloudPressure.C)
        tmp<fvScalarMatrix> tmEqn;
        if (implicitPressure)
        {
            tmEqn = fvm::laplacian(solidMobilityf, p);
            pEqn += tmEqn() - fvc::laplacian(solidMobilityf, pSeen);
        }

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            // The fluid's share of the flux
            const surfaceScalarField fluidFlux
            (
                implicitPressure ? pEqn.flux() - tmEqn().flux() : pEqn.flux()
            );
            phi = phiHbyA - fluidFlux/porosityf;

            p.relax();

            U = HbyA
              + rAU*fvc::reconstruct((phiForces - fluidFlux/porosityf)/rAUf);
            U.correctBoundaryConditions();
            fvOptions.correct(U);
            if (implicitPressure && pimple.finalInnerIter())
            {
                particles->correctForPressure(p - pSeen);
            }
        }
    }
    porosityPhi = porosityf*phi;
}

#include "continuityErrors.H"
