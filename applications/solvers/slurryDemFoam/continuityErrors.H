/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Continuity error of the volume-averaged equations,
    d(eps)/dt + div(eps phi), reported as DPMFoam does.

\*---------------------------------------------------------------------------*/

{
    const volScalarField contErr(fvc::ddt(porosity) + fvc::div(porosityPhi));

    const scalar sumLocalContErr = runTime.deltaTValue()*mag(contErr)().weightedAverage(mesh.V()).value();
    const scalar globalContErr = runTime.deltaTValue()*contErr.weightedAverage(mesh.V()).value();
    cumulativeContErr += globalContErr;

    Info<< "time step continuity errors : sum local = " << sumLocalContErr
        << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr
        << endl;
}
