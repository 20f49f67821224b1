/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "channelWalls.H"
#include "wallPolyPatch.H"
#include "Pstream.H"
#include "unitConversion.H"

Foam::tmp<Foam::scalarField> Foam::slurry::channelWalls::width(const fvPatch& patch)
{
    const polyBoundaryMesh& bm = patch.boundaryMesh().mesh().boundaryMesh();
    if (!isA<wallPolyPatch>(patch.patch()))
    {
        label nWallPatches = 0;
        for (const polyPatch& pp : bm) if (isA<wallPolyPatch>(pp)) ++nWallPatches;
        FatalErrorInFunction
            << "patch " << patch.name() << " is of type " << patch.patch().type()
            << ", not wall, and the mesh has "
            << (nWallPatches ? "other wall patches" : "no wall patch") << ": the"
            << " coarse-mesh wall law (poiseuilleWall, wallProfile) measures the"
            << " channel width between its walls." << nl
            << "    Give the channel's walls type wall (constant/polyMesh/boundary,"
            << " from system/blockMeshDict); a periodic direction is cyclic"
            << exit(FatalError);
    }

    // Centres and outward unit normals of every wall face of every processor
    DynamicList<point> c;
    DynamicList<vector> n;
    for (const polyPatch& pp : bm)
    {
        if (!isA<wallPolyPatch>(pp)) continue;
        const vectorField nf(pp.faceNormals());
        forAll(pp, i)
        {
            c.append(pp.faceCentres()[i]);
            n.append(nf[i]);
        }
    }
    List<pointField> allC(Pstream::nProcs());
    List<vectorField> allN(Pstream::nProcs());
    allC[Pstream::myProcNo()] = c;
    allN[Pstream::myProcNo()] = n;
    Pstream::gatherList(allC);
    Pstream::scatterList(allC);
    Pstream::gatherList(allN);
    Pstream::scatterList(allN);

    const vectorField nf(patch.nf());
    const vectorField& cf = patch.Cf();
    tmp<scalarField> tW(new scalarField(patch.size(), -1));
    scalarField& W = tW.ref();
    const scalar facing = Foam::cos(degToRad(25.0));
    forAll(cf, facei)
    {
        scalar bestLateral = GREAT;
        forAll(allC, proci)
        {
            forAll(allC[proci], j)
            {
                if ((allN[proci][j] & nf[facei]) > -facing) continue;
                const vector d = allC[proci][j] - cf[facei];
                // Across: against the outward normal, into the fluid
                const scalar across = -(d & nf[facei]);
                if (across <= 0) continue;
                const scalar lateral = mag(d + across*nf[facei]);
                if (lateral < bestLateral*(1 - 1e-9) || (lateral < bestLateral*(1 + 1e-9) && across < W[facei]))
                {
                    bestLateral = lateral;
                    W[facei] = across;
                }
            }
        }
        if (W[facei] <= 0)
        {
            FatalErrorInFunction
                << "face " << facei << " of wall patch " << patch.name() << " at "
                << cf[facei] << " (normal " << nf[facei] << "): no wall face faces it"
                << " across the fluid, so the channel width that the wall law's"
                << " sub-grid Poiseuille profile needs is not defined there." << nl
                << "    The poiseuilleWall condition (and wallProfile in"
                << " couplingProperties) is for channels between two walls;"
                << " use noSlip on this patch" << exit(FatalError);
        }
    }
    return tW;
}


// ************************************************************************* //
