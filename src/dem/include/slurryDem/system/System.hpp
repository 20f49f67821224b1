// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the particle system the coupling drives.
//
// Typical use by the coupling, once per fluid step:
//     for each particle i:  system.setFluidForce(i, K, uFluid, otherForce);
//     system.advance(dtFluid, nSubsteps);          // may throw UnstableTimeStep
//     for each particle i:  momentum source -= system.averageDragForce(i) ...
//                           read positions(), velocities(), radii(), ids()
// Indices i are valid until the next advance/add/remove (particles are
// re-sorted in cell order for locality); ids() gives the stable identity.
//
// Integration: velocity Verlet (kick-drift-kick) for translation and
// rotation, contact forces from the half-step velocities. Drag K (u_f - v)
// is integrated exactly within each half kick (exponential relaxation of v
// towards u_f + F/K), so it is stable for any dt/(m/K).
//
// Determinism: no threads, no unordered containers, no time-dependent
// choices: the same calls give bitwise the same results.

#pragma once

#include "slurryDem/neighbours/NeighbourList.hpp"
#include "slurryDem/system/DomainExchange.hpp"
#include "slurryDem/particles/Particles.hpp"
#include "slurryDem/system/ForceKernel.hpp"
#include "slurryDem/system/SystemConfig.hpp"
#include "slurryDem/system/SystemState.hpp"
#include "slurryDem/system/TimeStepGuard.hpp"

#include <memory>
#include <stdexcept>
#include <vector>

namespace slurry::dem {

// Thrown by checkFinite(): names the first particle with a NaN/inf state.
class NonFiniteState : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

struct ContactCounts
{
    std::size_t particleParticle = 0; // overlapping pairs
    std::size_t particleWall = 0;     // overlapping particle-wall pairs
};

template <int Dim>
class System
{
public:
    using Vector = Vec<Dim>;

    explicit System(const SystemConfig<Dim>& config);
    ~System();
    System(System&&) noexcept;
    System& operator=(System&&) noexcept;

    const SystemConfig<Dim>& config() const { return config_; }

    // ---- particles ---------------------------------------------------------
    // Adds a sphere (also in 2D: centre in the plane); returns its index.
    // apparentRadius >= radius is the lubrication reach (use radius if none).
    Index addParticle(ParticleId id, const Vector& position, const Vector& velocity, double radius,
                      double apparentRadius, double density);

    // Removes the particles at these indices (any order, duplicates
    // ignored; an index >= size() throws std::out_of_range and removes
    // nothing); returns how many were removed. The others keep their order
    // and contact history.
    std::size_t removeParticles(const std::vector<std::size_t>& indices);
    // The same by id; ids not present are ignored.
    std::size_t removeParticlesById(const std::vector<ParticleId>& ids);
    // Distributed start: removes particles that another process owns and
    // that come back as ghosts, so the forces of the others stay valid.
    std::size_t handOverParticles(const std::vector<std::size_t>& indices);

    // Owned particles (in a distributed System ghosts follow them in the
    // arrays below: positions()[size() + g] is ghost g).
    std::size_t size() const { return particles_.size() - ghosts_; }
    std::size_t ghostCount() const { return ghosts_; }
    const std::vector<ParticleId>& ids() const { return particles_.id; }
    const std::vector<Vector>& positions() const { return particles_.position; }
    const std::vector<Vector>& velocities() const { return particles_.velocity; }
    const std::vector<Spin<Dim>>& angularVelocities() const { return particles_.angularVelocity; }
    const std::vector<double>& radii() const { return particles_.radius; }
    const std::vector<double>& apparentRadii() const { return particles_.apparentRadius; }
    double particleVolume(std::size_t i) const { return sphereVolume(particles_.radius[i]); }
    double particleMass(std::size_t i) const { return 1.0 / particles_.inverseMass[i]; }
    // Index of an owned particle id (linear search), or size() if absent.
    std::size_t indexOf(ParticleId id) const;

    // Set-up and tests: change a particle's velocity / angular velocity.
    void setVelocity(std::size_t i, const Vector& velocity);
    void setAngularVelocity(std::size_t i, const Spin<Dim>& omega);
    void setPosition(std::size_t i, const Vector& position);
    // A correction between advances (the coupling's implicit pressure
    // force): x += dx, v += dv. The neighbour list stays (the next advance
    // measures the displacement from the list's reference positions); the
    // forces are evaluated again at the next advance. The displacement
    // respects the walls: its part that would take the particle deeper
    // into a wall than it is now (or into one it does not touch) is cut
    // where the surfaces touch, as the wall's contact would hold it; the
    // walls checked are the particle's listed wall pairs, or every wall
    // for a displacement beyond half the skin. Returns the length cut.
    double displace(std::size_t i, const Vector& dx, const Vector& dv);

