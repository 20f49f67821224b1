/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Momentum predictor of the volume-averaged (model A) equations:
    d(eps U)/dt + div(eps U U) - div(eps nuEff (grad U + dev2 grad U^T))
    = -eps grad(p) + eps G + (particle source)/rho, p kinematic and without
    the hydrostatic part. nuEff = nu + nut of the turbulence model
    (createTurbulence.H, its divDevRhoReff), nu without
    constant/turbulenceProperties (the same laminar terms, as they were).

\*---------------------------------------------------------------------------*/

// The same operations in the same order as before the turbulence model
// (today's laminar terms, then the particle and fvOptions sources), so a
// case without constant/turbulenceProperties gives bitwise the same results
fvVectorMatrix UEqn
(
    fvm::ddt(porosity, U) + fvm::div(porosityPhi, U)
  - fvm::Sp(fvc::ddt(porosity) + fvc::div(porosityPhi), U)
);
if (turbulence)
{
    UEqn += turbulence->divDevRhoReff(U);
}
else
{
    const volScalarField porosityNu("porosityNu", porosity*nu);
    UEqn -= fvm::laplacian(porosityNu, U);
    UEqn -= fvc::div(porosityNu*dev2(T(fvc::grad(U))));
}
UEqn -=
(
  - fvm::Sp(particleDragCoeff/rho, U)
  + fvOptions(porosity, U)
);

UEqn.relax();
fvOptions.constrain(UEqn);

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
// Pressure diffusivity: the pressure gradient carries the fluid fraction
surfaceScalarField Dp("Dp", fvc::interpolate(porosity*rAU));

// Explicit forces as face fluxes: particle source and mean driving gradient
surfaceScalarField phiForces
(
    "phiForces",
    fvc::flux(rAU*particleForceExplicit/rho)
  + Dp*((drivingPressureGradient/rho) & mesh.Sf())
);
// No force flux through a boundary whose velocity is fixed (the walls, a
// velocity inlet): constrainHbyA fixes HbyA there (on the same patches:
// U not assignable, p not fixedFluxExtrapolatedPressure), and with the
// pressure zeroGradient the flux of the grains' force would carry water
// through the wall (before this: 13 % of the main job's outflow in and out
// of the walls where the sand presses on them). With fixedFluxPressure
// the pressure gradient there is then zero as well.
forAll(U.boundaryField(), patchi)
{
    const fvPatchVectorField& Ub = U.boundaryField()[patchi];
    if
    (
        !Ub.coupled() && !Ub.assignable()
     && !isA<fixedFluxExtrapolatedPressureFvPatchScalarField>(p.boundaryField()[patchi])
    )
    {
        phiForces.boundaryFieldRef()[patchi] = Zero;
    }
}

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        fvc::reconstruct((phiForces - Dp*fvc::snGrad(p)*mesh.magSf())/rAUf)
    );
    fvOptions.correct(U);
}
