// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: a System split over processes (domain
// decomposition), without any communication library in the DEM.
//
// Each process's System holds the particles it OWNS (indices
// [0, size())) followed by GHOSTS (indices [size(), size() + ghostCount())):
// copies of particles owned elsewhere that lie within the interaction
// range of this process's sub-domain. Ghosts take part in the neighbour
// search and the contact forces (owned-ghost pairs only), are never
// integrated, and their state is overwritten before every force
// evaluation; the force of an owned-ghost pair is applied to the owned
// particle only (the owner of the ghost computes the same pair itself).
//
// The caller implements DomainExchange (the coupling does it with
// OpenFOAM's Pstream; the unit tests with two threads). The System calls
// it at fixed points of advance(), and every call is COLLECTIVE: all
// processes make the same calls in the same order, because every decision
// that changes the call sequence (rebuild or not, stop on an unstable
// step) is reduced over processes first.
//
// Per advance: any(!listValid) and any(!forcesValid); at every substep
// anyElseUpdateGhosts(moved more than half the skin) (any() and
// updateGhosts() while exact free flight holds particles frozen); at
// every neighbour-list rebuild (some particle anywhere moved more than
// half the skin): migrate() then makeGhosts(). Between rebuilds a particle may leave its sub-domain
// by at most half the skin; ghosts are chosen with the skin included, so the pair lists are those
// of the undivided system.

#pragma once

#include "slurryDem/core/Types.hpp"
#include "slurryDem/system/SystemState.hpp"

#include <vector>

namespace slurry::dem {

template <int Dim>
class System;

// Everything an owned particle carries to its new owner.
template <int Dim>
struct ParticleRecord
{
    ParticleId id = 0;
    double radius = 0, apparentRadius = 0, inverseMass = 0, inverseInertia = 0;
    Vec<Dim> position = Vec<Dim>::Zero(), velocity = Vec<Dim>::Zero(), force = Vec<Dim>::Zero();
    Spin<Dim> angularVelocity = SpinTraits<Dim>::zero(), torque = SpinTraits<Dim>::zero();
    // Fluid coupling held over the current fluid step (zero if none set)
    double dragCoefficient = 0;
    Vec<Dim> fluidVelocity = Vec<Dim>::Zero(), externalForce = Vec<Dim>::Zero();
    Vec<Dim> dragImpulse = Vec<Dim>::Zero();
};

// The part of a ghost's state overwritten at every substep.
template <int Dim>
struct GhostState
{
    Vec<Dim> position = Vec<Dim>::Zero(), velocity = Vec<Dim>::Zero();
    Spin<Dim> angularVelocity = SpinTraits<Dim>::zero();
};

// A ghost as created at a rebuild.
template <int Dim>
struct GhostParticle
{
    ParticleId id = 0;
    double radius = 0, apparentRadius = 0, inverseMass = 0, inverseInertia = 0;
    GhostState<Dim> state;
};

// What migrate() decides.
template <int Dim>
struct Migration
{
    std::vector<std::size_t> leaving;                  // owned indices sent away
    std::vector<ParticleRecord<Dim>> arriving;         // become owned here
    std::vector<ContactHistoryRecord> arrivingHistory; // their contacts
};

template <int Dim>
class DomainExchange
{
public:
    virtual ~DomainExchange() = default;

    // True on every process if local is true on any.
    virtual bool any(bool local) = 0;
    // The smallest value over processes.
    virtual double minimum(double local) = 0;

    // At a rebuild, ghosts removed, owned positions wrapped: the owned
    // particles that leave (System::particleRecord gives their data,
    // history the contacts, keyed by id, of this process's pair list)
    // and those arriving from other processes. The System checks nothing
    // global: counting is the exchange's duty (no particle may be lost).
    virtual void migrate(const System<Dim>& system,
                         const std::vector<ContactHistoryRecord>& history,
                         Migration<Dim>& migration) = 0;

    // After migrate: the ghosts this process needs with their current
    // state. The exchange remembers which owned particles it sent where
    // (indices are stable until the next rebuild) for updateGhosts.
    virtual void makeGhosts(const System<Dim>& system, std::vector<GhostParticle<Dim>>& ghosts) = 0;

    // Every substep without a rebuild: the current states of the ghosts,
    // in the order makeGhosts gave them (ghosts.size() is ghostCount()).
    virtual void updateGhosts(const System<Dim>& system, std::vector<GhostState<Dim>>& ghosts) = 0;

    // Every substep: any(local), the rebuild decision, and when it is
    // false the ghosts' current states as updateGhosts gives them. An
    // exchange may send both in one round of messages (one
    // synchronisation per substep instead of two); ghosts is filled only
    // when the result is false. The default makes the two calls.
    virtual bool anyElseUpdateGhosts(bool local, const System<Dim>& system,
                                     std::vector<GhostState<Dim>>& ghosts)
    {
        if (any(local)) return true;
        updateGhosts(system, ghosts);
        return false;
    }
};

} // namespace slurry::dem
