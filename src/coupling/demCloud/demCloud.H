/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::demCloud

Description
    The sand particles on the fluid mesh: the only place that sees both the
    OpenFOAM fields and the DEM library. Once per fluid step, evolve():
      1. interpolates the fluid velocity to the particles and gives the DEM
         each particle's drag coefficient K (semi-implicit: the DEM applies
         K (u_f - v) with the particle velocity of every substep, exactly
         integrated, so a fluid step above the particle response time m/K
         stays stable at dense packing), and the explicit fluid forces:
         pressure gradient -V_p grad(p) and V_p G (model A). With
         dragCoupling explicit (couplingProperties) the drag K (u_f - v)
         of the start of the fluid step is held as a force instead, and
         the fluid gets it all as an explicit source; a divergence of this
         scheme (deltaT above twice the mixture response time) stops the
         run naming the particle and the settings (the schemes:
         momentumCoupling.H);
      2. advances the DEM by nSubsteps;
      3. locates the particles; those that left through an open patch are
         removed and counted, and the particle boundary model
         (particleBoundaryModel remove | recycle | feed in
         couplingProperties, particleBoundaryModel.H) re-injects them at
         the inlet or feeds new grains there; a particle crossing anything
         else stops the run; the particles present are checked against
         those of the start plus those in less those out (logged as
         "DEM counts");
      4. maps the solid volume to the porosity field and the time-averaged
         drag to the fluid source, implicit part particleDragCoeff and
         explicit part particleForceExplicit.

    Set up from constant/demProperties and constant/couplingProperties;
    particles read from <startTime>/particles and written there at every
    write time, with VTK PolyData in VTK/particles (particles.vtp.series).
    The solver writes the particles after the fluid fields (they are not
    AUTO_WRITE), to particles.tmp renamed to particles when complete: a
    time directory with a particles file is complete.
    Walls come from the mesh's wall patches, periodicity from its cyclic
    patches, 2D from its empty patches.

\*---------------------------------------------------------------------------*/

#ifndef slurryDemCloud_H
#define slurryDemCloud_H

#include "volFields.H"
#include "regIOobject.H"
#include "labelPair.H"

namespace Foam
{
namespace slurry
{

class demCloud
:
    public regIOobject
{
public:

    //- Fluid fields the cloud couples to
    struct fluidFields
    {
        const volVectorField& U;
        const volScalarField& p;            // kinematic
        const dimensionedScalar& rho;
        const volScalarField& nu;
        const dimensionedVector& drivingPressureGradient;
        volScalarField& porosity;
        volScalarField& particleDragCoeff;
        volVectorField& particleForceExplicit;
    };

    ClassName("demCloud");

    //- Written as a plain dictionary (<time>/particles), so that the
    //  solver, utilities and foamDictionary read it back alike
    virtual const word& type() const
    {
        static const word dictionaryType("dictionary");
        return dictionaryType;
    }

    explicit demCloud(const IOobject& io) : regIOobject(io) {}
    virtual ~demCloud() = default;

    //- Construct the cloud of the mesh's dimension (2D or 3D)
    static autoPtr<demCloud> New(const fluidFields& fields);

    //- Stop before anything is read when the start time has no particles
    //  file: a run killed while writing leaves one (particles are written
    //  last, see write()); the message names the previous complete time
    static void checkStartTime(const Time& runTime);

    //- The start time's fluid fields parse (a truncated U stops naming
    //  the file and the previous complete time); from checkStartTime
    static void checkStartFields(const Time& runTime);

    //- Advance the particles over one fluid step and update the coupling
    //  fields (porosity and particle source)
    virtual void evolve() = 0;

    //- Map particles to porosity and source fields (also at start-up)
    virtual void updateCouplingFields() = 0;

    //- Number of particles present
    virtual label size() const = 0;


    // Implicit pressure force (pressureCoupling implicit in
    // couplingProperties): the grains' displacement answers the pressure
    // of the end of the fluid step, not that of its start

        //- Whether the pressure equation takes the grains' response
        virtual bool implicitPressure() const = 0;

        //- The grains' displacement per unit of kinematic pressure
        //  gradient over the last fluid step, as a volume flux
        //  coefficient [s] per cell: sum over the cell's grains of
        //  (V_p/V_cell) rho V_p D_p/deltaT, D_p the displacement of the
        //  grain under a unit force held over the step with its drag
        //  relaxation (deltaT^2/(2 m) without drag)
        virtual void solidMobility(volScalarField& mobility) const = 0;

        //- Move the grains by their response to the pressure change
        //  pCorrection (new less the one they felt) over the last step,
        //  then locate them and map the porosity again
        virtual void correctForPressure(const volScalarField& pCorrection) = 0;


    // Particle data for function objects and utilities (copies, in the
    // DEM's current order; 2D centres on the slab's mid-plane). Parallel
    // runs: this processor's owned particles and counts (sum them; a
    // contact between processors is counted by the one owning the lower
    // particle id)

        virtual labelList ids() const = 0;
        virtual pointField positions() const = 0;
        virtual vectorField velocities() const = 0;
        virtual scalarField radii() const = 0;
        //- The mesh cell each particle is in (the one the coupling uses)
        virtual labelList cells() const = 0;
        //- Overlapping contacts per particle (particles and walls)
        virtual labelList contactsPerParticle() const = 0;
        //- Particle-particle and particle-wall contacts now
        virtual labelPair contactCounts() const = 0;
        //- Particles that left through open patches, and brought in by
        //  the particle boundary model (re-injected or fed)
        virtual label nLeft() const = 0;
        virtual label nRecycled() const = 0;
};

} // End namespace slurry
} // End namespace Foam

#endif
