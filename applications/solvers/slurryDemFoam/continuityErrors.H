/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Continuity error of the volume-averaged equations,
    d(eps)/dt + div(eps phi), reported as DPMFoam does; a step whose final
    pressure correction misses it by more than maxContinuityError
    (checkPimple.H) stops the run.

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

    // A lost volume balance stops the run here, steps before a field goes
    // non-finite or a grain is kicked through a wall (the fluid step too
    // large for the coupling: with the implicit pressure force at 40 times
    // the tutorials' step the error grows from 1e-3 to 0.1 in ten steps)
    if
    (
        pimple.finalIter() && pimple.corrPISO() == pimple.nCorrPISO()
     && sumLocalContErr > maxContinuityError
    )
    {
        // The error is reduced: every processor stops here (parallelStop.H)
        slurry::stopTogether
        (
            true,
            [&]()
            {
                FatalErrorIn("main(int, char**)")
                    << "time step continuity error (sum local) " << sumLocalContErr
                    << " at time " << runTime.timeName() << " s exceeds maxContinuityError "
                    << maxContinuityError << " (PIMPLE in system/fvSolution, valid (0, 1]):"
                    << " the fluid's volume balance is lost at deltaT " << runTime.deltaTValue()
                    << " s with pressureCoupling " << (implicitPressure ? "implicit" : "explicit")
                    << " (constant/couplingProperties)." << nl
                    << "    To go on, reduce deltaT (system/controlDict) towards the grains' drag"
                    << " response time, raise nCorrectors (system/fvSolution)"
                    << (implicitPressure ? ", or set pressureCoupling explicit" : "")
                    << exit(FatalError);
            }
        );
    }
}
