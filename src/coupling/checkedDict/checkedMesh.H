/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    Foam::slurry::readMeshChecked

Description
    Runs read() (which constructs the case's mesh) with OpenFOAM's read
    errors caught, after meshFilesProblem: a mesh file that does not read
    or does not fit the others (a broken points, faces, owner, neighbour or
    boundary file, in the case or in a processor directory) stops naming
    the mesh directory, what is wrong, the file and line, and what to do.
    OpenFOAM's own stop names the token only, and a label out of range
    crashes it.
    Used by slurryDemFoam (createCheckedMesh.H) and seedParticles.

\*---------------------------------------------------------------------------*/

#ifndef slurryCheckedMesh_H
#define slurryCheckedMesh_H

#include "Time.H"
#include "polyMesh.H"
#include "error.H"
#include "faceIOList.H"
#include "labelIOList.H"
#include "pointIOField.H"
#include "polyBoundaryMeshEntries.H"

namespace Foam
{
namespace slurry
{

//- The mesh files read as lists and checked for what OpenFOAM's mesh
//  construction takes on trust and crashes on (a segmentation fault or a
//  division by zero in the geometry): a file missing, owner and faces of
//  different lengths, a point or cell label out of range, a cell with
//  fewer than four faces, patches that do not follow the internal faces
//  (a neighbour file lost or emptied reads as a mesh without internal
//  faces). Returns what is wrong, or an empty string.
inline string meshFilesProblem(const Time& runTime)
{
    const word instance(runTime.findInstance(polyMesh::meshSubDir, "faces", IOobject::READ_IF_PRESENT));
    const fileName dir(runTime.path()/instance/polyMesh::meshSubDir);
    for (const word file : {"points", "faces", "owner", "neighbour", "boundary"})
    {
        if (!isFile(dir/file) && !isFile(dir/file + ".gz")) return "no file " + dir/file;
    }
    auto io = [&](const word& name)
    {
        return IOobject(name, instance, polyMesh::meshSubDir, runTime, IOobject::MUST_READ,
                        IOobject::NO_WRITE, false);
    };
    const pointIOField points(io("points"));
    const faceCompactIOList faces(io("faces"));
    const labelIOList owner(io("owner"));
    const labelIOList neighbour(io("neighbour"));
    const polyBoundaryMeshEntries patches(io("boundary"));
    const label nPoints = points.size(), nFaces = faces.size();
    if (owner.size() != nFaces)
    {
        return "owner lists " + name(owner.size()) + " faces, faces " + name(nFaces);
    }
    if (neighbour.size() > nFaces)
    {
        return "neighbour lists " + name(neighbour.size()) + " faces, more than the " + name(nFaces)
             + " of faces";
    }
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        if (f.size() < 3) return "face " + name(facei) + " has " + name(f.size()) + " points";
        for (const label p : f)
        {
            if (p < 0 || p >= nPoints)
            {
                return "face " + name(facei) + " has point " + name(p) + ", valid 0 to "
                     + name(nPoints - 1) + " (points holds " + name(nPoints) + ")";
            }
        }
    }
    label nCells = 0;
    for (const labelList* cells : {&owner, &neighbour})
    {
        forAll(*cells, facei)
        {
            const label c = (*cells)[facei];
            if (c < 0) return "face " + name(facei) + " has cell " + name(c) + ", valid >= 0";
            nCells = max(nCells, c + 1);
        }
    }
    labelList facesOf(nCells, 0);
    for (const labelList* cells : {&owner, &neighbour})
    {
        for (const label c : *cells) ++facesOf[c];
    }
    forAll(facesOf, c)
    {
        if (facesOf[c] < 4)
        {
            return "cell " + name(c) + " has " + name(facesOf[c]) + " faces (at least 4; the"
                 + " largest cell label in owner and neighbour is " + name(nCells - 1) + ")";
        }
    }
    label next = neighbour.size();
    forAll(patches, patchi)
    {
        const dictionary& d = patches[patchi].dict();
        const label start = d.get<label>("startFace"), size = d.get<label>("nFaces");
        if (start != next || size < 0)
        {
            return "patch " + patches[patchi].keyword() + " starts at face " + name(start)
                 + " with " + name(size) + " faces; after the " + name(neighbour.size())
                 + " internal faces of neighbour and the patches before it, face " + name(next);
        }
        next += size;
    }
    if (next != nFaces)
    {
        return "the internal faces (" + name(neighbour.size()) + ") and the patches' faces end at"
             + " face " + name(next) + ", faces holds " + name(nFaces);
    }
    return string();
}


template<class Read>
void readMeshChecked(const Time& runTime, Read&& read)
{
    const bool threwIO = FatalIOError.throwExceptions();
    const bool threw = FatalError.throwExceptions();
    string problem;
    bool failed = false;
    try
    {
        problem = meshFilesProblem(runTime);
        failed = !problem.empty();
        if (!failed) read();
    }
    catch (const IOerror& e)
    {
        failed = true;
        problem = e.message() + " (in " + e.ioFileName() + ", line "
                + name(e.ioStartLineNumber()) + ")";
    }
    catch (const error& e)
    {
        failed = true;
        problem = e.message();
    }
    FatalIOError.throwExceptions(threwIO);
    FatalError.throwExceptions(threw);
    if (failed)
    {
        FatalErrorInFunction
            << "the mesh of " << runTime.path()/runTime.constant()/polyMesh::meshSubDir
            << " does not read: " << problem.c_str() << nl
            << "    Make it again: blockMesh (the case's), then, for a parallel run,"
            << " decomposePar -force (the processors')" << exit(FatalError);
    }
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
