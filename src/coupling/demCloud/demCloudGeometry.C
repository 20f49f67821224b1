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
    for (const polyPatch& patch : patches)
    {
        if (!isA<wallPolyPatch>(patch)) continue;
        // The faces of the whole patch, on every processor alike (parallel:
        // gathered in rank order), so that walls near processor
        // boundaries are whole and wall indices agree between processors
        struct wallFaces
        {
            vectorField normals;
            pointField centres;
            List<pointField> points;
            label size() const { return normals.size(); }
            bool empty() const { return normals.empty(); }
            const vectorField& faceNormals() const { return normals; }
            const pointField& faceCentres() const { return centres; }
        } pp;
        {
            const label nProcs = Pstream::nProcs(), me = Pstream::myProcNo();
            List<vectorField> normals(nProcs);
            List<pointField> centres(nProcs);
            List<List<pointField>> points(nProcs);
            normals[me] = patch.faceNormals();
            centres[me] = patch.faceCentres();
            points[me].setSize(patch.size());
            forAll(patch, facei) points[me][facei] = patch[facei].points(mesh_.points());
            if (Pstream::parRun())
            {
                Pstream::gatherList(normals); Pstream::scatterList(normals);
                Pstream::gatherList(centres); Pstream::scatterList(centres);
                Pstream::gatherList(points); Pstream::scatterList(points);
            }
            pp.normals = ListListOps::combine<vectorField>(normals, accessOp<vectorField>());
            pp.centres = ListListOps::combine<pointField>(centres, accessOp<pointField>());
            pp.points = ListListOps::combine<List<pointField>>(points, accessOp<List<pointField>>());
        }
        if (pp.empty()) continue;

        if (Dim == 2)
        {
            // Faces on one line become one segment (a contact at a joint of
            // two segments would otherwise be counted twice)
            struct line { vector n; scalar offset, smin, smax, length; };
            DynamicList<line> lines;
            bool merged = true;
            for (label facei = 0; facei < pp.size(); ++facei)
            {
                const vector n = pp.faceNormals()[facei];
                const vector t(-n.y(), n.x(), 0);
                const point c = pp.faceCentres()[facei];
                scalar smin = GREAT, smax = -GREAT;
                for (const point& pt : pp.points[facei])
                {
                    smin = min(smin, pt & t);
                    smax = max(smax, pt & t);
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
        for (const pointField& f : pp.points)
        {
            if (Dim == 2)
            {
                // The face's edge in the plane: its two lowest-z points
                labelList order(f.size());
                scalarField z(f.size());
                forAll(f, i) z[i] = f[i].z();
                sortedOrder(z, order);
                config.walls.push_back(dem::Wall<Dim>::segment
                (
                    toDem(f[order[0]]), toDem(f[order[1]])
                ));
            }
            else
            {
                for (label i = 1; i + 1 < f.size(); ++i)
                {
                    config.walls.push_back(dem::Wall<Dim>::triangle
                    (
                        toDem(f[0]), toDem(f[i]), toDem(f[i + 1])
                    ));
                }
            }
        }
    }
}


template<int Dim>
void Foam::slurry::demCloudImpl<Dim>::addPeriodicity(dem::SystemConfig<Dim>& config) const
{
    // The whole mesh's bounds (also in parallel); a cyclic patch split by
    // the decomposition has processorCyclic parts: their faces count too
    const boundBox& bb = mesh_.bounds();
    config.boxLower = toDem(bb.min());
    config.boxUpper = toDem(bb.max());
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        const bool cyclicPart = isA<cyclicPolyPatch>(pp) || isA<processorCyclicPolyPatch>(pp);
        if (!cyclicPart || pp.empty()) continue;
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
    if (Pstream::parRun())
    {
        for (int k = 0; k < Dim; ++k)
        {
            bool periodic = config.periodic[k];
            reduce(periodic, orOp<bool>());
            config.periodic[k] = periodic;
        }
    }
}
