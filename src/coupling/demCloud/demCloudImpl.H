/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::demCloudImpl<Dim>

Description
    demCloud for a DEM of dimension Dim (2: one-cell-thick meshes with the
    empty direction along z; 3 otherwise).

\*---------------------------------------------------------------------------*/

#ifndef slurryDemCloudImpl_H
#define slurryDemCloudImpl_H

#include "demCloud.H"
#include "dragModel.H"
#include "momentumCoupling.H"
#include "porosityModel.H"
#include "particleBoundaryModel.H"
#include "IOdictionary.H"
#include "uniformDimensionedFields.H"
#include "meshSearch.H"
#include "foamVtkSeriesWriter.H"
#include "DynamicList.H"
#include "tetIndices.H"
#include "interpolation.H"

#include "slurryDem/system/System.hpp"

#include <memory>

namespace Foam
{
namespace slurry
{

//- The DEM library (pure C++, outside namespace Foam)
namespace dem = ::slurry::dem;

template<int Dim>
class demCloudImpl
:
    public demCloud,
    private particleBoundaryModel::cloudAccess
{
    using DemVec = dem::Vec<Dim>;

    const fvMesh& mesh_;
    fluidFields fields_;

    IOdictionary demDict_;
    IOdictionary couplingDict_;

    label nSubsteps_;
    scalar porosityMin_;
    word interpolationScheme_;
    //- Fluid velocity in wall cells from the sub-grid plane-Poiseuille
    //  profile (wallProfile in couplingProperties; the grains' side of the
    //  poiseuilleWall condition): U_cell phi(s)/mean(phi) over the cell
    bool wallProfile_;
    //- A wall face of a wall cell: centre, inward unit normal, channel
    //  width there and the cell's extent [a, b] from the wall along it
    struct wallFaceOfCell
    {
        point centre;
        vector normal;
        scalar width, a, b;
    };
    //- Wall faces of each cell (empty: not a wall cell; wallProfile only)
    List<List<wallFaceOfCell>> wallFaces_;
    scalar density_;
    scalar apparentRadiusRatio_;
    //- Linear law: collision time [s] giving the stiffness (0: not used)
    scalar collisionTime_;
    //- Largest overlap at start, a fraction of the smaller radius
    scalar overlapTolerance_;
    //- Push particles overlapping at start apart before the run
    bool relaxOverlaps_;
    //- The particles file carried no DEM state (a fresh start, not a
    //  restart): overlaps are checked
    bool freshStart_;

    autoPtr<dragModel> drag_;
    //- How the drag enters the DEM substeps and the fluid (dragCoupling)
    autoPtr<momentumCoupling> coupling_;
    autoPtr<porosityModel> porosity_;
    //- What happens at the open patches (remove, recycle, feed)
    autoPtr<particleBoundaryModel> boundary_;
    meshSearch search_;
    //- Cells where a point strictly inside every face plane is inside the
    //  cell (convex, planar faces): located without the search
    boolList convexCell_;
    //- Tetrahedra of the cells the fluid velocity was interpolated in
    //  (decomposed on first use)
    List<List<tetIndices>> cellTets_;
    //- Per particle id, the index in cellTets_ of its cell of the
    //  tetrahedron that held it at the last interpolation (a hint tried
    //  first: the grains move a fraction of a cell per step)
    DynamicList<label> tetOfId_;

    //- 2D: the slab's mid-plane z of the particle centres
    scalar zMid_;

    std::unique_ptr<dem::System<Dim>> system_;

    //- Cell of each particle, by id
    DynamicList<label> cellOfId_;
    //- Drag coefficient [kg/s] given to each particle for the last advance
    DynamicList<scalar> KOfId_;
    //- Fluid velocity at each particle for the last advance, by id
    DynamicList<vector> uFluidOfId_;
    label nextId_;

    //- Particles that left through open patches (this processor's)
    label nLeft_;
    //- Particles in the whole run at the start, and the totals that had
    //  left and come in by then: every step checks the count against them
    label startCount_;
    label startLeft_;
    label startInjected_;

    //- Solid volume mapped at the last update [m3], and the particles'
    scalar mappedVolume_;
    scalar particleVolume_;
    scalar clippedVolume_;
    //- Relative momentum imbalance of the last exchange
    scalar momentumImbalance_;
    //- Impulse the fluid of each cell gave particles placed in this step
    //  (particle boundary models, takeFromFluid) [N s]: mapped with the
    //  drag, then cleared
    vectorField placedImpulse_;
    //- Largest deltaT K/(rho eps) of a cell: the fluid step against the
    //  fluid's drag relaxation time (staggered-coupling error), and
    //  whether its warning was given
    scalar couplingNumber_;
    label couplingNumberCell_;
    mutable bool couplingWarned_;
    //- Particles held fixed (fixed-bed flows): drag exchanged, no motion
    bool frozen_;
    //- pressureCoupling implicit: see demCloud::correctForPressure
    bool implicitPressure_;
    scalar pressureTheta_;
    //- For each particle in a cell: visit(i, cell, V_p, dx, dv), dx and
    //  dv its displacement and velocity change under a unit force held
    //  over the fluid step, with its drag relaxation
    template<class Visit>
    void forEachPressureResponse(Visit&& visit) const;

    mutable vtk::seriesWriter series_;

    // Parallel runs (demCloudParallel.C; the exchange in demCloudDomainExchange.C)

        //- The DEM's DomainExchange over Pstream: migration of particles
        //  between processors, ghost copies near processor boundaries
        class exchange;
        friend class exchange;
        std::unique_ptr<exchange> exchange_;
        //- Particles in the whole run (all processors): every migration
        //  checks that none was lost or doubled
        label globalCount_;
        //- Contact history read at start (parallel: applied by the DEM
        //  once the ghosts exist)
        std::vector<dem::ContactHistoryRecord> startHistory_;


    // Private helpers

        DemVec toDem(const vector& v) const;
        vector toFoam(const DemVec& v) const;
        point toFoamPoint(const DemVec& x) const;
        void buildConfig(dem::SystemConfig<Dim>& config);
        void addWalls(dem::SystemConfig<Dim>& config) const;
        void addPeriodicity(dem::SystemConfig<Dim>& config) const;
        void readParticles();
        //- Refuse a mesh that lets particles out where walls are expected
        void checkBoundaries(const dem::SystemConfig<Dim>& config) const;
        //- The neighbour list's skin against the grains and the periodic
        //  lengths: a periodic length must hold twice the list's reach, and
        //  an explicit skin at most 10 apparent radii
        void checkSkin(const dem::SystemConfig<Dim>& config) const;
        //- Overlapping pairs beyond tolerance (fraction of the smaller
        //  radius): count, worst pair and its overlap
        struct overlapSummary
        {
            label count = 0;
            label idA = -1, idB = -1;
            scalar overlap = 0, relative = 0;
            //- Pairs at one point (no contact normal: cannot be relaxed)
            label coincident = 0;
            label coincidentA = -1, coincidentB = -1;
        };
        //  (minimum image along periodic axes)
        overlapSummary findOverlaps
        (
            const dem::System<Dim>& system, scalar tolerance
        ) const;
        //- Every particle against the walls: overlap beyond overlapTolerance
        //  or wider than the gap between two walls stops the run
        void checkWallOverlaps() const;
        //- constant/g: finite, sane, and in the plane of a 2D mesh
        void checkGravity(const uniformDimensionedVectorField& g) const;
        //- Overlaps at start: stop, or push apart (relaxOverlaps)
        void checkOverlaps(const dem::SystemConfig<Dim>& config);
        //- Stop naming the particle, its position and cell when a state is
        //  not finite or runs away
        void checkParticleStates(const char* when, bool injected = false) const;
        label locate(const point& x, label seed) const;
        boolList findConvexCells() const;
        void handleParticlesOutsideMesh();
        //- Every step: the particles present are those of the start, plus
        //  those brought in, less those that left; logged
        void checkCounts() const;
        void setFluidForces();
        //- Fluid velocity at x in cell c; tetHint: the tetrahedron of c
        //  tried first, set to the one that holds x
        vector interpolateU
        (
            const interpolation<vector>& UInterp, const point& x, label c, label& tetHint
        );
        //- wallProfile: the wall faces of the wall cells (collective)
        void findWallFaces();
        void writeVtk() const;
        //- Parallel: keep the particles of this processor's sub-domain
        //  (each particle on exactly one processor), attach the exchange
        void distributeAtStart();
        //- Parallel: the patch a particle left the whole mesh through
        //  (nearest face of a non-processor patch), or -1
        label physicalPatchNear(const point& x) const;
        //- Parallel: the owned particles and ghosts for the porosity map
        void particleCellsWithGhosts
        (
            List<point>& centres, scalarList& radii, labelList& cells
        ) const;
        //- Particle data of all processors on the master, by id
        struct gathered
        {
            labelList id;
            pointField position;
            vectorField velocity, omega, force, torque;
            scalarField radius;
            labelList contacts;
            labelList hp, hq;
            boolList hw;
            vectorField hs;
            vectorField reference;
            bool forcesValid = false;
            scalar demTime = 0;
            label left = 0, recycled = 0;
        };
        void gatherParticles(gathered& g, bool withHistory) const;
        //- This processor's particles and DEM state, in the DEM's order
        void localParticles(gathered& g) const;
        //- The particles file's entries
        bool writeParticles(Ostream& os, const gathered& g) const;
        void particleCells(List<point>& centres, scalarList& radii, labelList& cells) const;
        //- Solid volume to the porosity field
        void mapPorosity();
        //- Drag of the last advance to the fluid source fields
        void mapSource();
        //- Log the solid volume and momentum bookkeeping of the last map
        void reportExchange() const;

    // The cloud as the particle boundary model sees it

        scalar zMid() const { return zMid_; }
        label dimension() const { return Dim; }
        label locate(const point& x) const { return locate(x, -1); }
        bool overlapsParticle(const point& x, scalar r, bool withGhosts) const;
        scalar wallDistance(const point& x) const;
        void addParticle(label id, const point& x, const vector& v, scalar r);
        label newId();
        bool parallel() const { return bool(exchange_); }
        scalar particleDensity() const { return density_; }

        //- The demTime a particles file records: the DEM clock, or the
        //  fluid's time for held grains (their clock stands still), so that
        //  a restart with the grains released starts there
        scalar writtenDemTime() const
        {
            return frozen_ ? mesh_.time().value() : system_->time();
        }
        void takeFromFluid(label celli, const vector& impulse);

public:

    demCloudImpl(const fluidFields& fields);

    void evolve();
    void updateCouplingFields();
    bool implicitPressure() const { return implicitPressure_; }
    void solidMobility(volScalarField& mobility) const;
    void correctForPressure(const volScalarField& pCorrection);
    label size() const { return label(system_->size()); }
    labelList ids() const;
    pointField positions() const;
    vectorField velocities() const;
    scalarField radii() const;
    labelList cells() const;
    labelList contactsPerParticle() const;
    labelPair contactCounts() const;
    label nLeft() const { return nLeft_; }
    label nRecycled() const { return boundary_->nInjected(); }

    bool writeData(Ostream& os) const;
    bool writeObject
    (
        IOstream::streamFormat fmt,
        IOstream::versionNumber ver,
        IOstream::compressionType cmp,
        const bool valid
    ) const;
};

} // End namespace slurry
} // End namespace Foam

#endif
