/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    A parallel run on processor meshes decomposed from an older mesh: the
    case's constant/polyMesh was made again (blockMesh) after decomposePar,
    and its cell count is not the processors' total. The run went on, in
    silence, on the old mesh (another length or resolution than
    system/blockMeshDict's). A mesh changed in parallel (refineMesh or
    snappyHexMesh -parallel) is newer than the case's and passes.

\*---------------------------------------------------------------------------*/

if (Pstream::parRun())
{
    const fileName caseOwner(runTime.globalPath()/runTime.constant()/polyMesh::meshSubDir/"owner");
    label caseCells = -1;
    double caseStamp = 0;
    if (Pstream::master() && isFile(caseOwner))
    {
        // The cell count from the header's note ("nPoints:.. nCells:..")
        IFstream is(caseOwner);
        IOobject header("owner", runTime.constant(), runTime);
        if (is.good() && header.readHeader(is))
        {
            const std::string note(header.note());
            const std::string::size_type at = note.find("nCells:");
            if (at != std::string::npos)
            {
                caseCells = std::atol(note.c_str() + at + 7);
            }
        }
        caseStamp = highResLastModified(caseOwner);
    }
    Pstream::scatter(caseCells);
    Pstream::scatter(caseStamp);
    const label procCells = returnReduce(mesh.nCells(), sumOp<label>());
    const fileName procOwner(runTime.path()/mesh.facesInstance()/polyMesh::meshSubDir/"owner");
    const double procStamp = returnReduce(highResLastModified(procOwner), maxOp<double>());
    if (caseCells > 0 && caseCells != procCells && caseStamp > procStamp)
    {
        FatalErrorInFunction
            << "the processor meshes (processor*/" << mesh.facesInstance().c_str() << "/polyMesh, "
            << procCells << " cells in all) are not the case's mesh " << caseOwner.path()
            << " (" << caseCells << " cells, written after them): the mesh was made again"
            << " after decomposePar, and the run would go on the old one." << nl
            << "    Decompose again: decomposePar -force (after a parallel run,"
            << " reconstructPar first to keep its fields); or, if the processor meshes"
            << " are the ones meant, make the case's from them: reconstructParMesh -constant"
            << exit(FatalError);
    }
}
