// SPDX-License-Identifier: GPL-3.0-or-later
// The 2D pair law in batches (evaluatePlanarPairs): bitwise the scalar
// ContactLaw for every composition, in and out of contact, sticking and
// sliding, with the roughness gap and the elastohydrodynamic film; and the
// 2D force loop, whose rows can span batches, against a sum over all pairs.

#include "slurryDem/contact/ContactLaw.hpp"
#include "slurryDem/contact/ContactSettings.hpp"
#include "slurryDem/contact/PlanarPairs.hpp"
#include "slurryDem/neighbours/NeighbourList.hpp"
#include "slurryDem/system/ForceKernel.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstring>
#include <random>

using namespace slurry::dem;

namespace {

constexpr double a = 3.0e-4, density = 2650.0, viscosity = 1.0e-3, dt = 1.0e-6;

bool sameBits(double x, double y)
{
    return std::memcmp(&x, &y, sizeof x) == 0;
}

ContactSettings settings()
{
    ContactSettings s;
    s.normalStiffness = 2.0e3;
    s.restitution = 0.6;
    s.frictionCoefficient = 0.3;
    s.roughnessRatio = 1.0e-5; // a gap floor of 3 nm: the film is thicker at 30 m/s
    s.elastohydrodynamicGap = true;
    return s;
}

// The main job's composition: linear, Coulomb friction, lubrication
struct MainComposition
{
    ContactSettings settings = lubricatedSettings();
    std::unique_ptr<ForceKernel<2>> kernel = makeForceKernel<2>(settings, viscosity);
    ContactLaw<LinearNormal, CoulombSpring, ApparentRadiusLubrication> law{
        makeLinearNormal(settings), CoulombSpring{settings.frictionCoefficient},
        makeLubrication(settings, viscosity)};

