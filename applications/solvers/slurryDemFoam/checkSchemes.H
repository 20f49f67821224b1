/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The interpolation schemes of system/fvSchemes, checked at start:
    OpenFOAM v1912 stops on an unknown one with "FOAM FATAL ERROR" and no
    message (surfaceInterpolationScheme::New), at the first use. Checked
    here: every entry of interpolationSchemes, and the interpolation named
    after "Gauss" in gradSchemes, divSchemes and laplacianSchemes (also
    inside cellLimited and other wrappers), against the names of
    OpenFOAM's selection tables; the error names the file, the entry, the
    value and the valid names.

\*---------------------------------------------------------------------------*/

{
    // The names any field type the solver interpolates can select
    wordHashSet valid;
    const auto addTable = [&valid](const auto* table)
    {
        if (table) valid.insert(table->toc());
    };
    addTable(surfaceInterpolationScheme<scalar>::MeshConstructorTablePtr_);
    addTable(surfaceInterpolationScheme<scalar>::MeshFluxConstructorTablePtr_);
    addTable(surfaceInterpolationScheme<vector>::MeshConstructorTablePtr_);
    addTable(surfaceInterpolationScheme<vector>::MeshFluxConstructorTablePtr_);
    addTable(surfaceInterpolationScheme<symmTensor>::MeshConstructorTablePtr_);
    addTable(surfaceInterpolationScheme<symmTensor>::MeshFluxConstructorTablePtr_);
    addTable(surfaceInterpolationScheme<tensor>::MeshConstructorTablePtr_);
    addTable(surfaceInterpolationScheme<tensor>::MeshFluxConstructorTablePtr_);

    const dictionary& schemes = mesh.schemesDict();
    // Token k of entry key of sub-dictionary sub, when it is a word: an
    // interpolation scheme's name
    const auto check = [&](const word& sub, const word& key, const ITstream& is, const label k)
    {
        if (k >= is.size() || !is[k].isWord()) return;
        const word& name = is[k].wordToken();
        if (valid.found(name)) return;
        FatalIOErrorInFunction(schemes)
            << sub << " " << key << ": \"" << name << "\" in " << schemes.name()
            << " is not an interpolation scheme" << nl
            << "    valid: " << flatOutput(valid.sortedToc()) << exit(FatalIOError);
    };
    if (schemes.isDict("interpolationSchemes"))
    {
        const dictionary& d = schemes.subDict("interpolationSchemes");
        for (const entry& e : d)
        {
            if (e.isDict()) continue;
            const ITstream& is = e.stream();
            if (e.keyword() == "default" && is.size() && is[0].isWord() && is[0].wordToken() == "none")
            {
                continue;
            }
            check("interpolationSchemes", e.keyword(), is, 0);
        }
    }
    for (const word sub : {"gradSchemes", "divSchemes", "laplacianSchemes"})
    {
        if (!schemes.isDict(sub)) continue;
        for (const entry& e : schemes.subDict(sub))
        {
            if (e.isDict()) continue;
            const ITstream& is = e.stream();
            for (label k = 0; k + 1 < is.size(); ++k)
            {
                if (is[k].isWord() && is[k].wordToken() == "Gauss")
                {
                    check(sub, e.keyword(), is, k + 1);
                    break;
                }
            }
        }
    }
}

// ************************************************************************* //
