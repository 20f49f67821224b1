/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The function objects of system/controlDict, once the first
    runTime.run() has built them. OpenFOAM drops one that fails to build (a
    typo in its type, a region that does not exist) with a warning and
    runs on: channelStats' stopAtSteady and stopAtClog, and every result
    of that object, then disappear in silence. Each enabled entry of
    functions must have been built; and the time controls every function
    object shares must be in range: writePrecision an integer in [1, 30]
    (as in controlDict), writeInterval and executeInterval > 0, timeStart
    not after timeEnd (such an object writes a header and nothing else).

\*---------------------------------------------------------------------------*/

{
    const dictionary* functionsPtr = runTime.controlDict().findDict("functions");
    if (functionsPtr && runTime.functionObjects().status())
    {
        const dictionary& functions = *functionsPtr;
        wordList missing;
        for (const entry& e : functions)
        {
            if (!e.isDict()) continue;
            const dictionary& d = e.dict();
            if (!d.getOrDefault<Switch>("enabled", true)) continue;
            const word name(e.keyword());
            slurry::checkedDict c(d);
            if (d.found("writePrecision"))
            {
                c.integer("writePrecision", 6, 1, 30, "significant digits of the written values");
            }
            const word writeControl(d.getOrDefault<word>("writeControl", "timeStep"));
            const word executeControl(d.getOrDefault<word>("executeControl", "timeStep"));
            for (const auto& ctl : {std::make_pair(word("writeInterval"), writeControl),
                                    std::make_pair(word("executeInterval"), executeControl)})
            {
                if (!d.found(ctl.first)) continue;
                if (ctl.second == "timeStep" || ctl.second == "writeTime" || ctl.second == "outputTime")
                {
                    c.integer(ctl.first, 1, 1, labelMax, "every how many steps (or writes)");
                }
                else
                {
                    c.number(ctl.first, 1, {0, GREAT, true, false}, "the interval, s");
                }
            }
            if (d.found("timeStart") && d.found("timeEnd"))
            {
                const scalar t0 = c.number("timeStart", 0, {-GREAT, GREAT, false, false}, "s");
                const scalar t1 = c.number("timeEnd", GREAT, {-GREAT, GREAT, false, false}, "s");
                if (t1 < t0)
                {
                    FatalIOErrorInFunction(d)
                        << "function object " << name << " in " << runTime.controlDict().name()
                        << ": timeEnd " << t1 << " is before timeStart " << t0 << ", so it would"
                        << " never act; valid timeEnd >= timeStart" << exit(FatalIOError);
                }
            }
            if (runTime.functionObjects().findObjectID(name) < 0) missing.append(name);
        }
        if (missing.size())
        {
            FatalErrorInFunction
                << "the function object" << (missing.size() > 1 ? "s " : " ") << missing
                << " of " << runTime.controlDict().name() << " (functions) could not be built:"
                << " see the warning above (an unknown type, a library not loaded, a bad"
                << " entry). OpenFOAM would run on without "
                << (missing.size() > 1 ? "them" : "it") << " and its results." << nl
                << "    Fix the entry, or set enabled false in it to run without it"
                << exit(FatalError);
        }
    }
}
