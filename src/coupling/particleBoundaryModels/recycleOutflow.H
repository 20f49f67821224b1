/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleBoundaryModels::recycleOutflow

Description
    particleBoundaryModel recycle: a particle that leaves through an open
    patch is re-injected at the inlet with its id, radius and velocity, at
    the same transverse position (shifted along the outlet's normal to one
    radius inside the inlet), as soon as no particle overlaps that spot;
    until then it waits (statistics/waiting of the particles file, and the
    waiting* lists for a restart). A constant solid content: the feed
    concentration is the one that leaves.
    \verbatim
        particleBoundaryModel recycle;
        recycleCoeffs
        {
            inletPatch  inlet;      // default inlet
        }
    \endverbatim
    Parallel: the waiting list is replicated on all processors; the lowest
    rank holding a waiting particle's spot checks its own particles and
    ghosts and injects it.

\*---------------------------------------------------------------------------*/

#ifndef slurryRecycleOutflow_H
#define slurryRecycleOutflow_H

#include "particleBoundaryModel.H"
#include "DynamicList.H"

namespace Foam
{
namespace slurry
{
namespace particleBoundaryModels
{

class recycleOutflow
:
    public particleBoundaryModel
{
    //- A particle that left through the outlet, waiting for a free spot
    //  at the inlet
    struct waitingParticle
    {
        label id;
        point position;
        vector velocity;
        scalar radius;
    };

    label inletPatch_;
    DynamicList<waitingParticle> waiting_;
    //- Parallel: this processor's particles that left in this step
    DynamicList<waitingParticle> newlyWaiting_;

public:

    TypeName("recycle");

    recycleOutflow
    (
        const dictionary& coeffs, const dictionary& couplingDict, const fvMesh& mesh
    );

    void leaving(const leavingParticle& p);
    void afterLeaving();
    void inject(cloudAccess& cloud);
    label nWaiting() const { return waiting_.size(); }
    void readState(const dictionary& particlesFile, bool master);
    void writeState(Ostream& os) const;
};

} // End namespace particleBoundaryModels
} // End namespace slurry
} // End namespace Foam

#endif
