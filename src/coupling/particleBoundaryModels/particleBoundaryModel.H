/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleBoundaryModel

Description
    What happens to particles at the open patches of the mesh (inlet and
    outlet), selected in constant/couplingProperties:
    \verbatim
        particleBoundaryModel   feed;       // remove | recycle | feed
        feedCoeffs { ... }                  // <type>Coeffs, optional
    \endverbatim
    Every model removes a particle that left the mesh through an open patch
    (a particle crossing a wall stops the run, in demCloud); the models
    differ in what they do with it and in what they bring in:
      - remove:  nothing more (removeOutflow.H);
      - recycle: re-injected at the inlet at the same transverse position
                 once the spot is free (recycleOutflow.H);
      - feed:    grains enter through the inlet at a set concentration of
                 the incoming slurry (inletFeed.H).
    The old keyword recycleOutflow true|false (with inletPatch at the top
    level) still selects recycle|remove.

    The model sees the cloud through cloudAccess (demCloudImpl implements
    it for 2D and 3D DEMs), so it needs no DEM header. Parallel runs: every
    processor calls the model's functions in step; a model keeps its
    state replicated where it decides together (see each model).

SourceFiles
    particleBoundaryModel.C

\*---------------------------------------------------------------------------*/

#ifndef slurryParticleBoundaryModel_H
#define slurryParticleBoundaryModel_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace slurry
{

class particleBoundaryModel
{
public:

    //- The cloud as a model sees it (this processor's particles; ghosts
    //  are the copies of other processors' particles near its boundaries)
    class cloudAccess
    {
    public:

        virtual ~cloudAccess() = default;

        //- 2D: the slab's mid-plane z of the particle centres (3D: unused)
        virtual scalar zMid() const = 0;
        //- 2 or 3
        virtual label dimension() const = 0;
        //- The cell of this processor holding x, or -1
        virtual label locate(const point& x) const = 0;
        //- Whether a sphere at x of radius r overlaps a particle of this
        //  processor (and, withGhosts, a ghost)
        virtual bool overlapsParticle(const point& x, scalar r, bool withGhosts) const = 0;
        //- Distance from x to the nearest wall [m] (GREAT if none)
        virtual scalar wallDistance(const point& x) const = 0;
        //- Add a particle of this processor (the id from newId, or the id
        //  of a particle that left)
        virtual void addParticle(label id, const point& x, const vector& v, scalar r) = 0;
        //- A fresh particle id (parallel: called on every processor alike,
        //  all get the same)
        virtual label newId() = 0;
        //- Parallel run with an exchange between processors
        virtual bool parallel() const = 0;
        //- Particle density [kg/m3]
        virtual scalar particleDensity() const = 0;
        //- The fluid of cell celli (of this processor) gives this impulse
        //  [N s] to the particles in the current fluid step: mapped with
        //  the step's drag, so the mixture's momentum is kept (a grain
        //  placed with its momentum taken from the water)
        virtual void takeFromFluid(label celli, const vector& impulse) = 0;
    };

    //- A particle that left through an open patch
    struct leavingParticle
    {
        label id;
        point position;
        vector velocity;
        scalar radius;
        //- The open patch it left through
        label patch;
    };

protected:

    const fvMesh& mesh_;
    //- The <type>Coeffs sub-dictionary (empty if not given)
    dictionary coeffs_;
    //- Particles brought into the mesh by the model (this processor's)
    label nInjected_;

    //- The patch named by keyword key of dict (default deflt), checked: an
    //  open patch; a coupled (cyclic) one only if coupledAllowed
    label findPatch
        (
            const dictionary& dict, const word& key, const word& deflt, const bool coupledAllowed
        ) const;

    //- Patch patchi (keyword key of dict) is where the fluid enters: no
    //  other open patch has a higher total pressure or an inflow where it
    //  has none at the start (a cyclic one is legal); the other open,
    //  uncoupled patches (those grains leave through)
    wordList checkInflow(const dictionary& dict, const word& key, label patchi) const;

public:

    //- Runtime type information
    TypeName("particleBoundaryModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleBoundaryModel,
        dictionary,
        (const dictionary& coeffs, const dictionary& couplingDict, const fvMesh& mesh),
        (coeffs, couplingDict, mesh)
    );

    particleBoundaryModel(const dictionary& coeffs, const fvMesh& mesh);

    virtual ~particleBoundaryModel() = default;

    //- The model named by particleBoundaryModel in couplingProperties (or
    //  by the old recycleOutflow), its <type>Coeffs given to it
    static autoPtr<particleBoundaryModel> New
    (
        const dictionary& couplingDict, const fvMesh& mesh
    );

    //- The keywords of couplingProperties this class reads
    static wordList keywords();


    // Member Functions

        //- A particle left through an open patch (it is removed by the
        //  cloud); called for each, in the cloud's order
        virtual void leaving(const leavingParticle&) {}

        //- All particles of this step have left (parallel: collective)
        virtual void afterLeaving() {}

        //- Bring particles in, after those that left were removed
        //  (parallel: collective)
        virtual void inject(cloudAccess& cloud) = 0;

        //- Particles brought in by the model since the start of the run,
        //  this processor's (sum over processors)
        label nInjected() const { return nInjected_; }

        //- Particles waiting to come in (recycle: those that left and
        //  found no free spot yet; replicated on all processors)
        virtual label nWaiting() const { return 0; }

        //- Read the model's state from the particles file (restart):
        //  statistics/recycled into nInjected (the master carries the
        //  file's count, the others start at 0)
        virtual void readState(const dictionary& particlesFile, bool master);

        //- Entries of the particles file's statistics block after left:
        //  injected is the total over processors
        virtual void writeStatistics(Ostream& os, label injected) const;

        //- Entries of the particles file after the statistics block
        //  (the base: the empty waiting lists of the file format)
        virtual void writeState(Ostream& os) const;

        //- Log line of the step (empty: none)
        virtual string report() const { return string(); }
};

} // End namespace slurry
} // End namespace Foam

#endif
