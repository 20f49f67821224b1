/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl: walls and periodicity from the mesh's patches.
    Included by demCloudImpl.C (one translation unit, one instantiation).

\*---------------------------------------------------------------------------*/

template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::addWalls(dem::SystemConfig<Dim>& config) const
{
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const pointField& pts = mesh_.points();
    for (const polyPatch& pp : patches)
    {
        if (!isA<wallPolyPatch>(pp) || pp.empty()) continue;

        if (Dim == 2)
        {
            // Faces on one line become one segment (a contact at a joint of
            // two segments would otherwise be counted twice)
            struct line { vector n; scalar offset, smin, smax, length; };
            DynamicList<line> lines;
            bool merged = true;
            forAll(pp, facei)
            {
                const vector n = pp.faceNormals()[facei];
                const vector t(-n.y(), n.x(), 0);
                const point c = pp.faceCentres()[facei];
                scalar smin = GREAT, smax = -GREAT;
                for (const label pi : pp[facei])
                {
                    smin = min(smin, pts[pi] & t);
                    smax = max(smax, pts[pi] & t);
                }
                label k = -1;
                forAll(lines, j)
                {
                    if (mag(lines[j].n - n) < 1e-8
                     && mag(lines[j].offset - (c & n)) < 1e-9*(smax - smin)) k = j;
                }
                if (k < 0)
                {
                    lines.append({n, c & n, smin, smax, smax - smin});
                }
                else
                {
                    lines[k].smin = min(lines[k].smin, smin);
                    lines[k].smax = max(lines[k].smax, smax);
                    lines[k].length += smax - smin;
                }
            }
            for (const line& l : lines)
            {
                merged = merged && mag(l.smax - l.smin - l.length) < 1e-9*l.length;
            }
            if (merged)
            {
                for (const line& l : lines)
                {
                    const vector t(-l.n.y(), l.n.x(), 0);
                    const point o = l.offset*l.n;
                    config.walls.push_back(dem::Wall<Dim>::segment
                    (
                        toDem(o + l.smin*t), toDem(o + l.smax*t)
                    ));
                }
                continue;
            }
        }

        // A flat patch becomes one plane (3D)
        const vectorField& nf = pp.faceNormals();
        bool flat = true;
        for (const vector& n : nf)
        {
            flat = flat && mag(n - nf[0]) < 1e-8;
        }
        if (flat && Dim == 3)
        {
            config.walls.push_back(dem::Wall<Dim>::plane
            (
                toDem(pp.faceCentres()[0]), toDem(nf[0])
            ));
            continue;
        }
        for (const face& f : pp)
        {
            if (Dim == 2)
            {
                // The face's edge in the plane: its two lowest-z points
                labelList order(f.size());
                scalarField z(f.size());
                forAll(f, i) z[i] = pts[f[i]].z();
                sortedOrder(z, order);
                config.walls.push_back(dem::Wall<Dim>::segment
                (
                    toDem(pts[f[order[0]]]), toDem(pts[f[order[1]]])
                ));
            }
            else
            {
                for (label i = 1; i + 1 < f.size(); ++i)
                {
                    config.walls.push_back(dem::Wall<Dim>::triangle
                    (
                        toDem(pts[f[0]]), toDem(pts[f[i]]), toDem(pts[f[i + 1]])
                    ));
                }
            }
        }
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::addPeriodicity(dem::SystemConfig<Dim>& config) const
{
    const boundBox& bb = mesh_.bounds();
    config.boxLower = toDem(bb.min());
    config.boxUpper = toDem(bb.max());
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (!isA<cyclicPolyPatch>(pp) || pp.empty()) continue;
        const vector n = pp.faceNormals()[0];
        label axis = -1;
        for (int k = 0; k < Dim; ++k)
        {
            if (mag(mag(n[k]) - 1) < 1e-8) axis = k;
        }
        if (axis < 0)
        {
            FatalErrorInFunction
                << "cyclic patch " << pp.name() << " has normal " << n
                << ": the DEM supports periodicity along the coordinate axes"
                << " only" << exit(FatalError);
        }
        config.periodic[axis] = true;
    }
}
