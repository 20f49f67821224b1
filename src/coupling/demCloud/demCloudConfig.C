/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: the DEM's settings (SystemConfig) from demProperties and
    couplingProperties, every keyword checked.
    Included by demCloudImpl.C (one translation unit, one instantiation).

\*---------------------------------------------------------------------------*/

template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::buildConfig(dem::SystemConfig<Dim>& config)
{
    // Every keyword through checkedDict: range-checked, integers refusing
    // non-integers, unknown keywords (typos) refused with the valid ones
    checkedDict d(demDict_);
    density_ = d.requiredNumber("density", {0, 1e5, true, false}, "particle density, kg/m3");
    const dem::ContactParameter& ar = *dem::findContactParameter("apparentRadiusRatio");
    apparentRadiusRatio_ = d.number("apparentRadiusRatio", ar.defaultValue,
        {ar.lower, ar.upper, ar.lowerOpen, ar.upperOpen}, "lubrication reach R_I/R_T, 1 for none");
    config.rotation = d.onOff("rotation", true);
    config.skin = d.number("skin", 0, {0, 1, false, false}, "neighbour-list skin, m; 0 for automatic");
    // The active subset of the list: the same results, 0 visits every
    // listed pair at every substep
    config.activeSkinSubsteps = d.number("activeSkinSubsteps", 16, {0, 1e4, false, false},
        "active neighbour skin, in substeps of the fastest grain's motion; 0 for off");
    config.exactFreeFlight = d.onOff("exactFreeFlight", false);
    // Free flight skips substeps: with one substep or grains held fixed
    // there are none to skip, and it would be on in name only
    if (config.exactFreeFlight && (frozen_ || nSubsteps_ < 2))
    {
        FatalIOErrorInFunction(demDict_)
            << "keyword exactFreeFlight true in " << demDict_.name() << " cannot act: "
            << (frozen_ ? "frozenParticles true" : "nSubsteps = 1") << " in "
            << couplingDict_.name() << (frozen_ ? " holds the grains fixed (no DEM substeps)"
                : " leaves no substep to take in closed form: valid nSubsteps in [2, 10000000]")
            << " with exactFreeFlight; set exactFreeFlight false, or "
            << (frozen_ ? "frozenParticles false" : "raise nSubsteps") << exit(FatalIOError);
    }
    overlapTolerance_ = d.number("overlapTolerance", 0.01, {0, 1, false, false},
        "largest particle overlap at start, with another particle or a wall, a fraction of the smaller radius");
    relaxOverlaps_ = d.onOff("relaxOverlaps", false);

    // constant/g through checkedDict first: OpenFOAM's reader stops on
    // value (nan 0 0) or (0 -9.81) naming no range, and lets a key given
    // twice or a misspelt one pass
    const fileName gFile(mesh_.time().globalPath()/mesh_.time().constant()/"g");
    if (isFile(gFile))
    {
        checkDuplicates(gFile);
        IFstream is(gFile);
        dictionary gDict(is);
        gDict.name() = gFile;
        checkedDict gc(gDict);
        gc.allow("dimensions");
        // (an empty file, or one with a broken header, read as no gravity)
        if (!gc.found("value"))
        {
            FatalIOErrorInFunction(gDict)
                << "missing keyword value in " << gFile << " (empty, or its FoamFile"
                << " header broken: the grains would fall with no gravity); valid,"
                << " value (x y z) in m/s2, components in [-1000, 1000], e.g. (0 -9.81 0),"
                << " or no constant/g for a run without gravity" << exit(FatalIOError);
        }
        gc.vectorValue("value", Zero, 1e3, "m/s2, gravity");
        gc.checkUnknown();
    }
    const uniformDimensionedVectorField g
    (
        IOobject("g", mesh_.time().constant(), mesh_, IOobject::READ_IF_PRESENT, IOobject::NO_WRITE),
        dimensionedVector(dimAcceleration, Zero)
    );
    checkGravity(g);
    config.gravity = toDem(g.value());
    config.fluidDensity = fields_.rho.value();
    config.fluidViscosity = fields_.rho.value()*gAverage(fields_.nu.primitiveField());
    // p excludes the hydrostatic part: buoyancy is applied by the DEM
    config.buoyancy = true;

    // The contact sub-dictionary: keys, defaults and ranges from the DEM
    // library's one table (slurryDem/contact/ContactSchema.hpp)
    checkedDict c(d.subDict("contact", "the contact law"));
    dem::ContactSettings& s = config.contact;
    for (const dem::ContactParameter& p : dem::contactParameters)
    {
        if (!p.inSettings) continue;
        const word key(std::string(p.key));
        scalar v = p.defaultValue;
        if (p.kind == dem::ParameterKind::real)
        {
            v = c.number(key, p.defaultValue, {p.lower, p.upper, p.lowerOpen, p.upperOpen},
                std::string(p.meaning).c_str());
        }
        else if (p.kind == dem::ParameterKind::onOff)
        {
            v = c.onOff(key, p.defaultValue != 0) ? 1 : 0;
        }
        else
        {
            wordList choices;
            for (const std::string_view w : p.choices) if (!w.empty()) choices.append(word(std::string(w)));
            v = p.choiceIndex(c.choice(key, word(p.defaultText()), choices));
        }
        dem::setContactParameter(s, p.key, v);
    }
    config.timeStepGuard.stepsPerCollision =
        c.number("stepsPerCollision", config.timeStepGuard.stepsPerCollision, {1, 1000, false, false},
            "DEM steps per collision time");
    collisionTime_ = c.number("collisionTime", 0, {0, 1, false, false},
        "linear law: collision time, s; 0 to use normalStiffness");
    if (collisionTime_ > 0 && (c.found("normalStiffness") || s.normalModel == dem::NormalModel::hertz))
    {
        FatalIOErrorInFunction(c.dict())
            << "keyword collisionTime = " << collisionTime_ << " in " << c.dict().name()
            << (c.found("normalStiffness") ? " and normalStiffness are both given: collisionTime sets"
                " the stiffness of the linear law; keep one of them"
                : " is for the linear law; normalModel is hertz (it uses youngModulus and poissonRatio)")
            << exit(FatalIOError);
    }
    c.checkUnknown();
    d.checkUnknown();
    Info<< "DEM contact parameters in effect:";
    for (const dem::ContactParameter& p : dem::contactParameters)
    {
        const scalar v = p.inSettings ? dem::contactParameterValue(s, p.key) : apparentRadiusRatio_;
        Info<< " " << std::string(p.key).c_str() << " " << p.valueText(v).c_str() << ";";
    }
    Info<< nl << endl;

    addWalls(config);
    addPeriodicity(config);
}


// ************************************************************************* //
