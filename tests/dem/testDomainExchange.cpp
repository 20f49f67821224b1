// SPDX-License-Identifier: GPL-3.0-or-later
// Ghost particles and the DomainExchange protocol, without MPI: a ghost
// takes part in contacts but is not integrated, and a system split in two
// halves run by two threads (an exchange that meets at a barrier) follows
// the undivided system: counts exact at every step, no particle lost or
// doubled, positions to round-off, friction history across the split.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <thread>

using namespace slurry::dem;
using namespace slurry::dem::test;

namespace {

template <class DimConstant>
class DomainExchangeTest : public ::testing::Test
{};
TYPED_TEST_SUITE(DomainExchangeTest, Dimensions);

constexpr double a = 3.0e-4, density = 2650.0;

// ---- one process: the ghost is the point image of owned particle 0 ----------

// A ghost kept at -x, -v, same spin as owned particle 0 (its image through
// the origin): the pair is the point-symmetric collision of two particles.
template <int Dim>
class ImageExchange final : public DomainExchange<Dim>
{
public:
    bool any(bool local) override { return local; }
    double minimum(double local) override { return local; }
    void migrate(const System<Dim>&, const std::vector<ContactHistoryRecord>& history,
                 Migration<Dim>&) override
    {
        // The owned-ghost pair's history reaches the exchange at rebuilds
        for (const ContactHistoryRecord& r : history)
            if (!r.isWall) ++historyRecordsSeen;
    }
    void makeGhosts(const System<Dim>& system, std::vector<GhostParticle<Dim>>& ghosts) override
    {
        GhostParticle<Dim> g;
        g.id = 1;
        g.radius = system.radii()[0];
        g.apparentRadius = system.apparentRadii()[0];
        g.inverseMass = 1.0 / system.particleMass(0);
        g.inverseInertia = 1.0 / sphereInertia(system.particleMass(0), g.radius);
        g.state = image(system);
        ghosts.push_back(g);
        ++rebuilds;
    }
    void updateGhosts(const System<Dim>& system, std::vector<GhostState<Dim>>& ghosts) override
    {
        ghosts[0] = image(system);
    }
    int rebuilds = 0;
    int historyRecordsSeen = 0;

private:
    static GhostState<Dim> image(const System<Dim>& system)
    {
        GhostState<Dim> s;
        s.position = -system.positions()[0];
        s.velocity = -system.velocities()[0];
        s.angularVelocity = system.angularVelocities()[0];
        return s;
    }
};

template <int Dim>
SystemConfig<Dim> frictionalConfig()
{
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.contact.normalModel = NormalModel::hertz;
    config.contact.restitution = 0.5;
    config.contact.frictionCoefficient = 0.4;
    config.contact.lubrication = false;
    config.skin = 1e-4 * a; // small: rebuilds during the contact
    return config;
}

TYPED_TEST(DomainExchangeTest, ghostTakesPartInContactsButIsNotIntegrated)
{
    constexpr int Dim = TypeParam::value;
    const SystemConfig<Dim> config = frictionalConfig<Dim>();
    // Oblique impact with spin: tangential history builds up and must
    // survive the rebuilds (by id, through the exchange)
    Vec<Dim> x0 = Vec<Dim>::Zero(), v0 = Vec<Dim>::Zero();
    x0[0] = -1.05 * a;
    x0[1] = -0.4 * a;
    v0[0] = 0.2;
    v0[1] = 0.05;
    Spin<Dim> w0;
    if constexpr (Dim == 2)
        w0 = 30.0;
    else
        w0 = Vec3(10.0, -20.0, 30.0);

    System<Dim> serial(config);
    serial.addParticle(0, x0, v0, a, a, density);
    serial.addParticle(1, -x0, -v0, a, a, density);
    serial.setAngularVelocity(0, w0);
    serial.setAngularVelocity(1, w0);

    System<Dim> split(config);
    ImageExchange<Dim> exchange;
    split.setDomainExchange(&exchange);
    split.addParticle(0, x0, v0, a, a, density);
    split.setAngularVelocity(0, w0);

    const double dt = 0.2 * serial.criticalTimeStep().criticalStep;
    double largestForceSeen = 0;
    // approach over a gap of 0.1 a at 0.4 m/s, then the contact
    const int steps = int(1.0 * a / 0.4 / dt) + 400;
    for (int step = 0; step < steps; ++step) {
        serial.advance(dt, 1);
        split.advance(dt, 1);
        ASSERT_EQ(split.size(), 1u);
        ASSERT_EQ(split.ghostCount(), 1u);
        const std::size_t i = serial.indexOf(0);
        // The same arithmetic up to the order of two additions: round-off
        EXPECT_LT((split.positions()[0] - serial.positions()[i]).norm(), 1e-15) << "step " << step;
        EXPECT_LT((split.velocities()[0] - serial.velocities()[i]).norm(), 1e-12 * 0.2)
            << "step " << step;
        // The ghost is where the exchange put it, not integrated further
        EXPECT_EQ(split.positions()[1], Vec<Dim>(-split.positions()[0]));
        largestForceSeen = std::max(largestForceSeen, (serial.velocities()[i] - v0).norm());
    }
    EXPECT_GT(largestForceSeen, 0.05) << "the particles did collide";
    EXPECT_GT(exchange.rebuilds, 3);
    EXPECT_GT(exchange.historyRecordsSeen, 0) << "tangential history crossed rebuilds";
    // A pair with a ghost is counted by the process of the lower id
    EXPECT_LE(split.contactCounts().particleParticle, 1u);
}

TYPED_TEST(DomainExchangeTest, distributedSystemNeedsAnExplicitSkin)
{
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.skin = 0.0;
    System<Dim> system(config);
    ImageExchange<Dim> exchange;
    EXPECT_THROW(system.setDomainExchange(&exchange), std::invalid_argument);
}

// ---- two processes as two threads ---------------------------------------------

// Meeting point of the two halves: a reusable barrier and mailboxes
template <int Dim>
struct Hub
{
    std::mutex mutex;
    std::condition_variable wake;
    int arrived = 0;
    long generation = 0;
    bool flag[2] = {false, false};
    double value[2] = {0, 0};
    std::vector<ParticleRecord<Dim>> records[2];
    std::vector<ContactHistoryRecord> history[2];
    std::vector<GhostParticle<Dim>> ghosts[2];
    std::vector<GhostState<Dim>> states[2];
    long ghostMessages = 0, migrations = 0;

