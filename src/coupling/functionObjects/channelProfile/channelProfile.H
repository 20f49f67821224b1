/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::channelProfile

Description
    The sand along a channel over time (a space-time picture): every
    writeInterval a line of postProcessing/<name>/<startTime>/<name>.dat
      time
      front    the position along direction below which frontFraction of
               the grains lie (0 with no grains): the sand front of a fed
               channel, robust to a stray grain ahead of it
      N        grains in the mesh
      cv_1 ... cv_nBins   sphere volume of the grains whose centres are in
               each of nBins equal bins along direction, over the bin's
               volume (the mesh volume / nBins: a channel of constant
               cross-section; 2D, the slab convention of seedParticles and
               channelStats)
    and of sandVelocity.dat beside it: time, then the grains' mean velocity
    along direction in each bin (0 in an empty bin). The bins span the
    mesh's extent along direction; the header lists their centres.

Usage
    \verbatim
    channelProfile
    {
        type            channelProfile;
        libs            (slurryCoupling);
        writeControl    timeStep;
        writeInterval   25;
        direction       (1 0 0);    // default (1 0 0), normalised
        nBins           50;         // default 50, [1, 100000]
        frontFraction   0.99;       // default 0.99, (0, 1]
    }
    \endverbatim
    etc/tools/plotChannelFlow.py plots both files (x against t coloured by
    cv and by the sand velocity, the front on top); channelFlowState, its
    sibling, classifies the run (front, packs and clogs, flowing or not).

SourceFiles
    channelProfile.C

\*---------------------------------------------------------------------------*/

#ifndef slurryChannelProfile_H
#define slurryChannelProfile_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "channelBins.H"

namespace Foam
{
namespace functionObjects
{

class channelProfile
:
    public fvMeshFunctionObject,
    public writeFile
{
    //- The bins along direction (direction, nBins, frontFraction)
    slurry::channelBins bins_;

    //- sandVelocity.dat
    autoPtr<OFstream> velocityFile_;

    void writeHeaders();

public:

    TypeName("channelProfile");

    channelProfile(const word& name, const Time& runTime, const dictionary& dict);

    virtual ~channelProfile() = default;

    virtual bool read(const dictionary& dict);
    virtual bool execute() { return true; }
    virtual bool write();
};

} // End namespace functionObjects
} // End namespace Foam

#endif