    static ContactSettings lubricatedSettings()
    {
        ContactSettings s = ::settings();
        s.lubrication = true;
        s.tangentialModel = TangentialModel::coulombSpring;
        return s;
    }
};

// A grain of the given radius, velocity and spin appended to p
void addGrain(Particles<2>& p, const Vec2& x, const Vec2& v, double radius, double omega)
{
    const double mass = density * 4.0 / 3.0 * 3.14159 * radius * radius * radius;
    p.id.push_back(p.id.size());
    p.radius.push_back(radius);
    p.apparentRadius.push_back(1.05 * radius);
    p.inverseMass.push_back(1.0 / mass);
    p.inverseInertia.push_back(1.0 / (0.4 * mass * radius * radius));
    p.position.push_back(x);
    p.velocity.push_back(v);
    p.force.push_back(Vec2::Zero());
    p.angularVelocity.push_back(omega);
    p.torque.push_back(0.0);
}

// One random pair of grains near contact: separation, radii, velocities
struct Pair
{
    double dx, dy, ai, aj, vx, vy, rolling, inverseMassSum, history;
};

std::vector<Pair> randomPairs(std::size_t count)
{
    std::mt19937_64 random(7u);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Pair> pairs;
    for (std::size_t k = 0; k < count; ++k) {
        Pair p;
        p.ai = a * (1.0 + 0.3 * u(random));
        p.aj = a * (1.0 + 0.3 * u(random));
        // From 5 % overlap to a 5 % gap, in any direction
        const double distance = (p.ai + p.aj) * (1.0 + 0.05 * u(random));
        const double angle = 3.14159 * u(random);
        p.dx = distance * std::cos(angle);
        p.dy = distance * std::sin(angle);
        // Up to 30 m/s every 10th pair: there the film is the thicker gap
        const double speed = k % 10 == 0 ? 30.0 : 0.03;
        p.vx = speed * u(random);
        p.vy = speed * u(random);
        p.rolling = 2.0 * a * 100.0 * u(random);
        const double mi = density * 4.0 / 3.0 * 3.14159 * p.ai * p.ai * p.ai;
        const double mj = density * 4.0 / 3.0 * 3.14159 * p.aj * p.aj * p.aj;
        p.inverseMassSum = 1.0 / mi + 1.0 / mj;
        // Stretches from none to well past the Coulomb limit (sliding)
        p.history = k % 3 == 0 ? 0.0 : 1.0e-4 * a * u(random) * (k % 7 == 0 ? 100.0 : 1.0);
        pairs.push_back(p);
    }
    return pairs;
}

// What the scalar law gives: the contact state as the force loop builds it
struct Result
{
    double fx, fy, twist, history;
    bool contact, film;
};

template <class Law>
Result scalarLaw(const Law& law, double mix, double roughnessRatio, const Pair& p)
{
    const Vec2 d(p.dx, p.dy);
    const double distance = std::sqrt(d.squaredNorm());
    ContactState<2> c;
    c.normal = d * (1.0 / distance);
    c.gap = distance - p.ai - p.aj;
    c.relativeVelocity = Vec2(p.vx, p.vy) - spinCross(p.rolling, c.normal);
    const double radiusSum = p.ai + p.aj;
    const double both = 1.0 / (p.inverseMassSum * radiusSum);
    c.effectiveMass = radiusSum * both;
    c.effectiveRadius = p.ai * p.aj * p.inverseMassSum * both;
    c.lubricationRadius = c.effectiveRadius + mix * (0.5 * radiusSum - c.effectiveRadius);
    c.roughnessGap = 0.5 * roughnessRatio * (p.ai + p.aj);
    double history = p.history;
    const ContactForce<2> f = law(c, dt, history);
    const double approach = -c.relativeVelocity.dot(c.normal);
    const bool film = decltype(Law::lubrication)::active &&
                      law.lubrication.minimumGap(c.roughnessGap, std::abs(approach),
                                                 c.effectiveRadius) != c.roughnessGap;
    return {f.total.x(), f.total.y(), leverCross(c.normal, f.tangential),
            history,     c.gap < 0.0, film};
}

template <class Law>
void expectBitwiseTheScalarLaw(const Law& law, double mix, const char* name)
{
    SCOPED_TRACE(name);
    const ContactSettings s = settings();
    const std::vector<Pair> pairs = randomPairs(3 * PlanarPairs::capacity + 17);
    std::size_t contacts = 0, apart = 0, films = 0;
    PlanarPairs batch;
    for (std::size_t first = 0; first < pairs.size(); first += PlanarPairs::capacity) {
        const std::size_t m = std::min(PlanarPairs::capacity, pairs.size() - first);
        for (std::size_t b = 0; b < m; ++b) {
            const Pair& p = pairs[first + b];
            batch.dx[b] = p.dx;
            batch.dy[b] = p.dy;
            batch.distance2[b] = Vec2(p.dx, p.dy).squaredNorm();
            batch.ai[b] = p.ai;
            batch.aj[b] = p.aj;
            batch.dvx[b] = p.vx;
            batch.dvy[b] = p.vy;
            batch.rolling[b] = p.rolling;
            batch.inverseMassSum[b] = p.inverseMassSum;
            batch.history[b] = p.history;
        }
        {
            const HeldFloatingPointTraps held;
            evaluatePlanarPairs(law, mix, dt, s.roughnessRatio, batch, m);
        }
        for (std::size_t b = 0; b < m; ++b) {
            const Result r = scalarLaw(law, mix, s.roughnessRatio, pairs[first + b]);
            EXPECT_TRUE(sameBits(batch.fx[b], r.fx))
                << "pair " << first + b << ": " << batch.fx[b] << " against " << r.fx;
            EXPECT_TRUE(sameBits(batch.fy[b], r.fy)) << "pair " << first + b;
            EXPECT_TRUE(sameBits(batch.twist[b], r.twist)) << "pair " << first + b;
            if (decltype(Law::tangential)::keepsHistory) {
                EXPECT_TRUE(sameBits(batch.history[b], r.history)) << "pair " << first + b;
            }
            contacts += r.contact;
            apart += !r.contact;
            films += r.film;
        }
    }
    // The cases the test is for are all there
    EXPECT_GT(contacts, 50u);
    EXPECT_GT(apart, 50u);
    if (decltype(Law::lubrication)::active) {
        EXPECT_GT(films, 5u);
    }
}

template <class Normal>
void expectEveryCompositionBitwise(const Normal& normal, const char* name)
{
    const ContactSettings s = settings();
    const ApparentRadiusLubrication lubrication = makeLubrication(s, viscosity);
    const CoulombSpring friction{s.frictionCoefficient};
    const std::string n(name);
    expectBitwiseTheScalarLaw(
        ContactLaw<Normal, CoulombSpring, ApparentRadiusLubrication>{normal, friction, lubrication},
        0.0, (n + ", friction, lubrication (reduced radius)").c_str());
    expectBitwiseTheScalarLaw(
        ContactLaw<Normal, CoulombSpring, ApparentRadiusLubrication>{normal, friction, lubrication},
        1.0, (n + ", friction, lubrication (grain radius)").c_str());
    expectBitwiseTheScalarLaw(
        ContactLaw<Normal, CoulombSpring, NoLubrication>{normal, friction, {}}, 0.0,
        (n + ", friction").c_str());
    expectBitwiseTheScalarLaw(
        ContactLaw<Normal, NoFriction, ApparentRadiusLubrication>{normal, {}, lubrication}, 0.0,
        (n + ", lubrication").c_str());
    expectBitwiseTheScalarLaw(ContactLaw<Normal, NoFriction, NoLubrication>{normal, {}, {}}, 0.0,
                              (n + " alone").c_str());
}

} // namespace

