/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    Foam::slurry::readMeshChecked

Description
    Runs read() (which constructs the case's mesh) with OpenFOAM's read
    errors caught: a mesh file that does not read (a broken points, faces,
    owner, neighbour or boundary file, in the case or in a processor
    directory) stops naming the mesh directory, OpenFOAM's words, the file
    and line, and what to do. OpenFOAM's own stop names the token only.
    Used by slurryDemFoam (createCheckedMesh.H) and seedParticles.

\*---------------------------------------------------------------------------*/

#ifndef slurryCheckedMesh_H
#define slurryCheckedMesh_H

#include "Time.H"
#include "polyMesh.H"
#include "error.H"

namespace Foam
{
namespace slurry
{

template<class Read>
void readMeshChecked(const Time& runTime, Read&& read)
{
    const bool threwIO = FatalIOError.throwExceptions();
    const bool threw = FatalError.throwExceptions();
    string problem;
    bool failed = false;
    try
    {
        read();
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
