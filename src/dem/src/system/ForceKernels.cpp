// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the contact force loops (see ForceKernel.hpp).

#include "slurryDem/system/ForceKernel.hpp"

#include "slurryDem/contact/ContactLaw.hpp"

#include <cmath>

namespace slurry::dem {

namespace {

template <int Dim, class Law>
class ComposedForceKernel final : public ForceKernel<Dim>
{
public:
    // pairLubricationMix: 0 gives the pair squeeze force the reduced radius,
    // 1 the pair's mean radius (ContactSettings::lubricationRadius)
    ComposedForceKernel(const Law& law, double pairLubricationMix)
        : law_(law), pairLubricationMix_(pairLubricationMix)
    {}

    bool usesApparentRadius() const override { return decltype(Law::lubrication)::active; }

    void addContactForces(ForceContext<Dim>& context) const override
    {
        if (context.active) {
            addPairForces<true>(context);
            if (!context.walls.empty()) addWallForces<true>(context);
        } else {
            addPairForces<false>(context);
            if (!context.walls.empty()) addWallForces<false>(context);
        }
    }

private:
    Law law_;
    double pairLubricationMix_;
    static constexpr bool lubricated = decltype(Law::lubrication)::active;

    // Active: the list's active slots only (the same pairs in the same
    // order, less some out of reach)
    template <bool Active>
    void addPairForces(ForceContext<Dim>& context) const
    {
        Particles<Dim>& p = context.particles;
        NeighbourList<Dim>& list = context.neighbours;
        const PeriodicBox<Dim>& box = context.box;
        const bool periodic = box.anyPeriodic();
        const std::size_t n = p.size();
        const double* radius = p.radius.data();
        const double* reach = lubricated ? p.apparentRadius.data() : p.radius.data();
        const double* inverseMass = p.inverseMass.data();
        const Vec<Dim>* x = p.position.data();
        const Vec<Dim>* v = p.velocity.data();
        const Spin<Dim>* omega = p.angularVelocity.data();
        Vec<Dim>* force = p.force.data();
        Spin<Dim>* torque = p.torque.data();
        const Index* partner = list.pairPartner.data();
        auto* history = list.pairHistory.data();
        const Index* rowStart = Active ? list.activeStart.data() : list.pairStart.data();
        const Index* slot = list.activeSlot.data();

        const char* frozen = context.frozen;
        for (std::size_t i = 0; i < n; ++i) {
            const Index begin = rowStart[i], end = rowStart[i + 1];
            if (begin == end || (frozen && frozen[i])) continue;
            // Particle i's data in locals: the stores to particle j's force
            // could otherwise alias them and force reloads.
            const Vec<Dim> xi = x[i], vi = v[i];
            const Spin<Dim> omegaI = omega[i];
            const double ai = radius[i], reachI = reach[i], inverseMassI = inverseMass[i];
            Vec<Dim> forceI = Vec<Dim>::Zero();
            Spin<Dim> torqueI = SpinTraits<Dim>::zero();
            for (Index s = begin; s < end; ++s) {
                const Index k = Active ? slot[s] : s;
                const Index j = partner[k];
                Vec<Dim> d = xi - x[j];
                if (periodic) d = box.minimumImage(d);
                const double distance2 = d.squaredNorm();
                const double reachIJ = reachI + reach[j];
                if (distance2 >= reachIJ * reachIJ) {
                    history[k] = TangentialHistoryTraits<Dim>::zero();
                    continue;
                }
                const double aj = radius[j];
                const double distance = std::sqrt(distance2);
                ContactState<Dim> c;
                c.normal = d * (1.0 / distance);
                c.gap = distance - ai - aj;
                // omega_i x (a_i n) + omega_j x (a_j n) = (a_i omega_i + a_j omega_j) x n
                const Spin<Dim> rolling = ai * omegaI + aj * omega[j];
                c.relativeVelocity = vi - v[j] - spinCross(rolling, c.normal);
                // m* = 1/(1/m_i + 1/m_j) and R* = a_i a_j/(a_i + a_j) from one division.
                const double inverseMassSum = inverseMassI + inverseMass[j];
                const double radiusSum = ai + aj;
                const double both = 1.0 / (inverseMassSum * radiusSum);
                c.effectiveMass = radiusSum * both;
                c.effectiveRadius = ai * aj * inverseMassSum * both;
                // Exactly effectiveRadius with the mix 0 (the default); only
                // the lubrication part reads it
                if constexpr (lubricated)
                    c.lubricationRadius =
                        c.effectiveRadius +
                        pairLubricationMix_ * (0.5 * radiusSum - c.effectiveRadius);
                c.roughnessGap = 0.5 * context.roughnessRatio * (ai + aj);
                const ContactForce<Dim> f = law_(c, context.dt, history[k]);
                forceI += f.total;
                force[j] -= f.total;
                // Lever arms -a_i n (on i) and +a_j n with force -F_t (on j):
                // both torques are -a (n x F_t).
                const Spin<Dim> twist = leverCross(c.normal, f.tangential);
                torqueI -= ai * twist;
                torque[j] -= aj * twist;
            }
            force[i] += forceI;
            torque[i] += torqueI;
        }
    }