TEST(PlanarPairs, everyCompositionIsBitwiseTheScalarLaw)
{
    expectEveryCompositionBitwise(makeLinearNormal(settings()), "linear");
    expectEveryCompositionBitwise(makeHertzNormal(settings()), "Hertz");
}

TEST(PlanarPairs, slidingContactsAreAmongTheCases)
{
    // The Coulomb cap's branch: some random pairs slide, others stick
    const ContactSettings s = settings();
    const LinearNormal normal = makeLinearNormal(s);
    const CoulombSpring friction{s.frictionCoefficient};
    std::size_t sliding = 0, sticking = 0;
    for (const Pair& p : randomPairs(3 * PlanarPairs::capacity + 17)) {
        const Vec2 d(p.dx, p.dy);
        const double distance = d.norm();
        if (distance >= p.ai + p.aj) continue;
        const Vec2 n = d / distance;
        const Vec2 relative = Vec2(p.vx, p.vy) - spinCross(p.rolling, n);
        const double overlap = p.ai + p.aj - distance;
        const NormalResponse r = normal(overlap, -relative.dot(n), 1.0 / p.inverseMassSum, a);
        const Vec2 t(-n.y(), n.x());
        const double slip = (relative - relative.dot(n) * n).dot(t);
        const double trial =
            -r.tangentialStiffness * (p.history + slip * dt) - r.tangentialDamping * slip;
        (std::abs(trial) > friction.frictionCoefficient * std::max(r.force, 0.0) ? sliding
                                                                                 : sticking)++;
    }
    EXPECT_GT(sliding, 10u);
    EXPECT_GT(sticking, 10u);
}

