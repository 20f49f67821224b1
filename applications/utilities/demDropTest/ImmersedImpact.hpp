// SPDX-License-Identifier: GPL-3.0-or-later
// demDropTest: one head-on impact of a sphere on a plane wall in a still
// fluid, simulated by slurryDem (3D, one particle, no gravity, no drag).
//
// The sphere starts just outside the lubrication reach (centre at
// 1.001 x the apparent radius from the wall) moving at the impact speed v
// towards the wall. Outside the reach no force acts, so v is the speed at
// which the sphere enters the lubrication range; the rebound speed is the
// speed at which it leaves the range again (it is constant from there on).
// e = rebound speed / impact speed. An impact ends:
//  - rebound: the centre passes its starting height moving away;
//  - film: approaching off contact, the squeeze force can no longer be
//    overcome before the surfaces touch (e = 0, never touched);
//  - captured: moving away off contact, the squeeze force would stop the
//    sphere before it leaves the reach, or the squeeze held at h_min
//    overdamps the contact so the overlap only creeps back (e = 0, touched).
// The last two use the exact off-contact solution of m dv/dt = -c v /
// max(h, h_min) (c = 6 pi mu a^2): the velocity lost between gaps h1 and h2
// (both >= h_min) is (c/m) |ln(h2/h1)|, and below h_min (c/m) dh/h_min;
// otherwise the velocity would only decay exponentially, never reaching zero.

#pragma once

#include "DropTestParameters.hpp"

#include <string>

namespace slurry::dropTest {

enum class Outcome { rebound, film, captured };

std::string outcomeName(Outcome outcome);

struct ImpactResult
{
    double restitution = 0.0; // rebound speed / impact speed (0 unless rebound)
    Outcome outcome = Outcome::rebound;
    double maximumOverlap = 0.0; // largest overlap with the wall / radius
    int contacts = 0;            // periods of overlap begun
    long steps = 0;
};

// Stokes number of the sphere hitting the wall at speed v.
double stokesNumber(const DropTestParameters& p, double speed);
// The impact speed giving Stokes number St.
double impactSpeed(const DropTestParameters& p, double stokes);

// One impact at speed v, with the lubrication contact model or dry.
// Throws std::runtime_error if it has not ended after 2e7 steps.
ImpactResult simulateImpact(const DropTestParameters& p, double speed, bool lubrication);

} // namespace slurry::dropTest
