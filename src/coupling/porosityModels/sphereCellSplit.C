/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphereCellSplit.H"
#include "cyclicPolyPatch.H"
#include "processorPolyPatch.H"
#include "mathematicalConstants.H"

#include <array>
#include <cmath>

namespace
{

using Foam::scalar;
constexpr int nGauss = 16;

//- Gauss-Legendre nodes and weights on [0, 1] (Newton on P_n)
struct GaussRule
{
    std::array<scalar, nGauss> x, w;

    GaussRule()
    {
        const scalar pi = Foam::constant::mathematical::pi;
        for (int i = 0; i < nGauss; ++i)
        {
            scalar z = std::cos(pi*(i + 0.75)/(nGauss + 0.5));
            scalar dp = 0;
            for (int it = 0; it < 100; ++it)
            {
                scalar p0 = 1, p1 = z;
                for (int k = 2; k <= nGauss; ++k)
                {
                    const scalar pk = ((2*k - 1)*z*p1 - (k - 1)*p0)/k;
                    p0 = p1;
                    p1 = pk;
                }
                dp = nGauss*(z*p1 - p0)/(z*z - 1);
                const scalar dz = p1/dp;
                z -= dz;
                if (std::abs(dz) < 1e-16) break;
            }
            x[i] = 0.5*(1 - z);
            w[i] = 1/((1 - z*z)*dp*dp);   // 2/((1-z^2) P'^2), halved for [0, 1]
        }
    }
};

const GaussRule& gauss()
{
    static const GaussRule rule;
    return rule;
}

//- Area of the part t > T of a disc of radius rho
scalar segmentArea(scalar rho, scalar T)
{
    if (rho <= 0 || T >= rho) return 0;
    if (T <= -rho) return Foam::constant::mathematical::pi*rho*rho;
    return rho*rho*std::acos(T/rho) - T*std::sqrt(rho*rho - T*T);
}

} // End anonymous namespace


Foam::scalar Foam::slurry::sphereCellSplit::capVolume(scalar r, scalar d)
{
    const scalar h = r - min(max(d, scalar(0)), r);
    return constant::mathematical::pi*h*h*(3*r - h)/3;
}


Foam::scalar Foam::slurry::sphereCellSplit::wedgeVolume
(
    scalar r, const vector& n1, scalar a, const vector& n2, scalar b
)
{
    // Slices s = n1.y in (a, r) are discs of radius sqrt(r^2 - s^2); in
    // each, n2.y > b is the half-plane t > (b - s cos)/sin along the part
    // of n2 normal to n1
    const scalar c = n1 & n2;
    const scalar s2 = mag(n2 - c*n1);
    if (a >= r) return 0;
    const GaussRule& g = gauss();
    scalar sum = 0;
    if (mag(c) < 1e-12 && b >= 0)
    {
        // Perpendicular planes: the slices end where sqrt(r^2 - s^2) = b;
        // s = sMax - L u^2 removes the (sMax - s)^(3/2) end behaviour
        const scalar sMax = std::sqrt(max(r*r - b*b, scalar(0)));
        if (a >= sMax) return 0;
        const scalar L = sMax - a;
        for (int i = 0; i < nGauss; ++i)
        {
            const scalar u = g.x[i];
            const scalar s = sMax - L*u*u;
            sum += g.w[i]*2*L*u*segmentArea(std::sqrt(max(r*r - s*s, scalar(0))), b);
        }
        return sum;
    }
    // General angle: composite rule over (a, r), the integrand continuous
    const int panels = 8;
    const scalar h = (r - a)/panels;
    for (int p = 0; p < panels; ++p)
    {
        for (int i = 0; i < nGauss; ++i)
        {
            const scalar s = a + h*(p + g.x[i]);
            sum += g.w[i]*h*segmentArea
            (
                std::sqrt(max(r*r - s*s, scalar(0))), (b - s*c)/s2
            );
        }
    }
    return sum;
}


