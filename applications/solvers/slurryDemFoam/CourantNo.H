/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Courant number of the interstitial flux. With a fixed fluid step
    (adjustTimeStep no) a Courant number above maxCo is reported with the
    numbers, the place and the setting to change: at the first step above,
    and again each time it rises by half since the last report.

\*---------------------------------------------------------------------------*/

scalar CoNum = 0.0;
scalar meanCoNum = 0.0;
label CoCell = -1;

if (mesh.nInternalFaces())
{
    const scalarField sumPhi(fvc::surfaceSum(mag(phi))().primitiveField());
    const scalarField cellCo(0.5*sumPhi/mesh.V().field()*runTime.deltaTValue());

    CoNum = gMax(cellCo);
    CoCell = findMax(cellCo);
    meanCoNum =
        0.5*(gSum(sumPhi)/gSum(mesh.V().field()))*runTime.deltaTValue();
}

Info<< "Courant Number mean: " << meanCoNum << " max: " << CoNum << endl;

// Courant number of the last report (fixed step above maxCo)
static scalar CoReported = 0;
if (!adjustTimeStep && CoNum > maxCo && CoNum > 1.5*CoReported)
{
    CoReported = CoNum;
    OStringStream where;
    if (CoCell >= 0 && !Pstream::parRun())
    {
        where
            << "; largest in cell " << CoCell << " at " << mesh.C()[CoCell]
            << ", interstitial velocity " << U[CoCell] << " m/s";
    }
    WarningInFunction
        << "fluid Courant number " << CoNum << " exceeds maxCo " << maxCo
        << " (system/controlDict) at time " << runTime.timeName()
        << " with the fixed fluid step deltaT " << runTime.deltaTValue()
        << " s (adjustTimeStep no)" << where.str().c_str()
        << "." << nl
        << "    The flow crosses more than maxCo cells per step: the PIMPLE"
        << " solution loses accuracy and may diverge." << nl
        << "    Set deltaT to at most " << runTime.deltaTValue()*maxCo/CoNum
        << " s in system/controlDict (nSubsteps in constant/couplingProperties"
        << " can then be lowered in proportion), or set adjustTimeStep yes"
        << " to adapt it to maxCo." << nl
        << "    Reported again if it rises above " << 1.5*CoNum << "." << endl;
}
