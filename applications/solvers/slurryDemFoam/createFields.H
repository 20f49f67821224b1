/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Fields of the fluid phase: pressure, interstitial velocity and flux,
    the fluid fraction (porosity) and the particle momentum source in its
    implicit and explicit parts.

\*---------------------------------------------------------------------------*/

// A case has particles when it has constant/demProperties (else water only)
const bool hasParticles =
    IOobject("demProperties", runTime.constant(), mesh)
   .typeHeaderOk<IOdictionary>(true);

// Not water only by mistake: a demProperties that does not read, or the
// particles' files without it, stop the run
if (!hasParticles)
{
    const fileName demFile(runTime.globalPath()/runTime.constant()/"demProperties");
    if (isFile(demFile))
    {
        FatalErrorInFunction
            << "constant/demProperties (" << demFile << ") is not a readable"
            << " dictionary: it is empty or its FoamFile header is broken." << nl
            << "    Fix it (a FoamFile { version 2.0; format ascii; class"
            << " dictionary; object demProperties; } header, then the keywords),"
            << " or, for a run of water only, remove it and the particles files"
            << exit(FatalError);
    }
    const fileName timeDir(runTime.globalPath()/runTime.timeName());
    for (const word f : {"particles", "particleDragCoeff", "particleForceExplicit"})
    {
        if (isFile(timeDir/f) || isFile(runTime.timePath()/f))
        {
            FatalErrorInFunction
                << "the start time has " << f << " (" << timeDir/f << ") but the case"
                << " has no constant/demProperties: the run would ignore the grains"
                << " and keep their last porosity and drag frozen." << nl
                << "    Give constant/demProperties (the particles' material and"
                << " contact law), or, for a run of water only, remove "
                << "particles, particleDragCoeff and particleForceExplicit from "
                << runTime.timeName() << exit(FatalError);
        }
    }
    const fileName couplingFile(runTime.globalPath()/runTime.constant()/"couplingProperties");
    if (isFile(couplingFile))
    {
        FatalErrorInFunction
            << "the case has constant/couplingProperties but no constant/demProperties:"
            << " the run would ignore the grains." << nl << "    Give"
            << " constant/demProperties, or remove couplingProperties for a run of"
            << " water only" << exit(FatalError);
    }
}

// Before any field is read: a start time left incomplete by a run killed
// while writing stops here with the previous complete time
if (hasParticles)
{
    slurry::demCloud::checkStartTime(runTime);
}

Info<< "Reading transportProperties\n" << endl;

volScalarField p
(
    IOobject("p", runTime.timeName(), mesh,
        IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// Interstitial fluid velocity (fluid volume average), as DPMFoam's Uc
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh,
        IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// The start fields' dimensions and values, before any equation uses them:
// a wrong dimension set aborted in the first equation with a stack trace,
// and a velocity of 1e160 m/s overflowed in the drag
{
    const auto checkDims = [](const auto& f, const dimensionSet& dims, const char* what)
    {
        if (f.dimensions() != dims)
        {
            FatalErrorInFunction
                << "field " << f.objectPath() << " has dimensions " << f.dimensions() << "; " << what
                << " needs " << dims << ": fix its dimensions entry" << exit(FatalError);
        }
    };
    checkDims(p, dimPressure/dimDensity, "the kinematic pressure p (m2/s2)");
    checkDims(U, dimVelocity, "the velocity U (m/s)");
    // Every value of the internal field and of each patch: components
    // finite and within the bound first (mag of 1e160 overflows, and
    // OpenFOAM traps that), then the magnitude
    const auto checkValues = [&mesh](const auto& f, const scalar bound, const char* what, const char* unit)
    {
        const auto check = [&](const auto& values, const word& where)
        {
            forAll(values, i)
            {
                bool ok = true;
                for (direction d = 0; d < pTraits<typename std::decay_t<decltype(values)>::value_type>::nComponents; ++d)
                {
                    const scalar c = component(values[i], d);
                    ok = ok && std::isfinite(c) && std::abs(c) <= bound;
                }
                if (!ok || mag(values[i]) > bound)
                {
                    FatalErrorInFunction
                        << "field " << f.objectPath() << ": " << where << " has the " << what << " "
                        << values[i] << " (value " << i << "): valid finite with |" << f.name()
                        << "| <= " << bound << " " << unit << exit(FatalError);
                }
            }
        };
        check(f.primitiveField(), "internalField");
        forAll(f.boundaryField(), patchi)
        {
            check(f.boundaryField()[patchi], "boundaryField " + mesh.boundary()[patchi].name());
        }
    };
    // (1e4 m/s: the bound on the particles' and the feed's velocity)
    checkValues(U, 1e4, "velocity", "m/s");
    checkValues(p, 1e12, "kinematic pressure", "m2/s2");
    // 2D: the fluid moves in the mesh's plane (a component along the
    // empty direction entered the first step's drag)
    if (mesh.nSolutionD() == 2)
    {
        const Vector<label>& solD = mesh.solutionD();
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solD[d] >= 0) continue;
            const scalar largest = gMax(mag(U.primitiveField().component(d))());
            if (largest > 0)
            {
                FatalErrorInFunction
                    << "field " << U.objectPath() << ": internalField has a velocity component"
                    << " up to " << largest << " m/s along " << vector::componentNames[d]
                    << ", the empty direction of this 2D mesh: the flow is in the mesh's plane."
                    << nl << "    Give U with that component 0" << exit(FatalError);
            }
        }
    }
}

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

