// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the contact force loops (see ForceKernel.hpp).

#include "slurryDem/system/ForceKernel.hpp"

#include "slurryDem/contact/ContactLaw.hpp"
#include "slurryDem/contact/PlanarPairs.hpp"

#include <cmath>
#include <optional>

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
        // The 2D law runs in vector lanes (PlanarPairs.hpp)
        std::optional<HeldFloatingPointTraps> held;
        if constexpr (Dim == 2) held.emplace();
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
    static constexpr bool keepsHistory = decltype(Law::tangential)::keepsHistory;

    // Pairs are visited in batches of up to batchSlots listed slots, across
    // rows, in three passes: gather the pairs in reach, evaluate the law on
    // them (independent of each other, so the evaluations overlap), and add
    // the forces in the list's order. The sums are those of one pass row by
    // row, bitwise: each row's own sum is added when the row ends, and a row
    // longer than a batch carries its sum on to the next.
    static constexpr std::size_t batchSlots = PlanarPairs::capacity;

    // The scalar law on a batch of pairs
    void evaluatePairs(const ForceContext<Dim>& context, std::size_t m, const Index* pairI,
                       const Index* pairJ, const Index* pairK, const Vec<Dim>* separation,
                       const double* distance2Of, Vec<Dim>* total, Spin<Dim>* twist) const
    {
        const Particles<Dim>& p = context.particles;
        const double* radius = p.radius.data();
        const double* inverseMass = p.inverseMass.data();
        const Vec<Dim>* v = p.velocity.data();
        const Spin<Dim>* omega = p.angularVelocity.data();
        auto* history = context.neighbours.pairHistory.data();
        for (std::size_t b = 0; b < m; ++b) {
            const Index pi = pairI[b], j = pairJ[b];
            const double ai = radius[pi], aj = radius[j];
            const double distance = std::sqrt(distance2Of[b]);
            ContactState<Dim> c;
            c.normal = separation[b] * (1.0 / distance);
            c.gap = distance - ai - aj;
            // omega_i x (a_i n) + omega_j x (a_j n) = (a_i omega_i + a_j omega_j) x n
            const Spin<Dim> rolling = ai * omega[pi] + aj * omega[j];
            c.relativeVelocity = v[pi] - v[j] - spinCross(rolling, c.normal);
            // m* = 1/(1/m_i + 1/m_j) and R* = a_i a_j/(a_i + a_j) from one division.
            const double inverseMassSum = inverseMass[pi] + inverseMass[j];
            const double radiusSum = ai + aj;
            const double both = 1.0 / (inverseMassSum * radiusSum);
            c.effectiveMass = radiusSum * both;
            c.effectiveRadius = ai * aj * inverseMassSum * both;
            // Exactly effectiveRadius with the mix 0 (the default); only
            // the lubrication part reads it
            if constexpr (lubricated)
                c.lubricationRadius =
                    c.effectiveRadius + pairLubricationMix_ * (0.5 * radiusSum - c.effectiveRadius);
            c.roughnessGap = 0.5 * context.roughnessRatio * (ai + aj);
            const ContactForce<Dim> f = law_(c, context.dt, history[pairK[b]]);
            total[b] = f.total;
            // Lever arms -a_i n (on i) and +a_j n with force -F_t (on j):
            // both torques are -a (n x F_t).
            twist[b] = leverCross(c.normal, f.tangential);
        }
    }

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

        // The pairs in reach of one batch, and the rows that end in it
        Index pairI[batchSlots], pairJ[batchSlots], pairK[batchSlots];
        Vec<Dim> separation[batchSlots];
        double distance2Of[batchSlots];
        Vec<Dim> total[batchSlots];
        Spin<Dim> twist[batchSlots];
        Index endedRow[batchSlots];
        std::size_t endedAfter[batchSlots];

        // The next row with slots to visit
        std::size_t i = 0;
        const auto nextRow = [&] {
            while (i < n && (rowStart[i] == rowStart[i + 1] || (frozen && frozen[i]))) ++i;
        };
        nextRow();
        Index s = i < n ? rowStart[i] : 0;
        // The open row's own sums (carried over when it spans batches)
        Vec<Dim> forceI = Vec<Dim>::Zero();
        Spin<Dim> torqueI = SpinTraits<Dim>::zero();
        while (i < n) {
            // Gather
            std::size_t m = 0, ended = 0;
            for (std::size_t visited = 0; visited < batchSlots && i < n; ++visited) {
                const Index k = Active ? slot[s] : s;
                const Index j = partner[k];
                Vec<Dim> d = x[i] - x[j];
                if (periodic) d = box.minimumImage(d);
                const double distance2 = d.squaredNorm();
                const double reachIJ = reach[i] + reach[j];
                if (distance2 < reachIJ * reachIJ) {
                    pairI[m] = static_cast<Index>(i);
                    pairJ[m] = j;
                    pairK[m] = k;
                    separation[m] = d;
                    distance2Of[m] = distance2;
                    ++m;
                } else {
                    history[k] = TangentialHistoryTraits<Dim>::zero();
                }
                if (++s == rowStart[i + 1]) {
                    endedRow[ended] = static_cast<Index>(i);
                    endedAfter[ended++] = m;
                    ++i;
                    nextRow();
                    if (i < n) s = rowStart[i];
                }
            }
            // Evaluate: 2D in vector lanes, 3D with the scalar law
            if constexpr (Dim == 2) {
                PlanarPairs batch; // on the stack, filled up to m
                for (std::size_t b = 0; b < m; ++b) {
                    const Index pi = pairI[b], j = pairJ[b];
                    batch.dx[b] = separation[b].x();
                    batch.dy[b] = separation[b].y();
                    batch.distance2[b] = distance2Of[b];
                    batch.ai[b] = radius[pi];
                    batch.aj[b] = radius[j];
                    batch.dvx[b] = v[pi].x() - v[j].x();
                    batch.dvy[b] = v[pi].y() - v[j].y();
                    batch.rolling[b] = radius[pi] * omega[pi] + radius[j] * omega[j];
                    batch.inverseMassSum[b] = inverseMass[pi] + inverseMass[j];
                    if constexpr (keepsHistory) batch.history[b] = history[pairK[b]];
                }
                evaluatePlanarPairs(law_, pairLubricationMix_, context.dt, context.roughnessRatio,
                                    batch, m);
                for (std::size_t b = 0; b < m; ++b) {
                    total[b] = Vec<Dim>(batch.fx[b], batch.fy[b]);
                    twist[b] = batch.twist[b];
                    if constexpr (keepsHistory) history[pairK[b]] = batch.history[b];
                }
            } else {
                evaluatePairs(context, m, pairI, pairJ, pairK, separation, distance2Of, total,
                              twist);
            }
            // Add, in the list's order
            std::size_t e = 0;
            for (std::size_t b = 0;; ++b) {
                for (; e < ended && endedAfter[e] == b; ++e) {
                    force[endedRow[e]] += forceI;
                    torque[endedRow[e]] += torqueI;
                    forceI = Vec<Dim>::Zero();
                    torqueI = SpinTraits<Dim>::zero();
                }
                if (b == m) break;
                const Index j = pairJ[b];
                forceI += total[b];
                force[j] -= total[b];
                torqueI -= radius[pairI[b]] * twist[b];
                torque[j] -= radius[j] * twist[b];
            }
        }
    }

    // The scalar law on a batch of wall pairs, its forces added in order
    void evaluateWalls(ForceContext<Dim>& context, std::size_t m, const Index* pairI,
                       const std::size_t* pairK, const Vec<Dim>* separation,
                       const double* distance2Of) const
    {
        Particles<Dim>& p = context.particles;
        NeighbourList<Dim>& list = context.neighbours;
        for (std::size_t b = 0; b < m; ++b) {
            const Index i = pairI[b];
            const double ai = p.radius[i];
            const double distance = std::sqrt(distance2Of[b]);
            ContactState<Dim> c;
            c.normal = separation[b] / distance;
            c.gap = distance - ai;
            c.relativeVelocity = p.velocity[i] - spinCross(p.angularVelocity[i], ai * c.normal);
            // Read by the normal part only, in contact: no division otherwise
            c.effectiveMass = c.gap < 0.0 ? 1.0 / p.inverseMass[i] : 0.0;
            c.effectiveRadius = ai;
            if constexpr (lubricated) c.lubricationRadius = ai;
            c.roughnessGap = context.roughnessRatio * ai;
            const ContactForce<Dim> f = law_(c, context.dt, list.wallHistory[pairK[b]]);
            p.force[i] += f.total;
            p.torque[i] += leverCross(Vec<Dim>(-ai * c.normal), f.tangential);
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
        // As the pairs: in batches, gathered in order (the closest points
        // and the shared vertices), evaluated, then added in order
        Index pairI[batchSlots];
        std::size_t pairK[batchSlots];
        Vec<Dim> separation[batchSlots];
        double distance2Of[batchSlots];
        for (std::size_t s = 0; s < pairs;) {
            std::size_t m = 0;
            for (; s < pairs && m < batchSlots; ++s) {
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
                pairI[m] = i;
                pairK[m] = k;
                separation[m] = d;
                distance2Of[m++] = distance2;
            }
            // As the pairs: vector lanes in 2D, the scalar law in 3D
            if constexpr (Dim == 2) {
                PlanarWallPairs batch; // on the stack, filled up to m
                for (std::size_t b = 0; b < m; ++b) {
                    const Index i = pairI[b];
                    batch.dx[b] = separation[b].x();
                    batch.dy[b] = separation[b].y();
                    batch.distance2[b] = distance2Of[b];
                    batch.a[b] = p.radius[i];
                    batch.vx[b] = p.velocity[i].x();
                    batch.vy[b] = p.velocity[i].y();
                    batch.omega[b] = p.angularVelocity[i];
                    batch.inverseMass[b] = p.inverseMass[i];
                    if constexpr (keepsHistory) batch.history[b] = list.wallHistory[pairK[b]];
                }
                evaluatePlanarWallPairs(law_, context.dt, context.roughnessRatio, batch, m);
                for (std::size_t b = 0; b < m; ++b) {
                    const Index i = pairI[b];
                    p.force[i] += Vec<Dim>(batch.fx[b], batch.fy[b]);
                    p.torque[i] += batch.torque[b];
                    if constexpr (keepsHistory) list.wallHistory[pairK[b]] = batch.history[b];
                }
            } else {
                evaluateWalls(context, m, pairI, pairK, separation, distance2Of);
            }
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
