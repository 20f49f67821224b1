/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    Test-porositySplit

Description
    Verifies a porosity model's split of a sphere over the cells of the
    2D slab mesh in this folder (4 x 2 cells of 2 mm, walls at y = 0 and
    4 mm, cyclic in x), for a grain of radius 0.3 mm in the mid-plane, or
    on its 3D variant (blockMeshDict3D: 3 mm deep in 2 cells, cyclic in z
    too), through cell edges and a 3D cell corner:
      - against an independent integration of the sphere's thickness
        2 sqrt(r^2 - x^2 - y^2) over each cell's box (midpoint rule,
        N x N points per cell, periodic images across the cyclic seam), at points
        along a path through a cell corner and at the seam;
      - conservation: the split sums to the sphere volume;
      - continuity along paths through a corner and along a wall: no cell
        changes by more than 2 pi r^2 |dx| between positions dx apart
        (pi r^2 is the largest rate of change of a cap's volume).
    Prints the figures; exits non-zero if a tolerance fails.

    Test-porositySplit -case <case> [-model divided] [-steps 4000]
        [-tolerance 5e-6]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "meshSearch.H"
#include "porosityModel.H"
#include "mathematicalConstants.H"

using namespace Foam;

namespace
{

const scalar r = 0.3e-3;
const scalar zMid = 0.3e-3;
const scalar Lx = 8e-3;
//- The 3D mesh's depth (cyclic front and back), 0 for the 2D slab
scalar depth3D(const fvMesh& mesh)
{
    return mesh.nSolutionD() == 3 ? mesh.bounds().span().z() : 0;
}

//- Volume of the sphere centred at x in each cell's box (and its periodic
//  images, +-Lx and, in 3D, +-Lz): the midpoint rule on N x N points in
//  (x, y) over the part of the box within the sphere's bounding square,
//  so no integration cell straddles a mesh face, of the sphere's chord
//  along z (within the box in 3D; the 2D slab holds the whole sphere).
//  What lies beyond walls is not counted.
scalarField referenceSplit
(
    const fvMesh& mesh, const List<boundBox>& boxes, const point& x,
    label N, scalar Lz
)
{
    const bool threeD = mesh.nSolutionD() == 3;
    scalarField vol(mesh.nCells(), Zero);
    const scalar cx = x.x(), cy = x.y(), cz = x.z();
    const List<scalar> zShifts
    (
        threeD ? List<scalar>({-Lz, scalar(0), Lz}) : List<scalar>(1, Zero)
    );
    forAll(boxes, c)
    {
        for (const scalar sx : {-Lx, scalar(0), Lx})
        for (const scalar sz : zShifts)
        {
            const scalar x0 = max(boxes[c].min().x() + sx, cx - r);
            const scalar x1 = min(boxes[c].max().x() + sx, cx + r);
            const scalar y0 = max(boxes[c].min().y(), cy - r);
            const scalar y1 = min(boxes[c].max().y(), cy + r);
            const scalar z0 = boxes[c].min().z() + sz, z1 = boxes[c].max().z() + sz;
            if (x1 <= x0 || y1 <= y0) continue;
            if (threeD && (z1 <= cz - r || z0 >= cz + r)) continue;
            const scalar hx = (x1 - x0)/N, hy = (y1 - y0)/N;
            for (label i = 0; i < N; ++i)
            {
                const scalar dx = x0 + (i + 0.5)*hx - cx;
                for (label j = 0; j < N; ++j)
                {
                    const scalar dy = y0 + (j + 0.5)*hy - cy;
                    const scalar q = r*r - dx*dx - dy*dy;
                    if (q <= 0) continue;
                    const scalar h = std::sqrt(q);
                    const scalar len = threeD
                      ? max(scalar(0), min(cz + h, z1) - max(cz - h, z0))
                      : 2*h;
                    vol[c] += len*hx*hy;
                }
            }
        }
    }
    return vol;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Verify a porosity model's split of a sphere over cells");
    argList::addOption("model", "word", "porosity model (default divided)");
    argList::addOption("steps", "label", "positions along each path (default 4000)");
    argList::addOption("tolerance", "scalar",
        "largest error of a cell's share against the integration, as a"
        " fraction of the sphere volume (default 5e-6)");
    argList::addOption("points", "label", "integration points per axis (default 1600)");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const word model(args.getOrDefault<word>("model", "divided"));
    const label nSteps = args.getOrDefault<label>("steps", 4000);
    const scalar tol = args.getOrDefault<scalar>("tolerance", 5e-6);
    const label N = args.getOrDefault<label>("points", 1600);

    dictionary dict;
    dict.add("porosityModel", model);
    autoPtr<slurry::porosityModel> pm(slurry::porosityModel::New(dict, mesh));
    meshSearch search(mesh);

    List<boundBox> boxes(mesh.nCells());
    forAll(boxes, c)
    {
        boxes[c] = boundBox(mesh.points(), mesh.cellPoints()[c], false);
    }

    const scalar V = 4.0/3.0*constant::mathematical::pi*r*r*r;
    const scalar Lz = depth3D(mesh);
    const bool threeD = Lz > 0;
    bool ok = true;

    auto splitAt = [&](const point& x, label seed)
    {
        const label c = search.findCell(x, seed, false);
        if (c < 0)
        {
            FatalErrorInFunction << "point " << x << " not in the mesh" << exit(FatalError);
        }
        scalarField vol(mesh.nCells(), Zero);
        pm->solidVolume
        (
            List<point>(1, x), scalarList(1, r), labelList(1, c), search, vol
        );
        return vol;
    };

    // Against the integration: along the corner path and at the seam
    {
        // 2D: through the edge at (4, 2) mm; 3D (cells 2 x 2 x 1.5 mm):
        // through the corner at (4, 2, 1.5) mm and across both seams
        List<point> at;
        for (label k = 0; k <= 8; ++k)
        {
            const scalar s = k/8.0;
            at.append(point
            (
                (3.6 + 0.8*s)*1e-3, (1.6 + 0.8*s)*1e-3,
                threeD ? (1.1 + 0.8*s)*1e-3 : zMid
            ));
        }
        at.append(point(0.1e-3, 1.0e-3, threeD ? 0.75e-3 : zMid));   // x seam
        at.append(point(7.95e-3, 2.1e-3, threeD ? 0.1e-3 : zMid));   // seams and face
        scalar worst = 0;
        for (const point& x : at)
        {
            const scalarField vol(splitAt(x, -1));
            const scalarField ref(referenceSplit(mesh, boxes, x, N, Lz));
            const scalar err = max(mag(vol - ref))/V;
            worst = max(worst, err);
            Info<< "split at " << x << ": largest difference from the integration "
                << err << " of the sphere volume" << nl;
        }
        Info<< "exactness (" << model << "): largest difference " << worst
            << " of the sphere volume over " << at.size() << " positions"
            << " (tolerance " << tol << ", integration " << N << "^2 points)" << nl;
        if (worst > tol)
        {
            Info<< "FAILED: split differs from the integration" << nl;
            ok = false;
        }
    }

    // Conservation and continuity along two paths
    const scalar pi = constant::mathematical::pi;
    const scalar z0 = threeD ? 0.7e-3 : zMid, z1 = threeD ? 2.3e-3 : zMid;
    const scalar zs0 = threeD ? 2.8e-3 : zMid, zs1 = threeD ? 3.2e-3 : zMid;
    const List<Pair<point>> paths
    ({
        Pair<point>(point(3.0e-3, 1.2e-3, z0), point(5.0e-3, 2.8e-3, z1)),
        Pair<point>(point(3.0e-3, 0.2e-3, z0), point(5.0e-3, 0.2e-3, z1)),
        Pair<point>(point(7.0e-3, 1.9e-3, zs0), point(9.0e-3, 2.3e-3, zs1))
    });
    const List<word> names({"through a corner", "along a wall", "across the seam"});
    forAll(paths, p)
    {
        const vector step = (paths[p].second() - paths[p].first())/nSteps;
        scalarField prev;
        scalar worstSum = 0, worstRate = 0;
        label seed = -1;
        for (label k = 0; k <= nSteps; ++k)
        {
            point x = paths[p].first() + k*step;
            x.x() -= Lx*std::floor(x.x()/Lx);
            if (threeD) x.z() -= Lz*std::floor(x.z()/Lz);
            seed = search.findCell(x, seed, false);
            const scalarField vol(splitAt(x, seed));
            worstSum = max(worstSum, mag(sum(vol) - V)/V);
            if (k > 0)
            {
                worstRate = max(worstRate, max(mag(vol - prev))/(pi*r*r*mag(step)));
            }
            prev = vol;
        }
        Info<< "path " << names[p] << " (" << model << ", " << nSteps << " steps of "
            << mag(step) << " m): volume error " << worstSum
            << " (tolerance 1e-12), largest change of a cell "
            << worstRate << " pi r^2 |dx| (tolerance 2)" << nl;
        if (worstSum > 1e-12 || worstRate > 2)
        {
            Info<< "FAILED: split not conservative or not continuous" << nl;
            ok = false;
        }
    }

    Info<< (ok ? "PASSED" : "FAILED") << endl;
    return ok ? 0 : 1;
}


// ************************************************************************* //