    void barrier()
    {
        std::unique_lock<std::mutex> lock(mutex);
        const long g = generation;
        if (++arrived == 2) {
            arrived = 0;
            ++generation;
            wake.notify_all();
        } else {
            wake.wait(lock, [&] { return generation != g; });
        }
    }
};

// Rank 0 owns x < split, rank 1 the rest (periodic along x: the box is
// two slabs, each the other's neighbour on both sides).
template <int Dim>
class SplitExchange final : public DomainExchange<Dim>
{
public:
    SplitExchange(Hub<Dim>& hub, int rank, const SystemConfig<Dim>& config, double range)
        : hub_(hub), rank_(rank), config_(config), range_(range)
    {
        split_ = 0.5 * (config.boxLower[0] + config.boxUpper[0]);
    }

    bool any(bool local) override
    {
        hub_.flag[rank_] = local;
        hub_.barrier();
        const bool result = hub_.flag[0] || hub_.flag[1];
        hub_.barrier();
        return result;
    }

    double minimum(double local) override
    {
        hub_.value[rank_] = local;
        hub_.barrier();
        const double result = std::min(hub_.value[0], hub_.value[1]);
        hub_.barrier();
        return result;
    }

    void migrate(const System<Dim>& system, const std::vector<ContactHistoryRecord>& history,
                 Migration<Dim>& migration) override
    {
        std::vector<ParticleId> leavingIds;
        hub_.records[rank_].clear();
        hub_.history[rank_].clear();
        for (std::size_t i = 0; i < system.size(); ++i) {
            if (owner(system.positions()[i][0]) == rank_) continue;
            migration.leaving.push_back(i);
            hub_.records[rank_].push_back(system.particleRecord(i));
            leavingIds.push_back(system.ids()[i]);
        }
        std::sort(leavingIds.begin(), leavingIds.end());
        for (const ContactHistoryRecord& r : history)
            if (std::binary_search(leavingIds.begin(), leavingIds.end(), r.particle) ||
                (!r.isWall && std::binary_search(leavingIds.begin(), leavingIds.end(), r.partner)))
                hub_.history[rank_].push_back(r);
        hub_.barrier();
        migration.arriving = hub_.records[1 - rank_];
        migration.arrivingHistory = hub_.history[1 - rank_];
        if (rank_ == 0) hub_.migrations += long(hub_.records[0].size() + hub_.records[1].size());
        hub_.barrier();
    }