    // ---- fluid coupling ------------------------------------------------
    // Fluid force on particle i held over the next advance:
    //     F = K (fluidVelocity - v) + externalForce,
    // K = dragCoefficient [kg/s] >= 0 (implicit part), externalForce the
    // explicit rest (pressure gradient, ...). Stays set until changed.
    void setFluidForce(std::size_t i, double dragCoefficient, const Vector& fluidVelocity,
                       const Vector& externalForce);
    // The drag coefficient K the substeps integrate for particle i (0
    // without fluid forces, or with the drag held as a force)
    double dragCoefficient(std::size_t i) const
    {
        return particles_.hasFluidForces() ? particles_.dragCoefficient[i] : 0.0;
    }
    // Drag K (u_f - v) actually applied to particle i, averaged over the
    // last advance (impulse / dtFluid): the fluid gets exactly minus this.
    Vector averageDragForce(std::size_t i) const;

    // ---- time stepping -------------------------------------------------
    // Advances by dtFluid in nSubsteps equal steps. Throws UnstableTimeStep
    // (nothing moved) if dtFluid/nSubsteps exceeds criticalTimeStep().
    void advance(double dtFluid, int nSubsteps);
    TimeStepLimit criticalTimeStep() const;
    double time() const { return time_; }

    // ---- diagnostics ---------------------------------------------------
    double kineticEnergy() const; // translational + rotational
    double rotationalKineticEnergy() const;
    Vector momentum() const;
    // Overlapping contacts now, of the pairs listed at the last neighbour-
    // list build (after add/remove: without the added particles)
    ContactCounts contactCounts() const;
    std::vector<int> contactsPerParticle() const; // overlapping, incl. walls
    // Throws NonFiniteState naming the particle id and position.
    void checkFinite() const;
    // Bytes held by particle arrays and neighbour lists.
    std::size_t memoryBytes() const;
    std::size_t neighbourListBuilds() const { return builds_; }
    // Selections of the neighbour list's active subset (within advances)
    std::size_t activeListSelections() const { return active_.selections; }
    // The share of the listed pairs and wall pairs the active subsets held
    // (mean over the selections; 1 if none)
    double activeListShare() const
    {
        return active_.listed > 0.0 ? active_.visited / active_.listed : 1.0;
    }
    // Exact free flight (SystemConfig::exactFreeFlight), summed since the
    // last reset: particle substeps taken in closed form, all particle
    // substeps, and advances whose frozen particles had to be released
    // early (a neighbour left its displacement budget, or a rebuild).
    struct FreeFlightStatistics
    {
        double frozenSubsteps = 0.0;
        double particleSubsteps = 0.0;
        std::size_t advances = 0;
        std::size_t earlyReleases = 0;      // of which
        std::size_t releasesForRebuild = 0; // the list had to be rebuilt
        double releasedAtSubstep = 0.0;     // summed substep of the releases
        double frozenShare() const
        {
            return particleSubsteps > 0.0 ? frozenSubsteps / particleSubsteps : 0.0;
        }
    };
    const FreeFlightStatistics& freeFlightStatistics() const { return flightStatistics_; }
    void resetFreeFlightStatistics() { flightStatistics_ = FreeFlightStatistics(); }

    // ---- restart -------------------------------------------------------
    SystemState<Dim> exportState() const;
    // Replaces all particles and history by a state exported from a System
    // with the same config; the following advance matches bitwise.
    void importState(const SystemState<Dim>& state);
    std::vector<ContactHistoryRecord> exportContactHistory() const;
    // Sets the stretch of listed contacts present in the current list
    // (distributed: of those present after the next rebuild).
    void importContactHistory(const std::vector<ContactHistoryRecord>& records);

    // ---- domain decomposition (see DomainExchange.hpp) -------------------
    // Makes this System one part of a distributed one: advance() then
    // calls the exchange (collectively) to migrate particles and to keep
    // ghosts current. Not owned; nullptr detaches (ghosts are dropped).
    // Needs an explicit skin (config.skin > 0), the same on every process.
    void setDomainExchange(DomainExchange<Dim>* exchange);
    // Collective: migrate, make ghosts and rebuild the neighbour list now
    // (advance does it when needed; the caller, after changing particles
    // or to locate them). Owned indices change. Without an exchange: a
    // plain rebuild.
    void redistribute();
    // All an owned particle carries when it migrates.
    ParticleRecord<Dim> particleRecord(std::size_t i) const;

private:
    SystemConfig<Dim> config_;
    PeriodicBox<Dim> box_;
    Particles<Dim> particles_;
    NeighbourList<Dim> neighbours_;
    std::unique_ptr<ForceKernel<Dim>> kernel_;
    // Maps the particle indices the neighbour list was built with to the
    // current ones (changed by add/remove), for history transfer.
    std::vector<Index> listToCurrent_;
    bool listValid_ = false;
    bool forcesValid_ = false;
    double listSkin_ = 0.0; // the skin of the last list build
    double time_ = 0.0;
    double dragTime_ = 0.0;
    std::size_t builds_ = 0;
    // Ghosts at the end of the particle arrays; the exchange, if any
    std::size_t ghosts_ = 0;
    // The ghosts' states of the current substep (kept: no allocation per substep)
    std::vector<GhostState<Dim>> ghostStates_;
    DomainExchange<Dim>* exchange_ = nullptr;
    // Contact history to apply at the next (distributed) rebuild
    std::vector<ContactHistoryRecord> pendingHistory_;
    // Drag relaxation over one kick of kickTime, per particle (current
    // order): 1 - exp(-t K/m) and that over K/m
    struct DragKick
    {
        double kickTime = -1.0;
        std::vector<double> relaxed;
        std::vector<double> relaxedOverRate;
    };
    DragKick fullKick_, halfKick_;
    // Body force per particle (current order), once per advance and
    // re-sort: the forces' reset every substep copies it
    std::vector<Vector> bodyForces_;