TEST(PlanarPairs, forceLoopRowsLongerThanABatchSumAsEveryPair)
{
    // One grain of 12 radii ringed by 150 small ones, all in reach of it:
    // its row of the list spans three batches. The forces, torques and
    // stretches of the loop against the scalar law summed over every
    // pair, within 1e-12 of the largest (the order of summation differs).
    const MainComposition main;
    const ContactSettings& s = main.settings;
    const auto& kernel = main.kernel;
    const auto& law = main.law;

    Particles<2> p;
    std::mt19937_64 random(3u);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto add = [&](const Vec2& x, double radius) {
        const double vx = 0.3 * u(random), vy = 0.3 * u(random), omega = 100.0 * u(random);
        addGrain(p, x, Vec2(vx, vy), radius, omega);
    };
    const double big = 12.0 * a;
    add(Vec2::Zero(), big);
    constexpr int ring = 150;
    for (int k = 0; k < ring; ++k) {
        const double angle = 2.0 * 3.14159265358979 * k / ring;
        const double small = 0.2 * a;
        const double distance = big + small * (1.0 + 0.04 * u(random));
        add(distance * Vec2(std::cos(angle), std::sin(angle)), small);
    }
    PeriodicBox<2> box;
    box.lower = Vec2::Constant(-20.0 * a);
    box.upper = Vec2::Constant(20.0 * a);
    const std::vector<Wall<2>> walls;
    NeighbourList<2> list;
    list.bin(p.position, box, 2.0 * 1.05 * big);
    list.build(p, p.apparentRadius, box, walls, 0.1 * a);
    std::size_t longest = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        longest = std::max<std::size_t>(longest, list.pairStart[i + 1] - list.pairStart[i]);
    ASSERT_GT(longest, 2 * PlanarPairs::capacity) << "the test needs a row spanning batches";
    // Some stretch to start from
    for (auto& h : list.pairHistory) h = 1.0e-5 * a * u(random);
    const std::vector<double> startHistory = list.pairHistory;

    ForceContext<2> context{p, list, walls, box, s.roughnessRatio, dt};
    kernel->addContactForces(context);

    std::vector<Vec2> force(p.size(), Vec2::Zero());
    std::vector<double> torque(p.size(), 0.0);
    double largest = 0.0;
    std::size_t inContact = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (Index slot = list.pairStart[i]; slot < list.pairStart[i + 1]; ++slot) {
            const Index j = list.pairPartner[slot];
            const Vec2 d = p.position[i] - p.position[j];
            const double reach = p.apparentRadius[i] + p.apparentRadius[j];
            double history = startHistory[slot];
            if (d.squaredNorm() >= reach * reach) {
                EXPECT_EQ(list.pairHistory[slot], 0.0);
                continue;
            }
            const Pair pair{d.x(),
                            d.y(),
                            p.radius[i],
                            p.radius[j],
                            p.velocity[i].x() - p.velocity[j].x(),
                            p.velocity[i].y() - p.velocity[j].y(),
                            p.radius[i] * p.angularVelocity[i] + p.radius[j] * p.angularVelocity[j],
                            p.inverseMass[i] + p.inverseMass[j],
                            history};
            const Result r = scalarLaw(law, 0.0, s.roughnessRatio, pair);
            inContact += r.contact;
            force[i] += Vec2(r.fx, r.fy);
            force[j] -= Vec2(r.fx, r.fy);
            torque[i] -= p.radius[i] * r.twist;
            torque[j] -= p.radius[j] * r.twist;
            largest = std::max(largest, std::hypot(r.fx, r.fy));
            EXPECT_TRUE(sameBits(list.pairHistory[slot], r.history)) << "slot " << slot;
        }
    EXPECT_GT(inContact, 20u);
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(p.force[i].x(), force[i].x(), 1e-12 * largest) << "grain " << i;
        EXPECT_NEAR(p.force[i].y(), force[i].y(), 1e-12 * largest) << "grain " << i;
        EXPECT_NEAR(p.torque[i], torque[i], 1e-12 * largest * big) << "grain " << i;
    }
}

namespace {

// Grains in a row above the plane y = 0, each with one wall pair: from 5 %
// overlap to beyond the apparent radius, at random velocities and spins;
// spacing 3 radii keeps them apart, 2 makes pairs in and out of contact
struct WallScene
{
    Particles<2> p;
    NeighbourList<2> list;
    std::vector<Wall<2>> walls{Wall<2>::plane(Vec2::Zero(), Vec2(0.0, 1.0))};
    PeriodicBox<2> box;

    WallScene(std::size_t count, double spacing)
    {
        std::mt19937_64 random(5u);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (std::size_t k = 0; k < count; ++k) {
            const double radius = a * (1.0 + 0.2 * u(random));
            const Vec2 x(spacing * a * k, radius * (1.0 + 0.06 * u(random)));
            const double speed = k % 10 == 0 ? 30.0 : 0.03;
            const double vx = speed * u(random), vy = speed * u(random);
            const double omega = 100.0 * u(random);
            addGrain(p, x, Vec2(vx, vy), radius, omega);
        }
        box.lower = Vec2(-10.0 * a, -10.0 * a);
        box.upper = Vec2(spacing * a * count + 10.0 * a, 10.0 * a);
        list.bin(p.position, box, 2.0 * 1.05 * 1.2 * a);
        list.build(p, p.apparentRadius, box, walls, 0.5 * a);
        for (auto& h : list.wallHistory) h = 1.0e-5 * a * u(random);
    }
};

} // namespace