    template <bool Active>
    void addWallForces(ForceContext<Dim>& context) const
    {
        Particles<Dim>& p = context.particles;
        NeighbourList<Dim>& list = context.neighbours;
        const std::size_t pairs = Active ? list.activeWallSlot.size() : list.wallParticle.size();
        const Index* slot = list.activeWallSlot.data();
        // Between list builds particles drift past a periodic seam
        // unwrapped: walls (not imaged across seams) see them wrapped
        const bool periodic = context.box.anyPeriodic();
        // Contact points already used by this particle: a particle touching
        // the shared vertex or edge of two wall pieces feels one contact.
        constexpr int remembered = 8;
        Vec<Dim> usedPoint[remembered];
        int used = 0;
        Index previousParticle = NeighbourList<Dim>::invalidIndex;
        const char* frozen = context.frozen;
        for (std::size_t s = 0; s < pairs; ++s) {
            const std::size_t k = Active ? slot[s] : s;
            const Index i = list.wallParticle[k];
            if (frozen && frozen[i]) continue;
            if (i != previousParticle) {
                used = 0;
                previousParticle = i;
            }
            Vec<Dim> xi = p.position[i];
            if (periodic) context.box.wrap(xi);
            const double ai = p.radius[i];
            const double reach = lubricated ? p.apparentRadius[i] : ai;
            const Vec<Dim> q = closestPoint(context.walls[list.wallIndex[k]], xi);
            const Vec<Dim> d = xi - q;
            const double distance2 = d.squaredNorm();
            bool duplicate = false;
            for (int u = 0; u < used; ++u)
                duplicate = duplicate || (usedPoint[u] - q).squaredNorm() < 1e-18 * ai * ai;
            if (distance2 >= reach * reach || distance2 == 0.0 || duplicate) {
                list.wallHistory[k] = TangentialHistoryTraits<Dim>::zero();
                continue;
            }
            if (used < remembered) usedPoint[used++] = q;
            const double distance = std::sqrt(distance2);
            ContactState<Dim> c;
            c.normal = d / distance;
            c.gap = distance - ai;
            c.relativeVelocity = p.velocity[i] - spinCross(p.angularVelocity[i], ai * c.normal);
            // Read by the normal part only, in contact: no division otherwise
            c.effectiveMass = c.gap < 0.0 ? 1.0 / p.inverseMass[i] : 0.0;
            c.effectiveRadius = ai;
            if constexpr (lubricated) c.lubricationRadius = ai;
            c.roughnessGap = context.roughnessRatio * ai;
            const ContactForce<Dim> f = law_(c, context.dt, list.wallHistory[k]);
            p.force[i] += f.total;
            p.torque[i] += leverCross(Vec<Dim>(-ai * c.normal), f.tangential);
        }
    }
};

// Composition, one part at a time: each level picks one part and passes the
// choice on, so adding a part adds one branch, not a list of combinations.
template <int Dim, class Normal, class Tangential>
std::unique_ptr<ForceKernel<Dim>> withLubrication(const ContactSettings& s, double viscosity,
                                                  const Normal& normal,
                                                  const Tangential& tangential)
{
    if (s.lubrication) {
        using Law = ContactLaw<Normal, Tangential, ApparentRadiusLubrication>;
        return std::make_unique<ComposedForceKernel<Dim, Law>>(
            Law{normal, tangential, makeLubrication(s, viscosity)},
            s.lubricationRadius == LubricationRadius::grain ? 1.0 : 0.0);
    }
    using Law = ContactLaw<Normal, Tangential, NoLubrication>;
    return std::make_unique<ComposedForceKernel<Dim, Law>>(Law{normal, tangential, {}}, 0.0);
}

template <int Dim, class Normal>
std::unique_ptr<ForceKernel<Dim>> withTangential(const ContactSettings& s, double viscosity,
                                                 const Normal& normal)
{
    if (s.tangentialModel == TangentialModel::coulombSpring)
        return withLubrication<Dim>(s, viscosity, normal, CoulombSpring{s.frictionCoefficient});
    return withLubrication<Dim>(s, viscosity, normal, NoFriction{});
}

} // namespace

template <int Dim>
std::unique_ptr<ForceKernel<Dim>> makeForceKernel(const ContactSettings& settings, double viscosity)
{
    if (settings.normalModel == NormalModel::hertz)
        return withTangential<Dim>(settings, viscosity, makeHertzNormal(settings));
    return withTangential<Dim>(settings, viscosity, makeLinearNormal(settings));
}

template std::unique_ptr<ForceKernel<2>> makeForceKernel<2>(const ContactSettings&, double);
template std::unique_ptr<ForceKernel<3>> makeForceKernel<3>(const ContactSettings&, double);

} // namespace slurry::dem
