/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Writes the initial particle file read by slurryDemFoam (fixed format):
    an ascii IOdictionary (class dictionary, object particles) with
    \verbatim
        nParticles      N;
        nextId          N;
        id              List<label> N (...);     // 0..N-1
        position        List<vector> N (...);    // centres [m]
        velocity        List<vector> N (...);    // [m/s]
        angularVelocity List<vector> N (...);    // [rad/s]
        radius          List<scalar> N (...);    // [m]
    \endverbatim
    Written to a temporary name and renamed at the end, so a failed run
    never leaves a partial file that looks valid. Numbers carry 17
    significant digits: read back, they are the same doubles.

SourceFiles
    particleFile.C

\*---------------------------------------------------------------------------*/

#ifndef particleFile_H
#define particleFile_H

#include "IOobject.H"
#include "vectorField.H"
#include "scalarField.H"

namespace Foam
{
namespace seeding
{

//- Write the particle file at io.objectPath(); return its path
fileName writeParticleFile
(
    const IOobject& io,
    const vectorField& position,
    const vectorField& velocity,
    const scalarField& radius
);

} // End namespace seeding
} // End namespace Foam

#endif