TEST(PlanarPairs, wallPairsAreBitwiseTheScalarLaw)
{
    // The 2D force loop's wall pairs against the scalar law on the contact
    // state as the 3D loop builds it; one wall pair per grain, so each
    // force is one term and must agree to the bit
    const MainComposition main;
    const ContactSettings& s = main.settings;
    const auto& kernel = main.kernel;
    const auto& law = main.law;
    WallScene scene(3 * PlanarWallPairs::capacity + 5, 3.0);
    ASSERT_EQ(scene.list.wallParticle.size(), scene.p.size());
    const std::vector<double> startHistory = scene.list.wallHistory;
    ForceContext<2> context{scene.p, scene.list, scene.walls, scene.box, s.roughnessRatio, dt};
    kernel->addContactForces(context);
    std::size_t contacts = 0, films = 0, beyond = 0;
    for (std::size_t k = 0; k < scene.list.wallParticle.size(); ++k) {
        const Index i = scene.list.wallParticle[k];
        const double ai = scene.p.radius[i];
        const Vec2 d(0.0, scene.p.position[i].y());
        if (d.squaredNorm() >= scene.p.apparentRadius[i] * scene.p.apparentRadius[i]) {
            ++beyond;
            EXPECT_EQ(scene.p.force[i], Vec2::Zero());
            continue;
        }
        const double distance = std::sqrt(d.squaredNorm());
        ContactState<2> c;
        c.normal = d / distance;
        c.gap = distance - ai;
        c.relativeVelocity =
            scene.p.velocity[i] - spinCross(scene.p.angularVelocity[i], ai * c.normal);
        c.effectiveMass = c.gap < 0.0 ? 1.0 / scene.p.inverseMass[i] : 0.0;
        c.effectiveRadius = ai;
        c.lubricationRadius = ai;
        c.roughnessGap = s.roughnessRatio * ai;
        double history = startHistory[k];
        const ContactForce<2> f = law(c, dt, history);
        // Added to forces and torques of zero, as the loop does
        const Vec2 force = Vec2::Zero() + f.total;
        const double torque = 0.0 + leverCross(Vec2(-ai * c.normal), f.tangential);
        EXPECT_TRUE(sameBits(scene.p.force[i].x(), force.x()))
            << "grain " << i << ": " << scene.p.force[i].x() << " against " << force.x();
        EXPECT_TRUE(sameBits(scene.p.force[i].y(), force.y())) << "grain " << i;
        EXPECT_TRUE(sameBits(scene.p.torque[i], torque)) << "grain " << i;
        EXPECT_TRUE(sameBits(scene.list.wallHistory[k], history)) << "grain " << i;
        contacts += c.gap < 0.0;
        const double approach = -c.relativeVelocity.dot(c.normal);
        films +=
            law.lubrication.minimumGap(c.roughnessGap, std::abs(approach), ai) != c.roughnessGap;
    }
    EXPECT_GT(contacts, 30u);
    EXPECT_GT(films, 3u);
    EXPECT_GT(beyond, 10u);
}

#if defined(__GLIBC__)
TEST(PlanarPairs, forceLoopRaisesNoTrapOnDiscardedLanes)
{
    // OpenFOAM runs with division by zero, invalid and overflow trapped:
    // the 2D loop's vector lanes may compute what a select then discards
    // (a wall pair out of contact divided by a masked mass, for one). With
    // the traps on, every composition on pairs and walls runs to the end,
    // and the traps are on again afterwards.
    const int traps = FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW;
    for (const bool hertz : {false, true})
        for (const bool friction : {false, true})
            for (const bool lubrication : {false, true}) {
                ContactSettings s = settings();
                s.normalModel = hertz ? NormalModel::hertz : NormalModel::linear;
                s.tangentialModel =
                    friction ? TangentialModel::coulombSpring : TangentialModel::frictionless;
                s.lubrication = lubrication;
                const auto kernel = makeForceKernel<2>(s, viscosity);
                WallScene scene(2 * PlanarWallPairs::capacity + 3, 2.0);
                ASSERT_GT(scene.list.pairPartner.size(), PlanarPairs::capacity);
                ForceContext<2> context{scene.p,   scene.list,       scene.walls,
                                        scene.box, s.roughnessRatio, dt};
                std::feclearexcept(FE_ALL_EXCEPT);
                feenableexcept(traps);
                kernel->addContactForces(context);
                const int after = fegetexcept();
                fedisableexcept(traps);
                EXPECT_EQ(after, traps);
                for (const Vec2& f : scene.p.force) EXPECT_TRUE(f.allFinite());
            }
}
#endif
