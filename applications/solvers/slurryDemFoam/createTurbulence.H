/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The carrier's turbulence model, as in DPMFoam: OpenFOAM's phase-weighted
    incompressible models (PhaseIncompressibleTurbulenceModel of the
    singlePhaseTransportModel, the fluid fraction porosity as the phase
    fraction) selected by constant/turbulenceProperties: simulationType
    laminar (Stokes), RAS (kEpsilon, realizableKE, kOmegaSST) or LES
    (Smagorinsky, kEqn), with OpenFOAM's wall functions for nut, k, epsilon
    and omega. A case without constant/turbulenceProperties runs laminar,
    with the stress of UEqn.H (the same terms as the laminar model). The
    file is checked first (checkTurbulenceProperties.H): one that does not
    read, or is misspelt, is not taken for a laminar carrier, and unknown
    keywords are refused.

    The coarse-mesh wall law poiseuilleWall (and the grains' side of it,
    wallProfile) is the sub-grid profile of laminar flow: under a RAS or
    LES model the wall functions give the wall shear, and the two together
    would count the wall twice, so the run stops naming the patch.

\*---------------------------------------------------------------------------*/

autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>>
turbulence;

const bool hasTurbulenceProperties =
    IOobject
    (
        turbulenceModel::propertiesName, runTime.constant(), mesh
    ).typeHeaderOk<IOdictionary>(true);
// What OpenFOAM would misread in silence stops first
// (checkTurbulenceProperties.H)
slurry::checkTurbulenceProperties(runTime, hasTurbulenceProperties);

if (hasTurbulenceProperties)
{
    turbulence = PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        porosity, U, porosityPhi, phi, laminarTransport
    );
    turbulence->validate();
}
else
{
    Info<< "No constant/" << turbulenceModel::propertiesName
        << ": laminar carrier (as simulationType laminar; give the file for"
        << " a RAS or LES model)" << nl << endl;
}

// Laminar: no model, or simulationType laminar. The laminar-range warning
// (reynoldsNumbers.H) is for these runs only.
const bool laminarCarrier =
    !turbulence
 || turbulence->get<word>("simulationType") == "laminar";

if (!laminarCarrier)
{
    const word modelName(turbulence->type());
    forAll(U.boundaryField(), patchi)
    {
        if (isA<slurry::poiseuilleWallFvPatchVectorField>(U.boundaryField()[patchi]))
        {
            FatalErrorInFunction
                << "patch " << mesh.boundary()[patchi].name() << ": U has type "
                << slurry::poiseuilleWallFvPatchVectorField::typeName
                << ", the coarse-mesh wall law of laminar flow, but the carrier is"
                << " turbulent (" << turbulence->get<word>("simulationType")
                << " model " << modelName << " in constant/"
                << turbulenceModel::propertiesName << "): its wall function gives"
                << " the wall shear, and the two together would count the wall"
                << " twice." << nl << "    Give patch "
                << mesh.boundary()[patchi].name() << " the type noSlip in 0/U and"
                << " a wall function in 0/nut (nutUSpaldingWallFunction or"
                << " nutkWallFunction; kqRWallFunction for k, epsilonWallFunction"
                << " or omegaWallFunction), or select simulationType laminar"
                << exit(FatalError);
        }
    }
    if
    (
        particles
     && mesh.lookupObject<IOdictionary>("couplingProperties")
       .getOrDefault<Switch>("wallProfile", false)
    )
    {
        FatalErrorInFunction
            << "wallProfile true in constant/couplingProperties gives the grains"
            << " in the wall cells the laminar sub-grid profile, but the carrier"
            << " is turbulent (" << turbulence->get<word>("simulationType")
            << " model " << modelName << " in constant/"
            << turbulenceModel::propertiesName << ")." << nl
            << "    Set wallProfile false, or select simulationType laminar"
            << exit(FatalError);
    }
}
