/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    seedParticles

Group
    grpPreProcessingUtilities

Description
    Fills a region of a case's mesh with non-overlapping spherical particles
    at a requested volumetric concentration cv and writes the initial
    particle file 0/particles (or the -time directory) read by slurryDemFoam.

    Random sequential insertion: diameters are drawn until their volume
    reaches cv times the region volume (largest first), then each is placed
    at uniformly random centres until it overlaps no other sphere and keeps
    clear of the boundaries (see seedingDomain). Same seed, same file.

    2D meshes (one cell thick, empty front and back): centres on the
    mid-plane; cv = sphere volume / (region area x depth), the slab
    convention of doc/physics.md, reported with the 2D area fraction beside it.

    Dictionary system/seedParticlesDict:
    \verbatim
        region        { type box; min (0 0 0); max (0.5 2e-3 6e-4); } // opt.
        concentration 0.14;                          // cv, (0, 1)
        diameter      { type fixed; value 0.6e-3; }  // or uniform, normal
        seed          1;                             // default 1
        wallGap       0;           // extra wall clearance / radius, >= 0
        velocity      (0 0 0);     // initial velocity [m/s]
        maxAttempts   1000000;     // failed attempts for one particle, [1, 1e8]
    \endverbatim

Usage
    seedParticles [-time t] [-dict file]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "polyMesh.H"
#include "IOdictionary.H"
#include "Random.H"
#include "checkedDict.H"
#include "checkedMesh.H"
#include "diameterDistribution.H"
#include "seedingDomain.H"
#include "overlapGrid.H"
#include "particleFile.H"
#include "safeStderr.H"
#include "casePath.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <functional>

using namespace Foam;
using namespace Foam::seeding;

