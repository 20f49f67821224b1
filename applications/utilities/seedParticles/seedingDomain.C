/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

// tetrahedron.H first: it completes tetPoints before its inline functions
#include "tetrahedron.H"
#include "seedingDomain.H"
#include "checkedDict.H"
#include "emptyPolyPatch.H"
#include "wedgePolyPatch.H"
#include "wallPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "tetPoints.H"
#include "plane.H"
#include "treeBoundBox.H"

namespace
{

//- Collects the pieces of a sliced tet on one side of a plane
class appendTets
{
    Foam::DynamicList<Foam::tetPoints>& tets_;

public:

    explicit appendTets(Foam::DynamicList<Foam::tetPoints>& tets)
    :
        tets_(tets)
    {}

    void operator()(const Foam::tetPoints& tet)
    {
        tets_.append(tet);
    }
};


//- Volume of a tet inside a box: slice by each face plane, keep the inside
Foam::scalar tetVolumeInBox
(
    const Foam::tetPoints& tet,
    const Foam::boundBox& box
)
{
    using namespace Foam;

    DynamicList<tetPoints> inside(1);
    inside.append(tet);
    DynamicList<tetPoints> kept;

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        for (const scalar sign : {-1.0, 1.0})
        {
            vector normal(Zero);
            normal[d] = sign;
            const point& origin = sign < 0 ? box.min() : box.max();
            const plane face(origin, normal);

            // Normal points out of the box: "below" is inside
            kept.clear();
            appendTets keep(kept);
            tetPointRef::dummyOp discard;
            for (const tetPoints& t : inside)
            {
                t.tet().sliceWithPlane(face, discard, keep);
            }
            inside.transfer(kept);
        }
    }

    scalar vol = 0;
    for (const tetPoints& t : inside)
    {
        vol += mag(t.tet().mag());
    }
    return vol;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::seeding::seedingDomain::readRegion(const dictionary& seedDict)
{
    region_ = meshBounds_;
    holdLow_ = false;
    holdHigh_ = false;

    if (!seedDict.found("region", keyType::LITERAL))
    {
        return;
    }

    slurry::checkedDict sd(seedDict);
    const dictionary& dict = sd.subDict("region", "e.g. region { type box; min (0 0 0); max (0.5 2e-3 6e-4); }");
    slurry::checkedDict c(dict);
    c.choice("type", "box", {"box"});
    for (const word key : {"min", "max"})
    {
        if (!c.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "missing keyword " << key << " in " << dict.name()
                << " (a corner of the box, m)" << exit(FatalIOError);
        }
    }
    const point boxMin = c.vectorValue("min", Zero, 1e6, "lower corner of the box, m");
    const point boxMax = c.vectorValue("max", Zero, 1e6, "upper corner of the box, m");
    c.checkUnknown();

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (label(d) == emptyDir_)
        {
            continue;   // the slab spans the whole depth
        }
        if (!(boxMax[d] > boxMin[d]))
        {
            FatalIOErrorInFunction(dict)
                << "keywords 'min' and 'max' in " << dict.name()
                << ": max must exceed min in every direction, got min "
                << boxMin << " max " << boxMax
                << exit(FatalIOError);
        }
        region_.min()[d] = max(boxMin[d], meshBounds_.min()[d]);
        region_.max()[d] = min(boxMax[d], meshBounds_.max()[d]);
        holdLow_[d] = boxMin[d] > meshBounds_.min()[d];
        holdHigh_[d] = boxMax[d] < meshBounds_.max()[d];

        if (!(region_.max()[d] > region_.min()[d]))
        {
            FatalIOErrorInFunction(dict)
                << "region box min " << boxMin << " max " << boxMax
                << " in " << dict.name() << " does not overlap the mesh"
                << " bounds " << meshBounds_
                << exit(FatalIOError);
        }
    }
}


Foam::autoPtr<Foam::indexedOctree<Foam::treeDataFace>>
Foam::seeding::seedingDomain::faceTree
(
    const polyMesh& mesh,
    const labelList& faces
)
{
    if (faces.empty())
    {
        return nullptr;
    }

    // Own generator: the seeding's random sequence must not depend on this
    Random rndGen(261782);
    treeBoundBox bb(mesh.points());
    bb = bb.extend(rndGen, 1e-4);
    bb.min() -= point::uniform(ROOTVSMALL);
    bb.max() += point::uniform(ROOTVSMALL);

    return autoPtr<indexedOctree<treeDataFace>>::New
    (
        treeDataFace(true, mesh, faces),
        bb,
        8,      // maxLevel
        10,     // leafSize
        3.0     // duplicity
    );
}


void Foam::seeding::seedingDomain::classifyPatches()
{
    DynamicList<label> wallFaces;
    DynamicList<label> openFaces;
    DynamicList<vector> shifts;

    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        const labelList faces(identity(pp.size(), pp.start()));

        if (isA<emptyPolyPatch>(pp))
        {
            continue;
        }
        if (isA<wedgePolyPatch>(pp))
        {
            FatalErrorInFunction
                << "patch " << pp.name() << " is a wedge: axisymmetric meshes"
                << " are not supported"
                << exit(FatalError);
        }
        if (isA<wallPolyPatch>(pp))
        {
            wallFaces.append(faces);
            wallNames_.append(pp.name());
            continue;
        }
        if (isA<cyclicPolyPatch>(pp))
        {
            const cyclicPolyPatch& cyc = refCast<const cyclicPolyPatch>(pp);
            const vectorField& sep = cyc.separation();
            bool uniformShift = cyc.separated() && sep.size();
            for (const vector& s : sep)
            {
                uniformShift =
                    uniformShift && mag(s - sep[0]) <= 1e-6*mag(sep[0]);
            }
            if (uniformShift)
            {
                if (cyc.owner())
                {
                    shifts.append(sep[0]);
                }
                periodicNames_.append(pp.name());
                continue;
            }
        }
        // inlet, outlet, symmetry, rotational or other couples: keep clear
        openFaces.append(faces);
        openNames_.append(pp.name());
    }

    wallFaces_ = faceTree(mesh_, wallFaces);
    openFaces_ = faceTree(mesh_, openFaces);

    // Every combination of -1, 0, +1 times each periodic shift but zero
    DynamicList<vector> images(1, Zero);
    for (const vector& s : shifts)
    {
        const label n = images.size();
        for (label i = 0; i < n; ++i)
        {
            images.append(images[i] + s);
            images.append(images[i] - s);
        }
    }
    imageShifts_ = SubList<vector>(images, images.size() - 1, 1);
}


