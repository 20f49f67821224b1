/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    A parallel run reads the fluid fields of the processor directories: a
    field of the case's start time changed after decomposePar (0/p given
    another inlet pressure, 0/U another velocity) was ignored in silence.
    Where the case's file is newer than a processor's copy, the two are
    compared: the uniform internalField and, patch by patch (processor
    patches left out), every entry but a nonuniform value, numbers to a
    relative 1e-6 (the written precision). A copy of a decomposed case
    (cp -r: any order of dates) has equal contents and passes.

\*---------------------------------------------------------------------------*/

if (Pstream::parRun())
{
    // The entries of a field file to compare, as text with the numbers
    // apart: "internalField", "<patch>.<keyword>"
    auto summary = [&runTime](const fileName& file, const polyBoundaryMesh* patches)
    {
        HashTable<tokenList> out;
        const bool threw = FatalIOError.throwExceptions();
        const bool threwFatal = FatalError.throwExceptions();
        try
        {
            IFstream is(file);
            IOobject header(file.name(), runTime.timeName(), runTime);
            if (!is.good() || !header.readHeader(is))
            {
                FatalIOError.throwExceptions(threw);
                FatalError.throwExceptions(threwFatal);
                return out;
            }
            const dictionary d(is);
            auto keep = [&out](const word& key, const entry& e)
            {
                if (!e.isStream()) return;
                const ITstream& s = e.stream();
                if (s.size() && s[0].isWord() && s[0].wordToken() == "nonuniform") return;
                out.insert(key, tokenList(s));
            };
            if (d.found("internalField")) keep("internalField", *d.findEntry("internalField"));
            const dictionary* bf = d.findDict("boundaryField");
            if (bf)
            {
                for (const entry& p : *bf)
                {
                    if (!p.isDict()) continue;
                    if (patches)
                    {
                        const label i = patches->findPatchID(p.keyword());
                        if (i < 0 || isA<processorPolyPatch>((*patches)[i])) continue;
                    }
                    for (const entry& e : p.dict()) keep(p.keyword() + "." + e.keyword(), e);
                }
            }
        }
        catch (const Foam::error&)
        {
            // (a file that does not read: checkStartFields names it)
            out.clear();
        }
        FatalIOError.throwExceptions(threw);
        FatalError.throwExceptions(threwFatal);
        return out;
    };
    auto same = [](const tokenList& a, const tokenList& b)
    {
        if (a.size() != b.size()) return false;
        forAll(a, i)
        {
            if (a[i].isNumber() && b[i].isNumber())
            {
                const scalar x = a[i].number(), y = b[i].number();
                if (mag(x - y) > 1e-6*max(mag(x), mag(y))) return false;
            }
            else if (a[i].isWord() && b[i].isWord())
            {
                if (a[i].wordToken() != b[i].wordToken()) return false;
            }
            else if (a[i].isPunctuation() && b[i].isPunctuation())
            {
                if (a[i].pToken() != b[i].pToken()) return false;
            }
            else if (a[i].isString() && b[i].isString())
            {
                if (a[i].stringToken() != b[i].stringToken()) return false;
            }
            else
            {
                return false;
            }
        }
        return true;
    };

    auto text = [](const tokenList& l)
    {
        OStringStream os;
        forAll(l, i) os << (i ? " " : "") << l[i];
        return os.str();
    };

    const fileName caseTime(runTime.globalPath()/runTime.timeName());
    string differs;
    for (const fileName& f : readDir(runTime.timePath(), fileName::FILE))
    {
        const fileName procFile(runTime.timePath()/f);
        const fileName caseFile(caseTime/f);
        // The case's file written after this processor's copy (each
        // processor sees its own copy; the case's is the same for all)
        if (!isFile(caseFile) || !(highResLastModified(caseFile) > highResLastModified(procFile)))
        {
            continue;
        }
        const HashTable<tokenList> c(summary(caseFile, &mesh.boundaryMesh()));
        const HashTable<tokenList> p(summary(procFile, &mesh.boundaryMesh()));
        forAllConstIters(c, iter)
        {
            const auto there = p.cfind(iter.key());
            if (!there.found() || same(iter.val(), there.val())) continue;
            OStringStream os;
            os  << caseFile << " (" << iter.key().c_str() << " " << text(iter.val()).c_str()
                << ") differs from " << procFile << " (" << text(there.val()).c_str() << ")";
            differs = os.str();
            break;
        }
        if (differs.size()) break;
    }
    // One message for all processors: the first that found a difference
    List<string> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = differs;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    for (const string& d : all)
    {
        if (d.empty()) continue;
        FatalErrorInFunction
            << "the start time's field " << d.c_str() << ", and was written after"
            << " decomposePar: a parallel run reads the processor directories' fields,"
            << " so the change would be ignored." << nl
            << "    Decompose again (decomposePar -force), or restore the case's file"
            << exit(FatalError);
    }
}
