/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    OpenFOAM's createMesh.H (its -dry-run and -region included) through
    slurry::readMeshChecked: a mesh file that does not read stops naming
    the file and what to do.

\*---------------------------------------------------------------------------*/

Foam::autoPtr<Foam::fvMesh> checkedMeshPtr;
Foam::slurry::readMeshChecked
(
    runTime,
    [&]()
    {
        #include "createMesh.H"
        (void)mesh;
        checkedMeshPtr.reset(meshPtr.ptr());
    }
);
Foam::fvMesh& mesh = checkedMeshPtr();
