/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::momentumCoupling

Description
    Run-time selectable scheme of the fluid-particle momentum coupling
    (couplingProperties: dragCoupling, default semiImplicit). demCloud
    computes each grain's drag coefficient K and slip u_f - v at the start
    of the fluid step; the scheme decides
      - what the DEM substeps integrate: K applied implicitly with the
        velocity of every substep, or the drag K (u_f - v) held as a force;
      - how the drag enters the fluid: the implicit coefficient
        particleDragCoeff and the explicit part particleForceExplicit;
      - what it keeps per grain, what of it travels with a grain that
        migrates to another processor, and what it logs.

    Models: semiImplicit (semiImplicit.H), explicit (explicitDrag.H).

SourceFiles
    momentumCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef slurryMomentumCoupling_H
#define slurryMomentumCoupling_H

#include "fvMesh.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace slurry
{

class momentumCoupling
{
protected:

    const fvMesh& mesh_;

public:

    //- One grain at the start of the fluid step, as setFluidForces sees it
    struct grain
    {
        label id;
        //- Drag coefficient [kg/s] and slip u_f - v [m/s]
        scalar K;
        vector slip;
        //- Mass [kg] and volume [m3]
        scalar mass;
        scalar volume;
        point position;
        //- Its cell and the cell's porosity; the fluid density [kg/m3]
        label cell;
        scalar porosity;
        scalar rhoFluid;
    };

    //- What the DEM substeps integrate for a grain: the drag coefficient
    //  they apply implicitly and the force they hold over the step
    struct substepForces
    {
        scalar K;
        vector force;
    };

    TypeName("momentumCoupling");

    declareRunTimeSelectionTable
    (
        autoPtr, momentumCoupling, dictionary,
        (const dictionary& couplingDict, const fvMesh& mesh),
        (couplingDict, mesh)
    );

    momentumCoupling(const fvMesh& mesh) : mesh_(mesh) {}
    virtual ~momentumCoupling() = default;

    //- Select from couplingProperties (keyword dragCoupling, default
    //  semiImplicit)
    static autoPtr<momentumCoupling> New
    (
        const dictionary& couplingDict, const fvMesh& mesh
    );

    //- The schemes of the run-time selection table
    static wordList modelNames()
    {
        return dictionaryConstructorTablePtr_->sortedToc();
    }


    // The DEM substeps

        //- Before the grains of a fluid step (ids below nIds in use)
        virtual void startStep(label nIds)
        {}

        //- A grain's forces for the substeps (otherForces: the fluid's
        //  forces other than the drag)
        virtual substepForces substeps
        (
            const grain& g, const vector& otherForces
        ) = 0;


    // The fluid

        //- The drag grain id gives the fluid when the scheme holds it
        //  (returns false: the substeps' time-averaged drag is given)
        virtual bool heldDrag(label id, vector& drag) const
        {
            return false;
        }

        //- The implicit drag coefficient per volume of each cell
        //  (particleDragCoeff) from the sum of its grains' K per volume;
        //  particleForceExplicit carries the rest of the drag
        virtual void implicitCoeff
        (
            const scalarField& KSum, scalarField& coeff
        ) const = 0;


    // Grains coming and going (nIds: the size of the by-id lists)

        //- A grain added with this id (injected, or an id reused)
        virtual void added(label id, label nIds)
        {}

        //- Parallel migration: the scheme's data of grain id, sent after
        //  the coupling's own
        virtual void writeGrain(Ostream& os, label id) const
        {}

        //- Read what writeGrain sent for a grain arriving here (every
        //  arrival in the order sent, kept or not)
        virtual void readGrain(Istream& is, label id, label nIds)
        {}

        //- An arrived grain this processor keeps: its data read last
        //  by readGrain become its own
        virtual void kept(label id, label nIds)
        {}


    // The log

        //- The scheme's line after a fluid step (collective)
        virtual void report() const
        {}

        //- Advice appended to a divergence or wall-crossing error
        virtual const char* divergenceHint() const
        {
            return "";
        }
};

} // End namespace slurry
} // End namespace Foam

#endif
