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
        // The error is reduced: every processor stops here. In parallel all
        // end through std::exit, the master printing the message (an
        // MPI_Abort runs no exit handler, and postProcessingGuard's is one)
        const bool par = Pstream::parRun();
        const bool threw = FatalError.throwExceptions(par);
        try
        {
            FatalErrorInFunction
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
        catch (const Foam::error& e)
        {
            if (!par) throw;
            if (Pstream::master())
            {
                Perr<< nl << e << nl << "\nFOAM parallel run exiting\n" << endl;
            }
        }
        FatalError.throwExceptions(threw);
        // every process waits for the master's message to be out: mpirun
        // ends the job when the first of them exits
        if (par) returnReduce(true, andOp<bool>());
        std::exit(1);
    }
}
