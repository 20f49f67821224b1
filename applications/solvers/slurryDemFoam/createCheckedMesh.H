/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    OpenFOAM's createMesh.H with a mesh file that does not read (a broken
    points, faces, owner, neighbour or boundary file, in the case or in a
    processor directory) stopped with the file, OpenFOAM's words and what
    to do: OpenFOAM's own stop names the token only.

\*---------------------------------------------------------------------------*/

Foam::autoPtr<Foam::fvMesh> checkedMeshPtr;
{
    const bool threwIO = FatalIOError.throwExceptions();
    const bool threw = FatalError.throwExceptions();
    Foam::string problem;
    try
    {
        #include "createMesh.H"
        checkedMeshPtr.reset(meshPtr.ptr());
    }
    catch (const Foam::IOerror& e)
    {
        problem = e.message() + " (file " + e.ioFileName() + ", line "
                + Foam::name(e.ioStartLineNumber()) + ")";
    }
    catch (const Foam::error& e)
    {
        problem = e.message();
    }
    FatalIOError.throwExceptions(threwIO);
    FatalError.throwExceptions(threw);
    if (!checkedMeshPtr.valid())
    {
        FatalErrorInFunction
            << "the mesh of " << runTime.path()/runTime.constant()/polyMesh::meshSubDir
            << " does not read: " << problem.c_str() << nl
            << "    Make it again: blockMesh (the case's), then, for a parallel run,"
            << " decomposePar -force (the processors')" << exit(FatalError);
    }
}
Foam::fvMesh& mesh = checkedMeshPtr();