Foam::scalar Foam::slurry::sphereCellSplit::cornerVolume
(
    scalar r, scalar a, scalar b, scalar c
)
{
    // Slices s in (a, sMax) of the part t > b, w > c of a disc of radius
    // rho = sqrt(r^2 - s^2): the quarter-plane area in closed form
    a = max(a, scalar(0));
    b = max(b, scalar(0));
    c = max(c, scalar(0));
    const scalar sMax2 = r*r - b*b - c*c;
    if (sMax2 <= a*a) return 0;
    const scalar sMax = std::sqrt(sMax2);
    const scalar L = sMax - a;
    const GaussRule& g = gauss();
    scalar sum = 0;
    for (int i = 0; i < nGauss; ++i)
    {
        const scalar u = g.x[i];
        const scalar s = sMax - L*u*u;
        const scalar rho2 = max(r*r - s*s, scalar(0));
        const scalar t1 = std::sqrt(max(rho2 - c*c, scalar(0)));
        if (t1 <= b) continue;
        const scalar rho = std::sqrt(rho2);
        auto F = [&](scalar t)
        {
            return 0.5*(t*std::sqrt(max(rho2 - t*t, scalar(0)))
                 + rho2*std::asin(min(t/rho, scalar(1)))) - c*t;
        };
        sum += g.w[i]*2*L*u*(F(t1) - F(b));
    }
    return sum;
}


Foam::slurry::sphereCellSplit::sphereCellSplit(const fvMesh& mesh)
:
    mesh_(mesh),
    emptyDir_(mesh.nSolutionD() == 2 ? label(findMin(mesh.geometricD())) : -1),
    unitNormal_(mesh.faceAreas()/mag(mesh.faceAreas())),
    thickness_(mesh.nCells(), GREAT)
{
    const vectorField& C = mesh_.cellCentres();
    const vectorField& Cf = mesh_.faceCentres();
    forAll(thickness_, celli)
    {
        for (const label f : mesh_.cells()[celli])
        {
            const vector n(outwardNormal(f, celli));
            if (emptyDir_ >= 0 && mag(n[emptyDir_]) > 0.5) continue;
            thickness_[celli] = min(thickness_[celli], 2*mag((Cf[f] - C[celli]) & n));
        }
    }
}


Foam::vector Foam::slurry::sphereCellSplit::outwardNormal
(
    label facei, label celli
) const
{
    // -(S/|S|) is (-S)/|S| exactly: the same value as computed per call
    const vector& n = unitNormal_[facei];
    return mesh_.faceOwner()[facei] == celli ? n : -n;
}


Foam::label Foam::slurry::sphereCellSplit::across
(
    label facei, label celli, bool remote
) const
{
    if (mesh_.isInternalFace(facei))
    {
        const label own = mesh_.faceOwner()[facei];
        return own == celli ? mesh_.faceNeighbour()[facei] : own;
    }
    const polyPatch& pp = mesh_.boundaryMesh()[mesh_.boundaryMesh().whichPatch(facei)];
    if (isA<cyclicPolyPatch>(pp))
    {
        const cyclicPolyPatch& cpp = refCast<const cyclicPolyPatch>(pp);
        return cpp.neighbPatch().faceCells()[facei - pp.start()];
    }
    if (remote && isA<processorPolyPatch>(pp)) return remoteCode(facei);
    return -1;
}


Foam::label Foam::slurry::sphereCellSplit::acrossCoplanar
(
    label n, label g, label c, bool& found, bool remote
) const
{
    const vector ng(outwardNormal(g, c));
    const point& xg = mesh_.faceCentres()[g];
    const scalar tol = 1e-6*min(thickness_[n], thickness_[c]);
    for (const label h : mesh_.cells()[n])
    {
        const vector nh(outwardNormal(h, n));
        if ((nh & ng) < 1 - 1e-6) continue;
        if (mag((mesh_.faceCentres()[h] - xg) & ng) > tol) continue;
        found = true;
        return across(h, n, remote);
    }
    found = false;
    return -1;
}