Foam::scalar Foam::seeding::seedingDomain::volumeInRegion() const
{
    const pointField& points = mesh_.points();
    scalar vol = 0;

    forAll(mesh_.cells(), celli)
    {
        const cell& c = mesh_.cells()[celli];
        const boundBox cellBounds(c.points(mesh_.faces(), points), false);

        if (region_.contains(cellBounds))
        {
            vol += mesh_.cellVolumes()[celli];
        }
        else if (region_.overlaps(cellBounds))
        {
            // Cut cell: tets from cell centre, face centre and face edges
            const point& cc = mesh_.cellCentres()[celli];
            for (const label facei : c)
            {
                const face& f = mesh_.faces()[facei];
                const point& fc = mesh_.faceCentres()[facei];
                forAll(f, pi)
                {
                    const tetPoints tet
                    (
                        cc, fc, points[f[pi]], points[f.nextLabel(pi)]
                    );
                    vol += tetVolumeInBox(tet, region_);
                }
            }
        }
    }
    return vol;
}


bool Foam::seeding::seedingDomain::clearOf
(
    const autoPtr<indexedOctree<treeDataFace>>& tree,
    const point& c,
    const scalar clearance
)
{
    return !tree.valid() || !tree->findNearest(c, sqr(clearance)).hit();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seeding::seedingDomain::seedingDomain
(
    const polyMesh& mesh,
    const dictionary& seedDict,
    const scalar wallGap
)
:
    mesh_(mesh),
    emptyDir_(-1),
    meshBounds_(mesh.points(), false),
    region_(meshBounds_),
    holdLow_(false),
    holdHigh_(false),
    regionVolume_(0),
    wallGap_(wallGap)
{
    if (mesh.nSolutionD() == 1)
    {
        FatalErrorInFunction
            << "1D meshes are not supported" << exit(FatalError);
    }
    if (mesh.nGeometricD() == 2)
    {
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (mesh.geometricD()[d] < 0)
            {
                emptyDir_ = d;
            }
        }
    }

    readRegion(seedDict);
    classifyPatches();

    // A box shorter than the period: a sphere straddling the cyclic patch
    // would put solid outside the region (its image), so hold both sides
    for (const vector& shift : imageShifts_)
    {
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (mag(shift[d]) > SMALL*mag(shift) && (holdLow_[d] || holdHigh_[d]))
            {
                holdLow_[d] = holdHigh_[d] = true;
            }
        }
    }
    regionVolume_ = volumeInRegion();

    if (regionVolume_ <= 0)
    {
        FatalIOErrorInFunction(seedDict)
            << "the seeding region holds no mesh volume"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::seeding::seedingDomain::depth() const
{
    return twoD() ? meshBounds_.span()[emptyDir_] : 1;
}


bool Foam::seeding::seedingDomain::sampleCentre
(
    Random& rnd,
    const scalar r,
    point& c
) const
{
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (label(d) == emptyDir_)
        {
            c[d] = 0.5*(meshBounds_.min()[d] + meshBounds_.max()[d]);
            continue;
        }
        const scalar lo = region_.min()[d] + (holdLow_[d] ? r : 0);
        const scalar hi = region_.max()[d] - (holdHigh_[d] ? r : 0);
        if (lo > hi)
        {
            return false;
        }
        c[d] = lo + (hi - lo)*rnd.sample01<scalar>();
    }
    return true;
}


bool Foam::seeding::seedingDomain::insideMesh(const point& c) const
{
    return mesh_.findCell(c) >= 0;
}


bool Foam::seeding::seedingDomain::clearOfBoundaries
(
    const point& c,
    const scalar r
) const
{
    return clearOf(wallFaces_, c, r*(1 + wallGap_)) && clearOf(openFaces_, c, r);
}


bool Foam::seeding::seedingDomain::nearMesh
(
    const point& c,
    const scalar r
) const
{
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if
        (
            c[d] + r < meshBounds_.min()[d]
         || c[d] - r > meshBounds_.max()[d]
        )
        {
            return false;
        }
    }
    return true;
}


void Foam::seeding::seedingDomain::report(Ostream& os) const
{
    os  << "Mesh: " << (twoD() ? "2D" : "3D") << ", bounds " << meshBounds_;
    if (twoD())
    {
        os  << ", empty direction " << vector::componentNames[emptyDir_]
            << ", slab depth " << depth() << " m, centres on the mid-plane";
    }
    os  << nl
        << "Region: " << region_ << ", volume " << regionVolume_ << " m3";
    if (twoD())
    {
        os  << ", area " << regionArea() << " m2";
    }
    os  << nl
        << "Walls (clearance radius*(1 + wallGap), wallGap " << wallGap_
        << "): " << flatOutput(wallNames_) << nl
        << "Open patches (clearance radius): " << flatOutput(openNames_) << nl
        << "Periodic patches (spheres may straddle them): "
        << flatOutput(periodicNames_) << nl;
}