    // Exact free flight within the current advance (FreeFlight.cpp)
    struct Flight
    {
        bool engaged = false;              // some particles frozen now
        std::vector<char> frozen;          // per particle (ghosts 0)
        std::vector<Vector> start;         // positions at the start of the advance
        std::vector<Vector> startVelocity; // and velocities
        std::vector<double> budget;        // squared deviation an active particle
                                           // may make from its straight path
        bool budgetExceeded = false;
        std::size_t frozenCount = 0;
        int substeps = 0; // of the advance
    };
    Flight flight_;
    FreeFlightStatistics flightStatistics_;
    // The skin of the last automatic choice for free flight (0: none)
    double flightSkin_ = 0.0;

    // The active subset of the neighbour list within an advance (the
    // pairs that can reach each other before some particle moves half of
    // activeSkin_; NeighbourList::selectActive): bitwise the same forces,
    // without visiting the pairs that the list's skin keeps out of reach
    struct ActiveList
    {
        bool inUse = false;         // this advance's force loops use it
        double skin = 0.0;          // of the last selection
        std::vector<Vector> offset; // owned particles' moves since the list
                                    // build, at the selection
        double moved2 = 0.0;        // largest squared move since (kickDrift)
        std::size_t selections = 0;
        double visited = 0.0, listed = 0.0; // pairs and wall pairs, summed
    };
    ActiveList active_;
    // The active skin of this advance: activeSkinSubsteps substeps of the
    // fastest owned particle, if well below the list's skin (else unused)
    void chooseActiveSkin(double dt);
    // Selects the active subset now (after a list build, or when a
    // particle moved half the active skin since the last selection)
    void selectActive();

    // Upper bound of particle i's move over time t without contacts
    double flightReach(std::size_t i, double t) const;
    // Serial, automatic skin: sized to this step's motion
    void chooseFlightSkin(double dtFluid);
    // Marks the particles that cannot touch anything within dtFluid
    void freezeIsolated(double dtFluid, int nSubsteps);
    // Moves the frozen particles to their exact state (positions at
    // positionTime, velocities at velocityTime after the advance's start)
    // and makes them active again, counting the substeps they skipped.
    void releaseFrozen(double positionTime, double velocityTime, int substepsSkipped);

    double skin() const;

public:
    // The skin used when config.skin <= 0: the largest apparent radius,
    // less where a periodic length must hold twice the list's reach (not
    // below a quarter of that radius)
    double automaticSkin() const;

private:
    const std::vector<double>& reachRadius() const;
    // sort: re-sort the arrays in cell order (SystemConfig::sortParticles)
    void rebuild(bool sort = true);
    Vector bodyForce(std::size_t i) const;
    // Body force, then contacts (dt advances the tangential history).
    void computeForces(double dt);
    void addContactForces(double dt);
    // Kick by kickTime, drift by driftTime to `elapsed` after the advance's
    // start, optionally reset the forces to the body force; returns the
    // largest squared move since the list build.
    double kickDrift(double kickTime, double driftTime, bool resetForces, double elapsed = 0.0);
    // Its loop, with (Flight) or without the free-flight checks
    template <bool Flight>
    double kickDriftPass(double kickTime, double driftTime, bool resetForces, double elapsed);
    // The drag kick factors of substep dt (kicks of dt and dt/2).
    void prepareDragKicks(double dt);
    // bodyForces_ for the current particles and order
    void prepareBodyForces();
    void ensureFluidArrays();
    void eraseMarked(const std::vector<char>& remove);
    // Appends an owned particle (before the ghosts, if any)
    Index insertOwned();
    // A new slot k (owned or ghost) starts with no force, torque or fluid
    // coupling state
    void clearForces(std::size_t k);
    void dropGhosts();
    void appendGhost(const GhostParticle<Dim>& ghost);
    // Ghost states from the exchange (substeps without a rebuild)
    void refreshGhosts();
    void applyGhostStates();
    // Sets the history of the listed contacts present in the current
    // (valid) list; particles by id, owned or ghost.
    void applyHistory(const std::vector<ContactHistoryRecord>& records);
    // visit(i, j) for every pair of the last list (current indices; a wall
    // pair as j = ~0 - wall index), also after add/remove since
    template <class Visit>
    void forEachListedPair(Visit&& visit) const;
    // Particle i overlaps wall piece `wall`
    bool touchesWall(std::size_t i, std::size_t wall) const;
};

} // namespace slurry::dem