bool Foam::slurry::sphereCellSplit::split
(
    const point& x, scalar r, label c, scalarField& volume, scalarField* remote
) const
{
    // Volume to a cell here, or across a processor face (parallel)
    auto add = [&](label cell, scalar v)
    {
        if (cell >= 0) volume[cell] += v;
        else (*remote)[-2 - cell] += v;
    };
    struct crossed { label face; vector n; scalar d; label dest; };
    FixedList<crossed, 6> cut;
    label nCut = 0;
    const vectorField& Cf = mesh_.faceCentres();
    for (const label f : mesh_.cells()[c])
    {
        const vector n(outwardNormal(f, c));
        if (emptyDir_ >= 0 && mag(n[emptyDir_]) > 0.5) continue;
        const scalar d = (Cf[f] - x) & n;
        if (d >= r) continue;
        // Centre beyond a face of its own cell (non-convex cell) or more
        // crossed faces than a hexahedron has: not this method's mesh
        if (d < -1e-9*r || nCut == cut.size()) return false;
        const label dest = across(f, c, remote != nullptr);
        // The cap must lie in the cell across the face
        if (dest >= 0 && thickness_[dest] < r - d) return false;
        if (dest < -1 && thickness_[c] < r - d) return false;
        cut[nCut++] = crossed{f, n, max(d, scalar(0)), dest};
    }

    const scalar V = 4.0/3.0*constant::mathematical::pi*r*r*r;
    if (nCut == 0)
    {
        volume[c] += V;
        return true;
    }

    // Parts beyond two faces; none may be beyond three
    FixedList<FixedList<scalar, 6>, 6> wedge;
    for (label i = 0; i < nCut; ++i)
    {
        for (label j = i + 1; j < nCut; ++j)
        {
            const scalar cosij = cut[i].n & cut[j].n;
            if (cosij > 1 - 1e-6) return false;     // one plane, two faces
            wedge[i][j] = cosij < -1 + 1e-6
              ? 0                                    // opposite faces
              : wedgeVolume(r, cut[i].n, cut[i].d, cut[j].n, cut[j].d);
        }
    }
    // Where each part goes; beyond a wall or open boundary it stays in the
    // domain, with the cell on this side of the other face at an edge
    FixedList<label, 6> dest;
    for (label i = 0; i < nCut; ++i) dest[i] = cut[i].dest != -1 ? cut[i].dest : c;
    FixedList<FixedList<label, 6>, 6> diagonal;
    for (label i = 0; i < nCut; ++i)
    {
        for (label j = i + 1; j < nCut; ++j)
        {
            if (wedge[i][j] <= 0) continue;
            const bool remoteI = cut[i].dest < -1, remoteJ = cut[j].dest < -1;
            if (remoteI && remoteJ) return false;
            if (remoteI || remoteJ)
            {
                // One face is a processor face: the diagonal cell is across
                // the local neighbour's face coplanar with it (its cells
                // beyond are not known here)
                const label k = remoteI ? j : i, other = remoteI ? i : j;
                if (cut[k].dest == -1)
                {
                    // a wall beyond face k: the part goes across the other
                    diagonal[i][j] = cut[other].dest;
                    continue;
                }
                bool found = false;
                const label dk = acrossCoplanar(cut[k].dest, cut[other].face, c, found, true);
                if (!found) return false;
                diagonal[i][j] = dk != -1 ? dk : cut[k].dest;
            }
            else if (cut[i].dest >= 0 && cut[j].dest >= 0)
            {
                bool foundI = false, foundJ = false;
                const bool rem = remote != nullptr;
                const label di = acrossCoplanar(cut[i].dest, cut[j].face, c, foundI, rem);
                const label dj = acrossCoplanar(cut[j].dest, cut[i].face, c, foundJ, rem);
                if (!foundI || !foundJ) return false;
                // A wall beyond the neighbour keeps the part in it (-1); a
                // diagonal cell across a processor face (< -1) is reached
                // through two different faces: the same cell
                const label ci = di != -1 ? di : cut[i].dest;
                const label cj = dj != -1 ? dj : cut[j].dest;
                if (di >= 0 && dj >= 0 && di != dj) return false;
                if ((di >= 0 && dj < -1) || (di < -1 && dj >= 0)) return false;
                diagonal[i][j] = di != -1 ? di : (dj != -1 ? dj : min(ci, cj));
            }
            else
            {
                diagonal[i][j] = cut[i].dest >= 0 ? cut[i].dest : dest[j];
            }
        }
    }

    // Parts beyond three faces (a corner of a 3D cell): perpendicular
    // faces only, in the cell across the third face from the diagonal
    struct corner { label i, j, k; scalar volume; label cell; };
    FixedList<corner, 8> corners;
    label nCorners = 0;
    for (label i = 0; i < nCut; ++i)
    for (label j = i + 1; j < nCut; ++j)
    for (label k = j + 1; k < nCut; ++k)
    {
        if (wedge[i][j] <= 0 || wedge[i][k] <= 0 || wedge[j][k] <= 0) continue;
        if (sqr(cut[i].d) + sqr(cut[j].d) + sqr(cut[k].d) >= r*r) continue;
        const scalar tol = 1e-9;
        if
        (
            mag(cut[i].n & cut[j].n) > tol || mag(cut[i].n & cut[k].n) > tol
         || mag(cut[j].n & cut[k].n) > tol || nCorners == corners.size()
        )
        {
            return false;
        }
        // The corner cell: across the third face from the diagonal cell of
        // the other two. A diagonal cell across a processor face (< -1) has
        // no faces here: from it only a wall beyond the third face (the
        // part stays in it) is known, so take the first pair whose
        // diagonal cell is local or has a wall as the third face
        const FixedList<label, 3> ijk({i, j, k});
        label cell = -1;
        for (label third = 2; third >= 0 && cell == -1; --third)
        {
            const label p = ijk[third == 0 ? 1 : 0], q = ijk[third == 2 ? 1 : 2];
            const label m = ijk[third], d = diagonal[p][q];
            if (cut[m].dest == -1) { cell = d; continue; }
            if (d < 0) continue;
            bool found = false;
            const label t = acrossCoplanar(d, cut[m].face, c, found, remote != nullptr);
            if (!found) return false;
            cell = t != -1 ? t : d;
        }
        if (cell == -1) return false;
        corners[nCorners++] =
            corner{i, j, k, cornerVolume(r, cut[i].d, cut[j].d, cut[k].d), cell};
    }

    // Inclusion-exclusion over the parts beyond one, two and three faces
    scalar inside = V;
    for (label i = 0; i < nCut; ++i)
    {
        const scalar cap = capVolume(r, cut[i].d);
        inside -= cap;
        add(dest[i], cap);
    }
    for (label i = 0; i < nCut; ++i)
    {
        for (label j = i + 1; j < nCut; ++j)
        {
            if (wedge[i][j] <= 0) continue;
            inside += wedge[i][j];
            add(dest[i], -wedge[i][j]);
            add(dest[j], -wedge[i][j]);
            add(diagonal[i][j], wedge[i][j]);
        }
    }
    for (label q = 0; q < nCorners; ++q)
    {
        const corner& t = corners[q];
        inside -= t.volume;
        // (any of these may be across a processor face: add, not volume[])
        add(dest[t.i], t.volume);
        add(dest[t.j], t.volume);
        add(dest[t.k], t.volume);
        add(diagonal[t.i][t.j], -t.volume);
        add(diagonal[t.i][t.k], -t.volume);
        add(diagonal[t.j][t.k], -t.volume);
        add(t.cell, t.volume);
    }
    volume[c] += inside;
    return true;
}


// ************************************************************************* //
