/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    constant/turbulenceProperties checked before OpenFOAM reads it
    (createTurbulence.H). OpenFOAM passes over what it does not look up:
    a file that does not read (empty, a directory, a broken FoamFile
    header) or a misspelt file name is taken for no file, i.e. a laminar
    carrier; a keyword given twice keeps the last one; a misspelt or
    misplaced keyword (printCoefs, a printCoeffs at the top level, cmu in
    kEpsilonCoeffs) is ignored and its default used; the sub-dictionary
    of another simulationType is ignored. Here each of these stops, naming
    the file, the keyword and the valid ones:
      top level       simulationType (laminar, RAS, LES) and the
                      sub-dictionary of the selected one only;
      RAS, LES        <RAS|LES>Model, turbulence, printCoeffs, kMin,
                      epsilonMin, omegaMin, <model>Coeffs; LES also
                      delta and <delta>Coeffs;
      laminar         laminarModel, printCoeffs, <model>Coeffs;
      <model>Coeffs   the coefficients the model reads (OpenFOAM v1912's
                      names), for the models the solver offers; the
                      values are left to the model.
    The contents of an LES <delta>Coeffs are not checked.

\*---------------------------------------------------------------------------*/

#ifndef slurryCheckTurbulenceProperties_H
#define slurryCheckTurbulenceProperties_H

#include "checkedDict.H"
#include "IOdictionary.H"
#include "Time.H"
#include "HashTable.H"

namespace Foam
{
namespace slurry
{

//- The coefficients each offered model reads from its <model>Coeffs
//  (the constructors of OpenFOAM v1912's models and their bases)
inline const HashTable<wordList>& turbulenceModelCoefficients()
{
    static HashTable<wordList> table;
    if (table.empty())
    {
        table.insert("kEpsilon", wordList({"Cmu", "C1", "C2", "C3", "sigmak", "sigmaEps"}));
        table.insert("realizableKE", wordList({"A0", "C2", "sigmak", "sigmaEps"}));
        table.insert
        (
            "kOmegaSST",
            wordList
            ({
                "alphaK1", "alphaK2", "alphaOmega1", "alphaOmega2", "gamma1", "gamma2",
                "beta1", "beta2", "betaStar", "a1", "b1", "c1", "F3", "decayControl",
                "kInf", "omegaInf"
            })
        );
        table.insert("Smagorinsky", wordList({"Ck", "Ce"}));
        table.insert("kEqn", wordList({"Ck", "Ce"}));
        table.insert("Stokes", wordList());
    }
    return table;
}


//- Stop on a turbulenceProperties that OpenFOAM would misread in silence;
//  readable: the file's header reads as a dictionary
inline void checkTurbulenceProperties(const Time& runTime, const bool readable)
{
    const word fileName0("turbulenceProperties");
    const fileName constantDir(runTime.globalPath()/runTime.constant());
    const fileName file(constantDir/fileName0);
    if (!readable)
    {
        if (exists(file))
        {
            FatalErrorInFunction
                << "constant/" << fileName0 << " (" << file << ") is not a readable"
                << " dictionary: it is empty, a directory or its FoamFile header is broken,"
                << " and would be taken for no file (a laminar carrier)." << nl
                << "    Fix it (a FoamFile { version 2.0; format ascii; class dictionary;"
                << " object " << fileName0 << "; } header, then simulationType and its"
                << " sub-dictionary), or remove it for a laminar carrier" << exit(FatalError);
        }
        for (const fileName& f : readDir(constantDir, fileName::FILE, false))
        {
            // (turbulenceProperty is three edits away; the other files of
            // constant/ are eight or more)
            if (checkedDict::distance(f, fileName0) <= 3)
            {
                FatalErrorInFunction
                    << "constant/" << f.c_str() << " (" << constantDir/f << "): misspelt "
                    << fileName0 << "? It is not read: without constant/" << fileName0
                    << " the run has a laminar carrier." << nl << "    Rename it "
                    << fileName0 << ", or remove it for a laminar carrier" << exit(FatalError);
            }
        }
        return;
    }

    checkDuplicates(file);
    const IOdictionary dict
    (
        IOobject
        (
            fileName0, runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    checkedDict top(dict);
    const wordList types({"laminar", "RAS", "LES"});
    const word type(top.choice("simulationType", "laminar", types));
    for (const word& t : types) top.allow(t);
    top.checkUnknown();
    for (const word& t : types)
    {
        if (t != type && top.found(t))
        {
            FatalIOErrorInFunction(dict)
                << "keyword " << t << " in " << dict.name() << " is for simulationType "
                << t << ", which is not selected (simulationType " << type << "): select "
                << t << " or remove the " << t << " sub-dictionary" << exit(FatalIOError);
        }
    }
    // laminar: the sub-dictionary may be left out (Stokes); RAS and LES:
    // OpenFOAM names a missing one
    if (!dict.isDict(type))
    {
        if (top.found(type))
        {
            top.subDict(type, "the settings of the selected simulationType");
        }
        return;
    }
    checkedDict sub(top.subDict(type));
    const word model(sub.anyWord(type == "laminar" ? word("laminarModel") : word(type + "Model"), word::null));
    sub.allow("printCoeffs");
    if (type != "laminar")
    {
        for (const word k : {"turbulence", "kMin", "epsilonMin", "omegaMin"}) sub.allow(k);
    }
    if (type == "LES")
    {
        const word delta(sub.anyWord("delta", word::null));
        if (delta.size()) sub.allow(delta + "Coeffs");
    }
    if (model.size()) sub.allow(model + "Coeffs");
    sub.checkUnknown();

    const HashTable<wordList>& known = turbulenceModelCoefficients();
    if (model.size() && known.found(model) && sub.dict().found(model + "Coeffs"))
    {
        checkedDict coeffs(sub.subDict(model + "Coeffs", "the model's coefficients"));
        for (const word& k : known[model]) coeffs.allow(k);
        coeffs.checkUnknown
        (
            known[model].empty() ? " (the model has no coefficients)"
          : " (the coefficients of the model)"
        );
    }
}

} // End namespace slurry
} // End namespace Foam

#endif