// nu through our check first: OpenFOAM's reader stopped on nu nan or a
// word naming no range ("attempt to read beyond EOF")
{
    const fileName tpFile(runTime.globalPath()/runTime.constant()/"transportProperties");
    if (isFile(tpFile))
    {
        IFstream is(tpFile);
        dictionary tp(is);
        tp.name() = tpFile;
        const entry* e = tp.findEntry("nu", keyType::LITERAL);
        if (e && !e->isDict())
        {
            // nu 1e-6; or nu [0 2 -1 0 0 0 0] 1e-6;: the value is the last token
            const ITstream& ts = e->stream();
            OStringStream found;
            forAll(ts, i) found << (i ? " " : "") << ts[i];
            if (!ts.size() || !ts[ts.size() - 1].isNumber() || !std::isfinite(ts[ts.size() - 1].number()))
            {
                FatalIOErrorInFunction(tp)
                    << "keyword nu = " << found.str().c_str() << " in " << tpFile
                    << " is not a finite number; valid (0, 1] (kinematic viscosity, m2/s),"
                    << " e.g. nu 1e-6; or nu [0 2 -1 0 0 0 0] 1e-6;" << exit(FatalIOError);
            }
            const scalar nuValue = ts[ts.size() - 1].number();
            if (!(nuValue > 0 && nuValue <= 1))
            {
                FatalIOErrorInFunction(tp)
                    << "keyword nu = " << nuValue << " in " << tpFile << " is out of range;"
                    << " valid (0, 1] (kinematic viscosity, m2/s: water 1e-6, glycerol 1.2e-3)"
                    << exit(FatalIOError);
            }
            // nu [dims] value: the dimensions of a kinematic viscosity (a
            // wrong set aborted later in an equation with a stack trace)
            if (ts.size() > 1)
            {
                ITstream dims("nu", tokenList(ts.begin(), ts.end() - 1));
                bool ok = false;
                const bool threw = FatalError.throwExceptions();
                const bool threwIO = FatalIOError.throwExceptions();
                try
                {
                    dimensionSet ds(dimless);
                    dims >> ds;
                    ok = (ds == dimViscosity);
                }
                catch (const Foam::error&) {}
                FatalError.throwExceptions(threw);
                FatalIOError.throwExceptions(threwIO);
                if (!ok)
                {
                    FatalIOErrorInFunction(tp)
                        << "keyword nu = " << found.str().c_str() << " in " << tpFile
                        << ": the dimensions are not those of a kinematic viscosity; valid"
                        << " nu [0 2 -1 0 0 0 0] " << nuValue << "; or nu " << nuValue << ";"
                        << exit(FatalIOError);
                }
            }
        }
    }
}
singlePhaseTransportModel laminarTransport(U, phi);
volScalarField nu("nu", laminarTransport.nu());

const dictionary& transportDict = laminarTransport;
if (!(gMin(nu.primitiveField()) > 0))
{
    FatalIOErrorInFunction(transportDict)
        << "nu = " << gMin(nu.primitiveField()) << " in " << transportDict.name()
        << " must be > 0 (kinematic viscosity, m2/s)" << exit(FatalIOError);
}