    void makeGhosts(const System<Dim>& system, std::vector<GhostParticle<Dim>>& ghosts) override
    {
        sent_.clear();
        hub_.ghosts[rank_].clear();
        for (std::size_t i = 0; i < system.size(); ++i) {
            if (distanceToOther(system.positions()[i][0]) >= range_) continue;
            sent_.push_back(i);
            GhostParticle<Dim> g;
            const ParticleRecord<Dim> r = system.particleRecord(i);
            g.id = r.id;
            g.radius = r.radius;
            g.apparentRadius = r.apparentRadius;
            g.inverseMass = r.inverseMass;
            g.inverseInertia = r.inverseInertia;
            g.state = {r.position, r.velocity, r.angularVelocity};
            hub_.ghosts[rank_].push_back(g);
        }
        hub_.barrier();
        ghosts = hub_.ghosts[1 - rank_];
        hub_.barrier();
    }

    void updateGhosts(const System<Dim>& system, std::vector<GhostState<Dim>>& ghosts) override
    {
        hub_.states[rank_].resize(sent_.size());
        for (std::size_t k = 0; k < sent_.size(); ++k) {
            const std::size_t i = sent_[k];
            hub_.states[rank_][k] = {system.positions()[i], system.velocities()[i],
                                     system.angularVelocities()[i]};
        }
        hub_.barrier();
        ghosts = hub_.states[1 - rank_];
        if (rank_ == 0) ++hub_.ghostMessages;
        hub_.barrier();
    }

private:
    Hub<Dim>& hub_;
    int rank_;
    SystemConfig<Dim> config_;
    double range_, split_;
    std::vector<std::size_t> sent_;

    int owner(double x) const { return x < split_ ? 0 : 1; }

