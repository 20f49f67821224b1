/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::momentumCouplings::explicitDrag

Description
    dragCoupling explicit: the drag K (u_f - v) of the start of the fluid
    step is held as a force over all substeps, and the fluid gets it all as
    an explicit source (particleDragCoeff 0). Forward Euler on the slip
    w = u_f - v of a grain and its cell's fluid, w_new = (1 - deltaT/tau_m) w
    with tau_m the mixture response time of the grain (m/K) and its share
    of the fluid: unstable above deltaT = 2 tau_m. The largest deltaT/(2 tau_m)
    is logged every step; a grain whose slip reversed and grew in three
    consecutive fluid steps beyond that limit stops the run, naming it and
    the settings. The held drag, the last slip and that count travel with
    a grain that migrates.

SourceFiles
    explicitDrag.C

\*---------------------------------------------------------------------------*/

#ifndef slurryExplicitDragCoupling_H
#define slurryExplicitDragCoupling_H

#include "momentumCoupling.H"
#include "DynamicList.H"

namespace Foam
{
namespace slurry
{
namespace momentumCouplings
{

class explicitDrag
:
    public momentumCoupling
{
    //- What the scheme keeps of a grain: the drag held over the last
    //  fluid step [N], the slip at its start and the number of
    //  consecutive steps it reversed and grew
    struct held
    {
        vector drag;
        vector slip;
        label flips;
    };

    //- By id; and the data of grains arriving from another processor
    //  (read for every arrival, taken by kept())
    DynamicList<held> held_;
    DynamicList<held> arriving_;

    //- Largest deltaT/(2 tau_m) over the grains at the last step (the
    //  linear stability limit is 1)
    scalar ratio_;

    //- held_ and arriving_ to nIds entries at least (new ones zero)
    static void grow(DynamicList<held>& list, label nIds);

    //- Stop when the grain's slip reversed and grew over consecutive
    //  fluid steps beyond the linear stability limit
    void checkStability
    (
        const grain& g, scalar ratio, scalar tauP, scalar tauM
    );

public:

    TypeName("explicit");

    explicitDrag(const dictionary& couplingDict, const fvMesh& mesh);

    void startStep(label nIds);
    substepForces substeps(const grain& g, const vector& otherForces);

    bool heldDrag(label id, vector& drag) const
    {
        drag = held_[id].drag;
        return true;
    }

    void implicitCoeff(const scalarField&, scalarField& coeff) const
    {
        coeff = 0;
    }

    void added(label id, label nIds);
    void writeGrain(Ostream& os, label id) const;
    void readGrain(Istream& is, label id, label nIds);
    void kept(label id, label nIds);

    void report() const;

    const char* divergenceHint() const
    {
        return "; with dragCoupling explicit (constant/couplingProperties),"
            " try dragCoupling semiImplicit";
    }
};

} // End namespace momentumCouplings
} // End namespace slurry
} // End namespace Foam

#endif