// Every keyword of transportProperties through checkedDict: a typo
// (drivingPressureGradiant) would otherwise leave a periodic channel
// without its drive in silence
slurry::checkDuplicates(laminarTransport.objectPath());
slurry::checkedDict transportChecked(transportDict);
transportChecked.allow("transportModel");
transportChecked.allow("nu");
transportChecked.allow
(
    transportDict.getOrDefault<word>("transportModel", "Newtonian") + "Coeffs"
);
const dimensionedScalar rho
(
    "rho", dimDensity,
    transportChecked.requiredNumber("rho", {0, 1e5, true, false}, "fluid density, kg/m3")
);

// Mean driving pressure gradient -grad(p_mean) [Pa/m] for periodic
// (cyclic) channels; it acts on the fluid as porosity*G and, in the coupled
// solver, on every particle as V_p*G (model A: see README)
const dimensionedVector drivingPressureGradient
(
    "drivingPressureGradient",
    dimPressure/dimLength,
    transportChecked.vectorValue
    (
        "drivingPressureGradient", Zero, 1e12, "Pa/m, the periodic channel's drive"
    )
);
transportChecked.checkUnknown();
// 2D: a drive along the empty direction would act on nothing but the grains
{
    const Vector<label>& D = mesh.solutionD();
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        if (D[k] < 0 && drivingPressureGradient.value()[k] != 0)
        {
            FatalIOErrorInFunction(transportDict)
                << "keyword drivingPressureGradient = " << drivingPressureGradient.value()
                << " in " << transportDict.name() << " has a component along "
                << vector::componentNames[k] << ", the empty direction of this 2D mesh:"
                << " valid, a gradient in the mesh's plane (" << vector::componentNames[k]
                << " component 0)" << exit(FatalIOError);
        }
    }
}

// Fluid fraction: read from 0/ when present, else uniform 1
volScalarField porosity
(
    IOobject("porosity", runTime.timeName(), mesh,
        IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("porosity", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);
if (gMin(porosity.primitiveField()) <= 0 || gMax(porosity.primitiveField()) > 1)
{
    FatalErrorInFunction
        << "field porosity in " << porosity.objectPath()
        << " has values outside (0, 1]: min " << gMin(porosity.primitiveField())
        << ", max " << gMax(porosity.primitiveField())
        << exit(FatalError);
}

// Track the old-time porosity from the start: ddt(porosity) of the first
// step after a restart then equals the uninterrupted run's
porosity.oldTime();

surfaceScalarField porosityf("porosityf", fvc::interpolate(porosity));
surfaceScalarField porosityPhi("porosityPhi", porosityf*phi);

// Particle momentum source on the fluid, per unit mixture volume:
//   f = particleForceExplicit - particleDragCoeff*U
// The implicit part enters the matrix, the explicit part the face fluxes
// (as DPMFoam does), which avoids checkerboarding on coarse meshes.
volScalarField particleDragCoeff
(
    IOobject("particleDragCoeff", runTime.timeName(), mesh,
        IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimDensity/dimTime, Zero),
    zeroGradientFvPatchScalarField::typeName
);

volVectorField particleForceExplicit
(
    IOobject("particleForceExplicit", runTime.timeName(), mesh,
        IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector(dimForce/dimVolume, Zero),
    zeroGradientFvPatchVectorField::typeName
);

// The particles, when the case has constant/demProperties (else water only)
autoPtr<slurry::demCloud> particles;
if (hasParticles)
{
    particles = slurry::demCloud::New
    ({
        U, p, rho, nu, drivingPressureGradient,
        porosity, particleDragCoeff, particleForceExplicit
    });
}

// pressureCoupling implicit (couplingProperties): the pressure the grains
// felt over the step and their displacement per unit pressure gradient
const bool implicitPressure = particles && particles->implicitPressure();
volScalarField pSeen("pSeen", p);
volScalarField solidMobility
(
    IOobject("solidMobility", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh, dimensionedScalar(dimTime, Zero), calculatedFvPatchScalarField::typeName
);
surfaceScalarField solidMobilityf("solidMobilityf", fvc::interpolate(solidMobility));