    // Distance along x from x to the other rank's slab (periodic images)
    double distanceToOther(double x) const
    {
        const double lo = rank_ == 0 ? split_ : config_.boxLower[0];
        const double hi = rank_ == 0 ? config_.boxUpper[0] : split_;
        const double length = config_.boxUpper[0] - config_.boxLower[0];
        double best = 1e300;
        for (int image = -1; image <= 1; ++image) {
            if (image != 0 && !config_.periodic[0]) continue;
            const double xi = x + image * length;
            best = std::min(best, std::max({lo - xi, xi - hi, 0.0}));
        }
        return best;
    }
};

// A frictional, lubricated gas between two walls, periodic along x,
// drifting along x so that particles cross the split many times.
template <int Dim>
SystemConfig<Dim> gasConfig()
{
    // Soft linear springs (long steps), overlaps < 0.1 a at 1 m/s
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.contact.normalModel = NormalModel::linear;
    config.contact.normalStiffness = 1e3;
    config.contact.restitution = 0.7;
    config.contact.frictionCoefficient = 0.3;
    config.contact.lubrication = true;
    config.contact.roughnessRatio = 1e-2;
    config.fluidViscosity = 1e-3;
    config.gravity = -2.0 * unit<Dim>(1);
    config.boxLower = Vec<Dim>::Constant(-8.0 * a);
    config.boxUpper = Vec<Dim>::Constant(8.0 * a);
    config.boxLower[0] = -20.0 * a;
    config.boxUpper[0] = 20.0 * a;
    config.periodic[0] = true;
    if (Dim == 3) config.periodic[Dim - 1] = true;
    config.walls.push_back(Wall<Dim>::plane(-8.0 * a * unit<Dim>(1), unit<Dim>(1)));
    config.walls.push_back(Wall<Dim>::plane(8.0 * a * unit<Dim>(1), -unit<Dim>(1)));
    config.skin = 0.2 * a;
    return config;
}

template <int Dim>
void addGas(System<Dim>& system, int count, unsigned seed)
{
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < count; ++i) {
        Vec<Dim> x = Vec<Dim>::Zero(), v = Vec<Dim>::Zero();
        x[0] = -19.0 * a + 2.5 * a * (i % 15) + 0.1 * a * u(random);
        x[1] = -6.5 * a + 2.6 * a * (i / 15) + 0.1 * a * u(random);
        if (Dim == 3) x[2] = 3.0 * a * u(random);
        for (int k = 0; k < Dim; ++k) v[k] = 0.05 * u(random);
        v[0] += 1.0; // drift: the box is 12 mm long
        const double radius = a * (1.0 + 0.1 * u(random));
        system.addParticle(i, x, v, radius, 1.05 * radius, density);
    }
}

// The gas of addGas split at x = 0 into two Systems joined by a
// SplitExchange, each advanced on its own thread: each half starts with all
// particles and keeps those it owns
template <int Dim>
struct SplitGas
{
    Hub<Dim> hub;
    System<Dim> half0, half1;
    System<Dim>* halves[2] = {&half0, &half1};
    std::unique_ptr<SplitExchange<Dim>> exchange[2];

    SplitGas(const SystemConfig<Dim>& config, int count) : half0(config), half1(config)
    {
        for (int r = 0; r < 2; ++r) {
            addGas(*halves[r], count, 7);
            std::vector<std::size_t> others;
            for (std::size_t i = 0; i < halves[r]->size(); ++i)
                if ((halves[r]->positions()[i][0] < 0.0 ? 0 : 1) != r) others.push_back(i);
            halves[r]->removeParticles(others);
        }
        double largestApparent = 0;
        for (System<Dim>* h : halves)
            for (double r : h->apparentRadii()) largestApparent = std::max(largestApparent, r);
        const double range = 2.0 * largestApparent + config.skin;
        for (int r = 0; r < 2; ++r) {
            exchange[r] = std::make_unique<SplitExchange<Dim>>(hub, r, config, range);
            halves[r]->setDomainExchange(exchange[r].get());
        }
    }

    void advance(double dtFluid, int substeps)
    {
        std::thread t0([&] { half0.advance(dtFluid, substeps); });
        std::thread t1([&] { half1.advance(dtFluid, substeps); });
        t0.join();
        t1.join();
    }
};

