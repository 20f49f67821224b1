// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: one contact law composed of a normal, a tangential
// and a lubrication part. The force loops are compiled once per composition
// (templates), so the parts inline into the hot loop; the same law serves
// particle-particle and particle-wall contacts.

#pragma once

#include "slurryDem/contact/Lubrication.hpp"
#include "slurryDem/contact/NormalForce.hpp"
#include "slurryDem/contact/TangentialForce.hpp"

namespace slurry::dem {

// One contact as seen by the law.
template <int Dim>
struct ContactState
{
    Vec<Dim> normal;           // unit, from the partner towards particle i
    double gap;                // between real surfaces, < 0 when overlapping
    Vec<Dim> relativeVelocity; // of i's contact point relative to the partner's
    double effectiveMass;      // m_i m_j / (m_i + m_j), m_i against a wall
    double effectiveRadius;    // a_i a_j / (a_i + a_j), a_i against a wall
    double lubricationRadius;  // a of the squeeze force: effectiveRadius, or
                               // the pair's mean radius (lubricationRadius grain)
    double roughnessGap;       // h_min floor of the lubrication part
};

template <int Dim>
struct ContactForce
{
    Vec<Dim> total;      // force on particle i
    Vec<Dim> tangential; // its tangential part (gives the torques)
};

template <class Normal, class Tangential, class Lubrication>
struct ContactLaw
{
    Normal normal;
    Tangential tangential;
    Lubrication lubrication;

    template <int Dim>
    SLURRY_DEM_INLINE ContactForce<Dim> operator()(const ContactState<Dim>& c, double dt,
                                                   TangentialHistory<Dim>& history) const
    {
        const double normalSpeed = c.relativeVelocity.dot(c.normal);
        const double approachSpeed = -normalSpeed;
        double normalForce = 0.0;
        Vec<Dim> tangentialForce = Vec<Dim>::Zero();
        if (c.gap < 0.0) {
            const NormalResponse r =
                normal(-c.gap, approachSpeed, c.effectiveMass, c.effectiveRadius);
            normalForce = r.force;
            if constexpr (Tangential::keepsHistory) {
                const Vec<Dim> slip = c.relativeVelocity - normalSpeed * c.normal;
                // The Coulomb cap uses the elastic force only: the fluid film
                // carries no friction.
                tangentialForce = tangential.template operator()<Dim>(
                    history, c.normal, slip, dt, r.tangentialStiffness, r.tangentialDamping,
                    normalForce);
            }
        } else if constexpr (Tangential::keepsHistory) {
            history = TangentialHistoryTraits<Dim>::zero(); // contact broken
        }
        if constexpr (Lubrication::active) {
            const double minimumGap =
                lubrication.minimumGap(c.roughnessGap, std::abs(approachSpeed), c.effectiveRadius);
            normalForce += lubrication(c.gap, approachSpeed, c.lubricationRadius, minimumGap);
        }
        return {normalForce * c.normal + tangentialForce, tangentialForce};
    }
};

} // namespace slurry::dem
