/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleBoundaryModel.H"
#include "demSettings.H"
#include "checkedDict.H"
#include "wallPolyPatch.H"
#include "emptyPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "wedgePolyPatch.H"
#include "processorPolyPatch.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(particleBoundaryModel, 0);
    defineRunTimeSelectionTable(particleBoundaryModel, dictionary);
}
}


namespace
{
// "(a b c)"
Foam::string choices(const Foam::wordList& words)
{
    Foam::string s("(");
    forAll(words, i) s += (i ? " " : "") + words[i];
    return s + ")";
}

// No grain enters through a wall, an empty, symmetry or wedge patch
bool closed(const Foam::polyPatch& q)
{
    using namespace Foam;
    return isA<wallPolyPatch>(q) || isA<emptyPolyPatch>(q) || isA<symmetryPlanePolyPatch>(q)
        || isA<symmetryPolyPatch>(q) || isA<wedgePolyPatch>(q);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleBoundaryModel::particleBoundaryModel
(
    const dictionary& coeffs,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    coeffs_(coeffs),
    nInjected_(0)
{}


// * * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::wordList Foam::slurry::particleBoundaryModel::keywords()
{
    wordList keys({"particleBoundaryModel", "recycleOutflow", "inletPatch"});
    if (dictionaryConstructorTablePtr_)
    {
        for (const word& t : dictionaryConstructorTablePtr_->sortedToc())
        {
            keys.append(t + "Coeffs");
        }
    }
    return keys;
}


Foam::autoPtr<Foam::slurry::particleBoundaryModel>
Foam::slurry::particleBoundaryModel::New
(
    const dictionary& couplingDict,
    const fvMesh& mesh
)
{
    const wordList valid(dictionaryConstructorTablePtr_->sortedToc());
    word modelType("remove");
    dictionary coeffs;
    if (couplingDict.found("recycleOutflow"))
    {
        // The old form: recycleOutflow true|false, inletPatch at the top
        if (couplingDict.found("particleBoundaryModel"))
        {
            FatalIOErrorInFunction(couplingDict)
                << "both recycleOutflow (the old form) and particleBoundaryModel are set in "
                << couplingDict.name() << "; keep only particleBoundaryModel "
                << choices(valid).c_str() << " (recycleOutflow true is particleBoundaryModel"
                << " recycle; false is remove)" << exit(FatalIOError);
        }
        const bool recycle = couplingDict.get<bool>("recycleOutflow");
        modelType = recycle ? "recycle" : "remove";
        coeffs.name() = couplingDict.name();
        // (inletPatch was read only when recycling)
        if (recycle && couplingDict.found("inletPatch"))
        {
            coeffs.add("inletPatch", couplingDict.get<word>("inletPatch"));
        }
        Info<< "particleBoundaryModel: recycleOutflow " << Switch(recycle)
            << " (the old form) read as particleBoundaryModel " << modelType;
        if (recycle)
        {
            Info<< "; recycleCoeffs { inletPatch "
                << coeffs.getOrDefault<word>("inletPatch", "inlet") << "; }";
        }
        Info<< " in " << couplingDict.name() << nl;
    }
    else
    {
        modelType = checkedDict(couplingDict).choice("particleBoundaryModel", "remove", valid);
        if (couplingDict.found("inletPatch"))
        {
            FatalIOErrorInFunction(couplingDict)
                << "keyword inletPatch at the top level of " << couplingDict.name()
                << " belongs to the old form (recycleOutflow); with particleBoundaryModel "
                << modelType << " give it as " << modelType << "Coeffs { inletPatch "
                << couplingDict.get<word>("inletPatch") << "; }" << exit(FatalIOError);
        }
        const word coeffsName(modelType + "Coeffs");
        if (couplingDict.found(coeffsName))
        {
            coeffs = couplingDict.subDict(coeffsName);
        }
        else
        {
            coeffs.name() = couplingDict.name()/coeffsName;
        }
    }

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(couplingDict)
            << "unknown particleBoundaryModel " << modelType << " in " << couplingDict.name()
            << "; valid: " << choices(valid).c_str() << exit(FatalIOError);
    }
    Info<< "particleBoundaryModel " << modelType << nl;
    return cstrIter()(coeffs, couplingDict, mesh);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::slurry::particleBoundaryModel::findPatch
(
    const dictionary& dict, const word& key, const word& deflt, const bool coupledAllowed
) const
{
    const word name(checkedDict(dict).anyWord(key, deflt));
    const polyBoundaryMesh& bm = mesh_.boundaryMesh();
    const label patchi = bm.findPatchID(name);
    if (patchi < 0)
    {
        FatalIOErrorInFunction(dict)
            << key << " " << name << " is not a patch of the mesh; patches: "
            << bm.names() << exit(FatalIOError);
    }
    // Grains enter through an open boundary only: through a wall (no
    // inflow) a feed never feeds, and a grain recycled there is put in
    // the wall's middle; an empty, symmetry or wedge patch is no inlet
    // either. A cyclic one is legal where the model allows it (recycle: no
    // grain leaves a periodic channel, the recycling never acts), not for
    // a feed, which would add grains that never leave.
    const polyPatch& pp = bm[patchi];
    if (pp.coupled() && !coupledAllowed)
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << key << " = " << name << " in " << dict.name() << " is a patch"
            << " of type " << pp.type() << ": a periodic channel has no inlet, and a feed there"
            << " would add grains that never leave." << nl << "    Valid for " << type() << ", an open"
            << " inlet patch (a channel with an outlet); in a periodic channel use"
            << " particleBoundaryModel recycle (or remove) and seed the grains with seedParticles"
            << exit(FatalIOError);
    }
    if (closed(pp))
    {
        wordList open;
        for (const polyPatch& q : bm)
        {
            if (!closed(q) && !isA<processorPolyPatch>(q)) open.append(q.name());
        }
        FatalIOErrorInFunction(dict)
            << "keyword " << key << " = " << name << " in " << dict.name() << " is a patch of"
            << " type " << pp.type() << ": grains enter through an open boundary; valid, a"
            << " patch that is not a wall, empty, symmetry or wedge: " << open
            << exit(FatalIOError);
    }
    return patchi;
}


Foam::wordList Foam::slurry::particleBoundaryModel::checkInflow
(
    const dictionary& dict, const word& key, const label patchi
) const
{
    // The other open patches (not closed, not coupled: a cyclic inlet is
    // legal, no grain leaves a periodic channel)
    const polyBoundaryMesh& bm = mesh_.boundaryMesh();
    wordList others;
    if (bm[patchi].coupled()) return others;
    DynamicList<label> open;
    for (const polyPatch& q : bm)
    {
        if (q.index() != patchi && !closed(q) && !q.coupled()) open.append(q.index());
    }
    for (const label i : open) others.append(bm[i].name());
    if (!mesh_.foundObject<volScalarField>("p") || !mesh_.foundObject<volVectorField>("U"))
    {
        return others;
    }
    // The fluid at the start: the total pressure of a patch (its mean p
    // less the drive's part, G/rho . x, p being kinematic) and its flux
    const volScalarField& p = mesh_.lookupObject<volScalarField>("p");
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    vector drive(Zero);
    if (mesh_.foundObject<IOdictionary>("transportProperties"))
    {
        const dictionary& tp = mesh_.lookupObject<IOdictionary>("transportProperties");
        const scalar rho = tp.getOrDefault<scalar>("rho", 1);
        if (rho > 0) drive = tp.getOrDefault<vector>("drivingPressureGradient", Zero)/rho;
    }
    auto total = [&](label i)
    {
        const scalarField& magSf = mesh_.magSf().boundaryField()[i];
        const scalar area = gSum(magSf);
        if (!(area > 0)) return scalar(0);
        const vectorField& Cf = mesh_.Cf().boundaryField()[i];
        return gSum((p.boundaryField()[i] - (drive & Cf))*magSf)/area;
    };
    auto flux = [&](label i)
    {
        return gSum(U.boundaryField()[i] & mesh_.Sf().boundaryField()[i]);
    };
    const scalar pIn = total(patchi), qIn = flux(patchi);
    for (const label j : open)
    {
        const scalar pJ = total(j), qJ = flux(j);
        const bool higher = pJ - pIn > 1e-9*(mag(pJ) + mag(pIn)) + VSMALL;
        if (higher || (qJ < 0 && !(qIn < 0)))
        {
            FatalIOErrorInFunction(dict)
                << "keyword " << key << " = " << bm[patchi].name() << " in " << dict.name()
                << " is not where the fluid enters: patch " << bm[j].name() << " has "
                << (higher ? "the higher pressure" : "the inflow") << " at the start (mean"
                << " total kinematic pressure " << pJ << " against " << pIn << " m2/s2, flux "
                << qJ << " against " << qIn << " m3/s, < 0 into the mesh)." << nl
                << "    Grains would be put in where they leave, outside the mesh, or fed"
                << " against the flow; valid, the inflow patch: " << key << " "
                << bm[j].name() << " (or a cyclic patch in a periodic channel)"
                << exit(FatalIOError);
        }
    }
    return others;
}


void Foam::slurry::particleBoundaryModel::readState
(
    const dictionary& particlesFile, bool master
)
{
    const dictionary stats(particlesFile.subOrEmptyDict("statistics"));
    nInjected_ = master ? stats.getOrDefault<label>("recycled", 0) : 0;
}


void Foam::slurry::particleBoundaryModel::writeStatistics
(
    Ostream& os, label injected
) const
{
    os.writeEntry("recycled", injected);
    os.writeEntry("waiting", nWaiting());
}


void Foam::slurry::particleBoundaryModel::writeState(Ostream& os) const
{
    os.writeEntry("waitingId", labelList());
    os.writeEntry("waitingPosition", vectorField());
    os.writeEntry("waitingVelocity", vectorField());
    os.writeEntry("waitingRadius", scalarField());
}