TYPED_TEST(DomainExchangeTest, splitSystemFollowsTheUndividedOne)
{
    constexpr int Dim = TypeParam::value;
    const SystemConfig<Dim> config = gasConfig<Dim>();
    const int count = 75;
    System<Dim> serial(config);
    addGas(serial, count, 7);
    const double dt = 0.3 * serial.criticalTimeStep().criticalStep;
    const int fluidSteps = 200, substeps = 100;

    SplitGas<Dim> split(config, count);
    Hub<Dim>& hub = split.hub;
    System<Dim>*(&halves)[2] = split.halves;
    System<Dim>& half0 = split.half0;
    System<Dim>& half1 = split.half1;

    double worstPosition = 0;
    for (int step = 0; step < fluidSteps; ++step) {
        serial.advance(substeps * dt, substeps);
        split.advance(substeps * dt, substeps);
        ASSERT_EQ(half0.size() + half1.size(), std::size_t(count)) << "fluid step " << step;
        std::map<ParticleId, Vec<Dim>> where;
        for (System<Dim>* h : halves)
            for (std::size_t i = 0; i < h->size(); ++i)
                ASSERT_TRUE(where.emplace(h->ids()[i], h->positions()[i]).second)
                    << "particle id " << h->ids()[i] << " owned twice at fluid step " << step;
        for (std::size_t i = 0; i < serial.size(); ++i) {
            Vec<Dim> d = where.at(serial.ids()[i]) - serial.positions()[i];
            for (int k = 0; k < Dim; ++k) {
                const double length = config.boxUpper[k] - config.boxLower[k];
                if (config.periodic[k]) d[k] -= length * std::round(d[k] / length);
            }
            if (d.norm() > 1e-12 && worstPosition <= 1e-12)
                std::printf("first deviation at fluid step %d: id %ld by %g\n", step,
                            long(serial.ids()[i]), d.norm());
            worstPosition = std::max(worstPosition, d.norm());
        }
    }
    // 20000 substeps, ~1.5 traverses of the box: round-off (1e-19 m on
    // 1e-3 m coordinates) amplified by the collisions stays far below
    // 1e-12 m; a missed or doubled contact moves particles by > 1e-7 m.
    EXPECT_LT(worstPosition, 1e-12);
    EXPECT_GT(hub.migrations, 3 * count) << "particles crossed the split many times";
    EXPECT_GT(hub.ghostMessages, 100);
    EXPECT_GT(serial.contactCounts().particleWall + serial.neighbourListBuilds(), 10u);
    std::printf("[ figures  ] %dD split: %ld migrations, worst position difference %.3g m\n", Dim,
                hub.migrations, worstPosition);
}

// The split system with the neighbour list's active subset (the default)
// against the split without it: bitwise the same positions, every fluid
// step, although each process selects its own subset (pairs with a ghost
// always in it) and the list's skin is twice the gas's.
TYPED_TEST(DomainExchangeTest, splitSystemActiveSubsetIsBitwiseTheSame)
{
    constexpr int Dim = TypeParam::value;
    const int count = 75, fluidSteps = 60, substeps = 100;
    std::map<ParticleId, Vec<Dim>> positions[2];
    std::size_t selections[2] = {0, 0};
    for (int variant = 0; variant < 2; ++variant) {
        SystemConfig<Dim> config = gasConfig<Dim>();
        config.skin = 0.4 * a;
        config.activeSkinSubsteps = variant == 0 ? 16.0 : 0.0;
        SplitGas<Dim> split(config, count);
        const double dt = 0.3 * split.half0.criticalTimeStep().criticalStep;
        for (int step = 0; step < fluidSteps; ++step) split.advance(substeps * dt, substeps);
        for (System<Dim>* h : split.halves) {
            for (std::size_t i = 0; i < h->size(); ++i)
                positions[variant][h->ids()[i]] = h->positions()[i];
            selections[variant] += h->activeListSelections();
        }
    }
    ASSERT_EQ(positions[0].size(), std::size_t(count));
    ASSERT_EQ(positions[1].size(), std::size_t(count));
    for (const auto& [id, x] : positions[1])
        for (int k = 0; k < Dim; ++k) ASSERT_EQ(positions[0].at(id)[k], x[k]) << "particle " << id;
    EXPECT_GT(selections[0], std::size_t(4 * fluidSteps)) << "selected within the advances";
    EXPECT_EQ(selections[1], 0u);
}

} // namespace