namespace
{

// Jamming limits of random sequential insertion of equal discs (area
// fraction, Feder 1980) and spheres (volume fraction, Talbot et al. 1991),
// and the densest packings (hexagonal discs, fcc spheres)
const scalar jammingArea2D = 0.547;
const scalar jammingVolume3D = 0.384;
const scalar densestArea2D = 0.9069;
const scalar densestVolume3D = 0.7405;

scalar sphereVolume(const scalar d)
{
    return constant::mathematical::pi/6*pow3(d);
}

scalar discArea(const scalar d)
{
    return constant::mathematical::pi/4*sqr(d);
}


//- Diameters, largest first, whose volume comes closest to targetVolume
scalarList drawDiameters
(
    const diameterDistribution& diameters,
    const scalar targetVolume,
    const label maxParticles,
    const dictionary& seedDict,
    Random& rnd
)
{
    // Before any work: the count the concentration asks for, at most (all
    // grains the smallest diameter). 9e7 grains took minutes to place
    // before the run could say anything, and the solver needs about 230
    // bytes and a few microseconds per grain and substep
    const scalar expected = targetVolume/sphereVolume(diameters.minDiameter());
    if (expected > maxParticles)
    {
        FatalIOErrorInFunction(seedDict)
            << "concentration and diameter in " << seedDict.name() << " ask for up to "
            << expected << " particles (region volume " << targetVolume << " m3 of solid, the"
            << " smallest diameter " << diameters.minDiameter() << " m): more than maxParticles "
            << maxParticles << "." << nl << "    Lower the concentration or the region, raise"
            << " the diameter, or raise maxParticles (an integer in [1, 1e9], default 1e7) to"
            << " confirm a run that large" << exit(FatalIOError);
    }

    DynamicList<scalar> drawn;
    scalar volume = 0;
    for (;;)
    {
        // Take the next one only if that brings the total closer
        const scalar d = diameters.sample(rnd);
        if (volume + 0.5*sphereVolume(d) > targetVolume)
        {
            break;
        }
        drawn.append(d);
        volume += sphereVolume(d);
    }

    // Largest first: big spheres find room while the region is empty
    std::stable_sort(drawn.begin(), drawn.end(), std::greater<scalar>());
    return scalarList(std::move(drawn));
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    // (a full disk under the log ended in a segmentation fault)
    slurry::safeStderr();
    // a blank or a quote in the case path, said before OpenFOAM fails on it
    slurry::checkCasePath(argc, argv, "seedParticles");

    argList::addNote
    (
        "Seed a region of the mesh with non-overlapping random particles at a"
        " volumetric concentration; writes <time>/particles for slurryDemFoam"
    );
    argList::noParallel();
    argList::addOption
    (
        "dict", "file", "Alternative dictionary (default system/seedParticlesDict)"
    );
    argList::addOption
    (
        "time", "time", "Write into this time directory (default startTime)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    // OpenFOAM's createPolyMesh.H, with a mesh file that does not read
    // stopped naming the file and what to do
    Info<< "Create polyMesh for time = " << runTime.timeName() << nl << endl;
    autoPtr<polyMesh> meshPtr;
    slurry::readMeshChecked
    (
        runTime,
        [&]()
        {
            meshPtr.reset
            (
                new polyMesh
                (
                    IOobject(polyMesh::defaultRegion, runTime.timeName(), runTime, IOobject::MUST_READ)
                )
            );
        }
    );
    polyMesh& mesh = meshPtr();

    if (args.found("time"))
    {
        // (a word or nan stopped in OpenFOAM's reader with a floating-point
        // exception; -1 and 1e300 wrote a directory no run starts from)
        // (parsed here: OpenFOAM's readDouble compares a nan and traps)
        const std::string given(args["time"]);
        const bool numeric = !given.empty() && given.find_first_not_of("0123456789.eE+-") == std::string::npos;
        char* end = nullptr;
        const double t = numeric ? std::strtod(given.c_str(), &end) : 0;
        if (!numeric || !end || *end != '\0' || !std::isfinite(t) || t < 0 || t > 1e12)
        {
            FatalErrorInFunction
                << "option -time " << given.c_str() << ": valid a finite time >= 0 and <= 1e12"
                << " s, the directory the particles are written to (default startTime of "
                << runTime.controlDict().name() << ")" << exit(FatalError);
        }
        runTime.setTime(t, 0);
    }

    const IOdictionary seedDict
    (
        IOobject::selectIO
        (
            IOobject
            (
                "seedParticlesDict",
                runTime.system(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE
            ),
            args.get<fileName>("dict", "")
        )
    );

    // Settings

    // A keyword given twice stops (OpenFOAM lets the last one win)
    slurry::checkDuplicates(seedDict.objectPath());
    // Every keyword through checkedDict: ranges, integers, and unknown
    // keywords (typos) refused with the valid ones
    slurry::checkedDict sd(seedDict);
    const scalar cv = sd.requiredNumber
    (
        "concentration", {0, 1, true, true}, "volumetric solid concentration"
    );
    const diameterDistribution diameters
    (
        sd.subDict
        (
            "diameter", "e.g. diameter { type fixed; value 0.6e-3; }; valid types: fixed uniform normal"
        )
    );
    const label seed = sd.integer("seed", 1, 0, labelMax, "random seed");
    const scalar wallGap = sd.number
    (
        "wallGap", 0, {0, 100, false, false}, "extra wall clearance, a fraction of the radius"
    );
    const vector velocity = sd.vectorValue("velocity", Zero, 1e4, "initial velocity, m/s");
    // At most 1e8 (about 15 s of tries for one grain; 1e7 take 1.3 s on
    // the 4 mm segment): maxAttempts 2e9 at a jam tried for 4-5 minutes
    // before it said so, a larger value for hours
    const label maxAttempts = sd.integer
    (
        "maxAttempts", 1000000, 1, 100000000, "failed attempts for one particle"
    );
    const label maxParticles = sd.integer
    (
        "maxParticles", 10000000, 1, 1000000000, "the most particles a seeding may ask for"
    );
    sd.allow("region");  // read by seedingDomain
    sd.checkUnknown();

    const seedingDomain domain(mesh, seedDict, wallGap);
    domain.report(Info);

    if (domain.twoD() && mag(velocity[domain.emptyDir()]) > 0)
    {
        FatalIOErrorInFunction(seedDict)
            << "keyword velocity = " << velocity << " in " << seedDict.name()
            << " has a component along the empty direction of the 2D mesh:"
            << " grains move in the plane of the mesh only; give a velocity"
            << " in that plane" << exit(FatalIOError);
    }

    // Sizes

    Random rnd(seed);
    const scalarList d = drawDiameters(diameters, cv*domain.regionVolume(), maxParticles, seedDict, rnd);
    const label n = d.size();

    scalar solidVolume = 0;
    scalar discAreaSum = 0;
    for (const scalar di : d)
    {
        solidVolume += sphereVolume(di);
        discAreaSum += discArea(di);
    }
    const scalar cvDrawn = solidVolume/domain.regionVolume();

    // Fill fraction in the insertion's own terms: area fraction in 2D
    const scalar fill =
        domain.twoD() ? discAreaSum/domain.regionArea() : cvDrawn;
    const scalar cvPerFill = fill > 0 ? cvDrawn/fill : 1;
    const word fillName = domain.twoD() ? "area fraction" : "volume fraction";

    const scalar limit = diameters.monodisperse()
        ? (domain.twoD() ? jammingArea2D : jammingVolume3D)
        : (domain.twoD() ? densestArea2D : densestVolume3D);
    const word limitName = diameters.monodisperse()
        ? "the jamming limit of random sequential insertion"
        : "the densest packing of equal spheres";

    if (fill > limit)
    {
        FatalIOErrorInFunction(seedDict)
            << "keyword 'concentration' in " << seedDict.name() << ": "
            << cv << " cannot be seeded. It is " << fillName << " " << fill
            << " for these diameters" << (domain.twoD() ? " and depth" : "")
            << ", above " << limitName << ", " << fillName << " " << limit
            << ", that is a reachable maximum of concentration "
            << limit*cvPerFill
            << (domain.twoD() ? " (slab convention)" : "") << "." << nl
            << "    Hint: seed at most concentration " << limit*cvPerFill
            << " (narrow channels jam a little below it) and reach denser"
            << " packs by settling or compacting them in slurryDemFoam."
            << exit(FatalIOError);
    }

    if (n == 0)
    {
        FatalIOErrorInFunction(seedDict)
            << "keyword concentration = " << cv << " in " << seedDict.name()
            << " gives no particle of diameter " << diameters.description().c_str()
            << " in the region (solid volume " << cv*domain.regionVolume()
            << " m3, one grain " << sphereVolume(diameters.maxDiameter()) << " m3):"
            << " nothing would be seeded." << nl << "    Raise concentration,"
            << " enlarge the region or seed smaller grains; for a channel without"
            << " grains write no particles file and remove constant/demProperties"
            << exit(FatalIOError);
    }

    Info<< nl << "Seeding " << n << " particles, diameter "
        << diameters.description().c_str() << ", seed " << seed << nl << endl;

    // Random sequential insertion

    boundBox gridBounds(domain.meshBounds());
    gridBounds.inflate(0.01);
    overlapGrid grid(gridBounds, max(diameters.maxDiameter(), SMALL));

    scalar totalAttempts = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar r = 0.5*d[i];
        bool placed = false;

        for (label attempt = 0; attempt < maxAttempts && !placed; ++attempt)
        {
            ++totalAttempts;
            point c;
            if (!domain.sampleCentre(rnd, r, c))
            {
                FatalIOErrorInFunction(seedDict)
                    << "a particle of diameter " << d[i] << " does not fit"
                    << " in the region " << domain.region()
                    << " of " << seedDict.name()
                    << exit(FatalIOError);
            }
            if
            (
                grid.overlaps(c, r)
             || !domain.clearOfBoundaries(c, r)
             || !domain.insideMesh(c)
            )
            {
                continue;
            }

            bool imageClashes = false;
            for (const vector& shift : domain.imageShifts())
            {
                const point image = c + shift;
                // Spheres straddle the periodic seams, so an image beyond
                // the mesh by up to r + the largest radius can still touch
                if
                (
                    domain.nearMesh(image, r + 0.5*diameters.maxDiameter())
                 && (
                        grid.overlaps(image, r)
                     || !domain.clearOfBoundaries(image, r)
                    )
                )
                {
                    imageClashes = true;
                    break;
                }
            }
            if (!imageClashes)
            {
                grid.insert(c, r);
                placed = true;
            }
        }

        if (!placed)
        {
            scalar placedVolume = 0;
            for (label j = 0; j < i; ++j)
            {
                placedVolume += sphereVolume(d[j]);
            }
            const scalar cvReached = placedVolume/domain.regionVolume();
            FatalIOErrorInFunction(seedDict)
                << "random sequential insertion jammed: placed " << i
                << " of " << n << " particles (concentration " << cvReached
                << ", " << fillName << " " << cvReached/cvPerFill
                << "), then " << maxAttempts << " (maxAttempts) failed"
                << " attempts for the next one, diameter " << d[i] << "."
                << nl << "    keyword 'concentration' in " << seedDict.name()
                << ": requested " << cv << "; this region reached "
                << cvReached << " (" << limitName << " would be " << limit
                << ", concentration " << limit*cvPerFill
                << ", in an open region)." << nl
                << "    Hint: lower 'concentration' or raise 'maxAttempts'."
                << exit(FatalIOError);
        }
    }

    // Report and write

    const scalarField radius(0.5*d);
    Info<< "Seeded " << n << " particles ("
        << (domain.twoD()
            ? "2D slab convention: cv = sphere volume/(region area x depth)"
            : "cv = sphere volume/region volume") << ")" << nl
        << "    concentration cv    " << cvDrawn << " (requested " << cv
        << ")" << nl;
    if (domain.twoD())
    {
        Info<< "    2D area fraction    " << fill << nl;
    }
    Info<< "    solid volume        " << solidVolume << " m3" << nl
        << "    diameter min/max    " << (n ? 2*min(radius) : 0) << " "
        << (n ? 2*max(radius) : 0) << " m" << nl
        << "    insertion attempts  " << totalAttempts << nl;

    const fileName path = writeParticleFile
    (
        IOobject
        (
            "particles",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        vectorField(grid.centres()),
        vectorField(n, velocity),
        radius
    );

    Info<< nl << "Wrote " << path << nl << "End" << nl << endl;

    return 0;
}
