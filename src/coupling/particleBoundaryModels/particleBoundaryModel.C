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
    const dictionary& dict, const word& key, const word& deflt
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
    // either. (A cyclic one is legal: no grain leaves a periodic channel,
    // the recycling never acts.)
    auto closed = [](const polyPatch& q)
    {
        return isA<wallPolyPatch>(q) || isA<emptyPolyPatch>(q) || isA<symmetryPlanePolyPatch>(q)
            || isA<symmetryPolyPatch>(q) || isA<wedgePolyPatch>(q);
    };
    const polyPatch& pp = bm[patchi];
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
