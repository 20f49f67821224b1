/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    slurryDemFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for the volume-averaged incompressible flow of water
    through a packing or suspension of sand grains (PIMPLE), in the shape of
    DPMFoam. The fluid fraction (porosity) and the particle momentum source
    (implicit and explicit parts) couple it to the DEM. The carrier is
    laminar, or turbulent with a phase-weighted RAS or LES model of
    constant/turbulenceProperties (createTurbulence.H).

    The channel is driven either by fixed pressures at inlet and outlet, or,
    with cyclic inlet/outlet patches, by drivingPressureGradient (Pa/m) in
    constant/transportProperties.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "poiseuilleWallFvPatchVectorField.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "demCloud.H"
#include "wallFvPatch.H"
#include "fixedFluxExtrapolatedPressureFvPatchScalarField.H"
#include "processorPolyPatch.H"
#include "checkedDict.H"
#include "checkedMesh.H"
#include "parallelStop.H"
#include "checkTurbulenceProperties.H"
#include "slurryTime.H"
#include "caseLock.H"
#include "postProcessingGuard.H"
#include "parallelLaunch.H"
#include "safeStderr.H"
#include "casePath.H"
#include "surfaceInterpolationScheme.H"

#include <malloc.h>

namespace
{

int runSolver(int argc, char *argv[])
{
    // A fatal message that cannot be written (the log on a full disk) must
    // end the run with its exit code, not in OpenFOAM's error recursion
    slurry::safeStderr();
    // a blank or a quote in the case path, said before OpenFOAM fails on it
    slurry::checkCasePath(argc, argv, "slurryDemFoam");

    // Every fluid step frees and allocates again the same temporary
    // fields. By default glibc hands the top of the heap back to the kernel
    // whenever more than 128 KiB is free there, and each hand-back (brk)
    // flushes the TLBs of all cores: about a quarter of the time loop of
    // the 4 mm channel on a 2-core VM (tests/benchmarks/profile). Keep up
    // to 256 MiB of freed heap for reuse instead; results are unchanged.
    mallopt(M_TRIM_THRESHOLD, 256 << 20);

    // mpirun's process count against -parallel and the decomposition, while
    // every process can still stop on its own (before MPI starts)
    slurry::checkParallelLaunch(argc, argv);

    argList::addNote
    (
        "Transient solver for the volume-averaged incompressible flow of a"
        " liquid through sand particles (CFD-DEM, two-way coupled)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    // OpenFOAM's -dry-run builds a simplified mesh, not the case's: the
    // grains cannot be located in it (the 2D check blamed the mesh)
    if (args.found("dry-run") || args.found("dry-run-write"))
    {
        FatalErrorInFunction
            << "option -" << (args.found("dry-run") ? "dry-run" : "dry-run-write")
            << " is not supported by slurryDemFoam: OpenFOAM's dry run replaces the mesh"
            << " by a simplified one, in which the particles cannot be located." << nl
            << "    To check a case, run checkMesh, then a short run (use endTime a few"
            << " deltaT after the start time in system/controlDict)" << exit(FatalError);
    }

    Info<< "Create time\n" << endl;
    // purgeWrite after the particles are written; time controls checked
    slurry::slurryTime runTime(Time::controlDictName, args);
    // One solver per case folder
    const slurry::caseLock lock(runTime);
    #include "checkDecomposed.H"
    #include "createCheckedMesh.H"
    #include "checkProcessorMeshes.H"
    #include "checkProcessorFields.H"
    #include "checkPimple.H"
    #include "checkSchemes.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "createTurbulence.H"
    #include "createFvOptions.H"
    #include "initContinuityErrs.H"
    #include "createReynolds.H"

    // The function objects are built in the first runTime.run(): a stop
    // from then on leaves no header-only postProcessing file
    const slurry::postProcessingGuard postProcessing(runTime);

    Info<< "\nStarting time loop\n" << endl;
    // The time index of the last particles write
    label particlesWritten = -1;

    bool functionObjectsChecked = false;
    while (runTime.run())
    {
        if (!functionObjectsChecked)
        {
            // built by the run() above
            #include "checkFunctionObjects.H"
            functionObjectsChecked = true;
        }
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        laminarTransport.correct();
        nu = laminarTransport.nu();

        if (particles)
        {
            if (implicitPressure) pSeen = p;
            addProfiling(evolve, "slurryDemFoam::particles");
            particles->evolve();
            if (implicitPressure)
            {
                particles->solidMobility(solidMobility);
                solidMobilityf = fvc::interpolate(solidMobility);
            }
        }

        porosityf = fvc::interpolate(porosity);
        porosityPhi = porosityf*phi;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            // (UEqn.H's matrix serves pEqn.H: one section for both, pEqn's
            // own inside it)
            addProfiling(pimpleIteration, "slurryDemFoam::UEqn and pEqn");
            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                addProfiling(pEqn, "slurryDemFoam::pEqn");
                #include "pEqn.H"
            }

            if (turbulence && pimple.turbCorr())
            {
                turbulence->correct();
            }
        }

        runTime.write();
        if (runTime.writeTime())
        {
            #include "reynoldsNumbers.H"
        }
        // The particles last, under a temporary name renamed when complete:
        // a time directory with a particles file is complete (restart)
        if (particles && runTime.writeTime())
        {
            particles->write();
            particlesWritten = runTime.timeIndex();
        }
        // Only now, the new time complete: purgeWrite's removal
        runTime.purgeComplete();
        runTime.reportPace();

        runTime.printExecutionTime(Info);
    }

    // A function object that ends the run with a write (channelStats'
    // stopAtSteady and stopAtClog: Time::writeAndEnd, inside runTime.run())
    // writes the fluid fields after the last step: the particles join them,
    // or that time would look incomplete to a restart
    if (particles && runTime.writeTime() && particlesWritten != runTime.timeIndex())
    {
        particles->write();
        runTime.purgeComplete();
    }

    postProcessing.finished();
    Info<< "End\n" << endl;

    return 0;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    // An exception of the DEM library (src/dem throws std::invalid_argument,
    // std::out_of_range, std::logic_error for inputs its checks refuse)
    // that no start-up check caught stops with its words instead of an
    // abort (terminate, exit 134)
    try
    {
        return runSolver(argc, argv);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "the DEM stopped: " << e.what() << "." << nl
            << "    Its settings are in constant/demProperties (skin,"
            << " apparentRadiusRatio, contact) and the grains in the particles file;"
            << " the message says which value is out of its range" << exit(FatalError);
    }
    return 1;
}


// ************************************************************************* //
