/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    PIMPLE's loop counts in system/fvSolution, before pimpleControl reads
    them (it stops on nCorrectors 1.5 naming no range): nOuterCorrectors 0
    solved no fluid at all, nCorrectors 0 no pressure (the flow then breaks
    continuity), and the run went on in silence. Also reads
    maxContinuityError (default 0.01, in (0, 1]): continuityErrors.H stops
    the run when a step's final pressure correction misses the volume
    balance by more (the tutorials reach 4e-4 at their step). Every
    other PIMPLE keyword is refused (a typo was ignored); so are a
    steadyState or localEuler time scheme and relaxation factors outside
    (0, 1].

\*---------------------------------------------------------------------------*/

// The largest continuity error of a step's final pressure correction
// (continuityErrors.H) before the run stops: a fluid step beyond what the
// coupling can carry loses the volume balance steps before any field goes
// non-finite
scalar maxContinuityError = 0.01;
{
    if (!mesh.solutionDict().isDict("PIMPLE"))
    {
        FatalIOErrorInFunction(mesh.solutionDict())
            << mesh.solutionDict().name() << " has no PIMPLE dictionary"
            << (mesh.solutionDict().found("PIMPLE") ? " (PIMPLE is not a dictionary)" : "")
            << ": slurryDemFoam reads its correctors there." << nl
            << "    Give PIMPLE { nOuterCorrectors 1; nCorrectors 2; momentumPredictor yes;"
            << " nNonOrthogonalCorrectors 0; } (the tutorials' settings)" << exit(FatalIOError);
    }
    const dictionary pimpleDict(mesh.solutionDict().subDict("PIMPLE"));
    slurry::checkedDict pimpleChecked(pimpleDict);
    pimpleChecked.integer("nOuterCorrectors", 1, 1, 1000, "PIMPLE outer loops per time step");
    pimpleChecked.integer("nCorrectors", 1, 1, 1000, "pressure corrections per outer loop");
    pimpleChecked.integer
    (
        "nNonOrthogonalCorrectors", 0, 0, 1000, "non-orthogonal corrections per pressure solve"
    );
    maxContinuityError = pimpleChecked.number
    (
        "maxContinuityError", maxContinuityError, {0, 1, true, false},
        "the largest time step continuity error, sum local, of a step's final pressure correction"
    );
    pimpleChecked.onOff("momentumPredictor", true, "solve the momentum predictor");
    pimpleChecked.onOff("turbOnFinalIterOnly", true, "correct the turbulence on the final outer loop only");
    // read by pimpleControl and setRefCell themselves, which check them
    for (const char* key : {"residualControl", "pRefCell", "pRefPoint", "pRefValue"})
    {
        pimpleChecked.allow(key);
    }
    // A typo (nCorectors) or a keyword of another solver (consistent,
    // transonic, frozenFlow: slurryDemFoam does not act on them) was
    // ignored in silence
    pimpleChecked.checkUnknown
    (
        " (slurryDemFoam's PIMPLE; it has no consistent, transonic, SIMPLErho, solveFlow"
        " or frozenFlow)"
    );
}

// The time scheme: the coupling (the porosity's rate of change, the
// fluid's inertia against the grains) needs a time-accurate one; steadyState
// dropped both in silence and localEuler gives every cell its own step
{
    const dictionary& ddt = mesh.schemesDict().subDict("ddtSchemes");
    for (const word& key : ddt.toc())
    {
        if (ddt.isDict(key)) continue;
        ITstream& is = ddt.lookup(key);
        if (is.size() && is[0].isWord() && (is[0].wordToken() == "steadyState" || is[0].wordToken() == "localEuler"))
        {
            FatalIOErrorInFunction(ddt)
                << "ddtSchemes " << key << " " << is[0].wordToken() << " in " << ddt.name()
                << ": slurryDemFoam is transient (the grains move with the fluid step)."
                << nl << "    Valid time schemes: Euler (the tutorials'), backward, CrankNicolson"
                << exit(FatalIOError);
        }
    }
}

// Under-relaxation in fvSolution's relaxationFactors: a factor of 0 froze
// a field (p stayed 0 with the inlet at 0.04) and one above 1 amplifies
// the correction; valid (0, 1]
if (mesh.solutionDict().isDict("relaxationFactors"))
{
    const dictionary& relax = mesh.solutionDict().subDict("relaxationFactors");
    const std::function<void(const dictionary&)> checkFactors = [&](const dictionary& d)
    {
        for (const entry& e : d)
        {
            if (e.isDict())
            {
                checkFactors(e.dict());
                continue;
            }
            const ITstream& is = e.stream();
            if (is.size() != 1 || !is[0].isNumber() || !(is[0].number() > 0 && is[0].number() <= 1))
            {
                OStringStream found;
                forAll(is, i) found << (i ? " " : "") << is[i];
                FatalIOErrorInFunction(relax)
                    << "relaxation factor " << e.keyword() << " = " << found.str().c_str()
                    << " in " << d.name() << ": valid a number in (0, 1] (1: no relaxation)"
                    << exit(FatalIOError);
            }
        }
    };
    checkFactors(relax);
}
