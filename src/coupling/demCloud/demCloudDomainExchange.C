/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloudImpl::exchange: the DEM's DomainExchange over OpenFOAM's
    Pstream in parallel runs (migration of particles between processors
    and their ghosts).

    Ownership: a processor owns the particles whose centre lies in one of
    its cells. The DEM migrates particles and refreshes the ghosts at each
    neighbour-list rebuild (some particle moved more than half the skin
    since the last one, reduced over processors), and the coupling once
    more after every fluid step (so that every particle is in a local cell
    for the fluid coupling). A particle outside the local mesh is sent to
    every processor whose sub-domain bounding box contains it (a search
    over all processors' boxes, so no particle is missed by a neighbour
    search); the processors that find it in a cell claim it and the lowest
    claiming rank keeps it. Particles no processor finds stay where they
    are (they left the whole mesh: the coupling removes or stops as in a
    serial run). After each migration the global count and the balance of
    ids sent and received are checked: a mismatch stops the run.

    Ghosts: an owned particle whose centre is closer than
    2 x (largest apparent radius) + skin to the bounding box of another
    processor's sub-domain (minimum image along periodic axes) is copied
    there at each rebuild; its position, velocity and spin are sent every
    DEM substep (non-blocking point-to-point messages to the neighbours
    only).

    Included by demCloudImpl.C before demCloudParallel.C (one translation
    unit, one instantiation).

\*---------------------------------------------------------------------------*/

#include "PstreamBuffers.H"
#include "processorPolyPatch.H"

#include <chrono>

namespace
{
// Stream a DEM vector or spin component by component
template<int D>
void putVec(Foam::Ostream& os, const slurry::dem::Vec<D>& v)
{
    for (int k = 0; k < D; ++k) os << v[k];
}
template<int D>
void getVec(Foam::Istream& is, slurry::dem::Vec<D>& v)
{
    for (int k = 0; k < D; ++k) is >> v[k];
}
void putSpin(Foam::Ostream& os, double s) { os << s; }
void putSpin(Foam::Ostream& os, const slurry::dem::Vec3& s) { putVec<3>(os, s); }
void getSpin(Foam::Istream& is, double& s) { is >> s; }
void getSpin(Foam::Istream& is, slurry::dem::Vec3& s) { getVec<3>(is, s); }
// Spin in a flat buffer
void packSpin(double*& b, double s) { *b++ = s; }
void packSpin(double*& b, const slurry::dem::Vec3& s) { for (int k = 0; k < 3; ++k) *b++ = s[k]; }
void unpackSpin(const double*& b, double& s) { s = *b++; }
void unpackSpin(const double*& b, slurry::dem::Vec3& s) { for (int k = 0; k < 3; ++k) s[k] = *b++; }
}


template<int Dim>
class Foam::slurry::demCloudImpl<Dim>::exchange
:
    public dem::DomainExchange<Dim>
{
    using DemVec = dem::Vec<Dim>;
    static constexpr int spinSize = Dim == 2 ? 1 : 3;
    static constexpr int stateSize = 2*Dim + spinSize;

    demCloudImpl<Dim>& cloud_;
    const label nProcs_;
    const label me_;

    //- Bounding box of each processor's cells (DEM coordinates)
    List<DemVec> lower_, upper_;
    //- Periodic lengths (0: not periodic)
    DemVec period_;

    //- Owned indices sent as ghosts to each processor, and the number of
    //  ghosts received from each (in rank order), since the last rebuild
    List<DynamicList<label>> sendGhosts_;
    labelList recvGhosts_;

    //- Ghost range of the last rebuild [m]
    scalar range_;

    //- The substeps' message buffers, per processor (kept: the ghost
    //  states of every substep allocate nothing)
    List<scalarList> stateRecv_, stateSend_;

public:

    // Communication statistics (this processor, since the start)
    struct counters
    {
        label substeps = 0, rebuilds = 0;
        scalar ghostBytes = 0, ghostMessages = 0;
        scalar migrateBytes = 0, migrateMessages = 0;
        scalar reductions = 0;
        label migrated = 0;
        //- Wall time in the exchange [s]: waiting for the other
        //  processors included (load imbalance shows here)
        scalar seconds = 0;
    } stats;

    //- Adds the wall time of its scope to stats.seconds
    struct timer
    {
        scalar& total;
        std::chrono::steady_clock::time_point start;
        explicit timer(scalar& t) : total(t), start(std::chrono::steady_clock::now()) {}
        ~timer()
        {
            total += std::chrono::duration<scalar>(std::chrono::steady_clock::now() - start).count();
        }
    };

    explicit exchange(demCloudImpl<Dim>& cloud)
    :
        cloud_(cloud),
        nProcs_(Pstream::nProcs()),
        me_(Pstream::myProcNo()),
        lower_(nProcs_),
        upper_(nProcs_),
        period_(DemVec::Zero()),
        sendGhosts_(nProcs_),
        recvGhosts_(nProcs_, 0),
        range_(0),
        stateRecv_(nProcs_),
        stateSend_(nProcs_)
    {
        const boundBox local(cloud.mesh_.points(), false);
        List<boundBox> boxes(nProcs_);
        boxes[me_] = local;
        Pstream::gatherList(boxes);
        Pstream::scatterList(boxes);
        forAll(boxes, p)
        {
            lower_[p] = cloud.toDem(boxes[p].min());
            upper_[p] = cloud.toDem(boxes[p].max());
        }
        const dem::SystemConfig<Dim>& c = cloud.system_->config();
        for (int k = 0; k < Dim; ++k)
        {
            if (c.periodic[k]) period_[k] = c.boxUpper[k] - c.boxLower[k];
        }
    }

    scalar range() const { return range_; }

    //- Distance from x to processor p's box, nearest periodic image
    scalar distanceToBox(const DemVec& x, label p) const
    {
        scalar d2 = 0;
        for (int k = 0; k < Dim; ++k)
        {
            scalar best = GREAT;
            for (int image = -1; image <= 1; ++image)
            {
                if (image != 0 && period_[k] == 0) continue;
                const scalar xk = x[k] + image*period_[k];
                best = min(best, max(max(lower_[p][k] - xk, xk - upper_[p][k]), scalar(0)));
            }
            d2 += best*best;
        }
        return std::sqrt(d2);
    }

    //- Distance between the boxes of processors p and q
    scalar boxDistance(label p, label q) const
    {
        scalar d2 = 0;
        for (int k = 0; k < Dim; ++k)
        {
            scalar best = GREAT;
            for (int image = -1; image <= 1; ++image)
            {
                if (image != 0 && period_[k] == 0) continue;
                const scalar s = image*period_[k];
                best = min(best, max(max(lower_[p][k] - (upper_[q][k] + s), (lower_[q][k] + s) - upper_[p][k]), scalar(0)));
            }
            d2 += best*best;
        }
        return std::sqrt(d2);
    }

    bool any(bool local)
    {
        const timer t(stats.seconds);
        ++stats.reductions;
        return returnReduce(local, orOp<bool>());
    }

    double minimum(double local)
    {
        const timer t(stats.seconds);
        ++stats.reductions;
        return returnReduce(local, minOp<scalar>());
    }

    void migrate
    (
        const dem::System<Dim>& system,
        const std::vector<dem::ContactHistoryRecord>& history,
        dem::Migration<Dim>& migration
    )
    {
        const timer t(stats.seconds);
        ++stats.rebuilds;
        const auto& ids = system.ids();
        const auto& x = system.positions();
        demCloudImpl<Dim>& c = cloud_;

        // Owned particles no longer in a local cell: candidates are the
        // processors whose box holds them (tolerance for points on faces)
        DynamicList<label> outside;
        List<DynamicList<label>> sendTo(nProcs_);
        for (std::size_t i = 0; i < system.size(); ++i)
        {
            const label id = ids[i];
            const label cell = c.locate(c.toFoamPoint(x[i]), c.cellOfId_[id]);
            if (cell >= 0)
            {
                c.cellOfId_[id] = cell;
                continue;
            }
            outside.append(label(i));
            for (label p = 0; p < nProcs_; ++p)
            {
                if (p == me_) continue;
                const scalar tol = 1e-9*(upper_[p] - lower_[p]).norm();
                if (distanceToBox(x[i], p) <= tol) sendTo[p].append(label(i));
            }
        }

        // Their contact history goes with them, keyed by id
        std::vector<std::pair<label, label>> idToProc;  // (id, processor)
        forAll(sendTo, p)
        {
            for (const label i : sendTo[p]) idToProc.push_back({label(ids[i]), p});
        }
        std::sort(idToProc.begin(), idToProc.end());
        List<DynamicList<label>> historyTo(nProcs_);
        auto procsOf = [&](label id, DynamicList<label>& procs)
        {
            auto it = std::lower_bound(idToProc.begin(), idToProc.end(), std::make_pair(id, label(-1)));
            for (; it != idToProc.end() && it->first == id; ++it) procs.append(it->second);
        };
        if (!idToProc.empty())
        {
            DynamicList<label> procs;
            for (std::size_t r = 0; r < history.size(); ++r)
            {
                procs.clear();
                procsOf(label(history[r].particle), procs);
                if (!history[r].isWall) procsOf(label(history[r].partner), procs);
                forAll(procs, k)
                {
                    bool seen = false;
                    for (label m = 0; m < k; ++m) seen = seen || procs[m] == procs[k];
                    if (!seen) historyTo[procs[k]].append(label(r));
                }
            }
        }

        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label p = 0; p < nProcs_; ++p)
        {
            if (sendTo[p].empty()) continue;
            UOPstream os(p, buffers);
            os << label(sendTo[p].size());
            for (const label i : sendTo[p])
            {
                const dem::ParticleRecord<Dim> r(system.particleRecord(i));
                const label id = label(r.id);
                os << id << r.radius << r.apparentRadius << r.inverseMass << r.inverseInertia;
                putVec<Dim>(os, r.position);
                putVec<Dim>(os, r.velocity);
                putVec<Dim>(os, r.force);
                putSpin(os, r.angularVelocity);
                putSpin(os, r.torque);
                os << r.dragCoefficient;
                putVec<Dim>(os, r.fluidVelocity);
                putVec<Dim>(os, r.externalForce);
                putVec<Dim>(os, r.dragImpulse);
                // The coupling's own per-particle data of this fluid step
                os << c.cellOfId_[id] << c.KOfId_[id] << c.uFluidOfId_[id];
                c.coupling_->writeGrain(os, id);
            }
            os << label(historyTo[p].size());
            for (const label r : historyTo[p])
            {
                const dem::ContactHistoryRecord& h = history[r];
                os << label(h.particle) << label(h.partner) << h.isWall
                   << h.stretch[0] << h.stretch[1] << h.stretch[2];
            }
        }
        labelList recvSizes;
        buffers.finishedSends(recvSizes);
        for (label p = 0; p < nProcs_; ++p)
        {
            if (recvSizes[p])
            {
                stats.migrateBytes += recvSizes[p];
                ++stats.migrateMessages;
            }
        }

        // Received: claimed if in a local cell
        struct arrival
        {
            dem::ParticleRecord<Dim> record;
            label cell;
            scalar K;
            vector uFluid;
        };
        DynamicList<arrival> claimed;
        DynamicList<dem::ContactHistoryRecord> arrivingHistory;
        for (label p = 0; p < nProcs_; ++p)
        {
            if (p == me_ || !recvSizes[p]) continue;
            UIPstream is(p, buffers);
            label n;
            is >> n;
            for (label k = 0; k < n; ++k)
            {
                arrival a;
                dem::ParticleRecord<Dim>& r = a.record;
                label id, oldCell;
                is >> id >> r.radius >> r.apparentRadius >> r.inverseMass >> r.inverseInertia;
                r.id = id;
                getVec<Dim>(is, r.position);
                getVec<Dim>(is, r.velocity);
                getVec<Dim>(is, r.force);
                getSpin(is, r.angularVelocity);
                getSpin(is, r.torque);
                is >> r.dragCoefficient;
                getVec<Dim>(is, r.fluidVelocity);
                getVec<Dim>(is, r.externalForce);
                getVec<Dim>(is, r.dragImpulse);
                is >> oldCell >> a.K >> a.uFluid;
                c.coupling_->readGrain(is, id, c.KOfId_.size());
                a.cell = c.search_.findCell(c.toFoamPoint(r.position), -1, true);
                if (a.cell >= 0) claimed.append(a);
            }
            label nh;
            is >> nh;
            for (label k = 0; k < nh; ++k)
            {
                label particle, partner;
                dem::ContactHistoryRecord h;
                is >> particle >> partner >> h.isWall >> h.stretch[0] >> h.stretch[1] >> h.stretch[2];
                h.particle = particle;
                h.partner = partner;
                arrivingHistory.append(h);
            }
        }

        // The lowest claiming rank keeps a particle
        List<labelList> claims(nProcs_);
        claims[me_].setSize(claimed.size());
        forAll(claimed, k) claims[me_][k] = label(claimed[k].record.id);
        Pstream::gatherList(claims);
        Pstream::scatterList(claims);
        std::vector<std::pair<label, label>> owner;  // (id, lowest rank)
        forAll(claims, p)
        {
            for (const label id : claims[p]) owner.push_back({id, p});
        }
        std::sort(owner.begin(), owner.end());
        auto ownerOf = [&](label id)
        {
            auto it = std::lower_bound(owner.begin(), owner.end(), std::make_pair(id, label(-1)));
            return (it != owner.end() && it->first == id) ? it->second : label(-1);
        };

        scalar idBalance = 0;
        label nLeaving = 0, nArriving = 0;
        for (const label i : outside)
        {
            const label p = ownerOf(label(ids[i]));
            if (p < 0 || p == me_) continue;  // found by none: left the mesh
            migration.leaving.push_back(std::size_t(i));
            idBalance += ids[i];
            ++nLeaving;
            c.cellOfId_[ids[i]] = -1;
        }
        for (const arrival& a : claimed)
        {
            const label id = label(a.record.id);
            if (ownerOf(id) != me_) continue;
            migration.arriving.push_back(a.record);
            idBalance -= id;
            ++nArriving;
            c.cellOfId_[id] = a.cell;
            c.KOfId_[id] = a.K;
            c.uFluidOfId_[id] = a.uFluid;
            c.tetOfId_[id] = -1;
            c.coupling_->kept(id, c.KOfId_.size());
        }
        migration.arrivingHistory.assign(arrivingHistory.begin(), arrivingHistory.end());
        stats.migrated += nArriving;

        // Never lose a particle silently
        const label nOwned = label(system.size()) - nLeaving + nArriving;
        const vector check = returnReduce
        (
            vector(nOwned, nLeaving - nArriving, idBalance), sumOp<vector>()
        );
        ++stats.reductions;
        if (label(check.x()) != c.globalCount_ || check.y() != 0 || check.z() != 0)
        {
            FatalErrorInFunction
                << "particle migration between processors at time " << c.mesh_.time().timeName()
                << " lost or doubled particles: " << label(check.x()) << " particles on all"
                << " processors after it, " << c.globalCount_ << " expected; "
                << label(check.y()) << " more sent than received (id balance " << check.z()
                << ")" << exit(FatalError);
        }
    }

    void makeGhosts
    (
        const dem::System<Dim>& system,
        std::vector<dem::GhostParticle<Dim>>& ghosts
    )
    {
        const timer t(stats.seconds);
        const auto& x = system.positions();
        scalar largest = 0;
        for (std::size_t i = 0; i < system.size(); ++i)
        {
            largest = max(largest, system.apparentRadii()[i]);
        }
        reduce(largest, maxOp<scalar>());
        ++stats.reductions;
        range_ = 2*largest + system.config().skin;

        // Neighbours: processors whose box is within range of this one's
        // (owned particles are in this box at a rebuild)
        DynamicList<label> near;
        for (label p = 0; p < nProcs_; ++p)
        {
            if (p != me_ && boxDistance(me_, p) < range_) near.append(p);
        }
        forAll(sendGhosts_, p) sendGhosts_[p].clear();
        for (std::size_t i = 0; i < system.size(); ++i)
        {
            for (const label p : near)
            {
                if (distanceToBox(x[i], p) < range_) sendGhosts_[p].append(label(i));
            }
        }

        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (const label p : near)
        {
            if (sendGhosts_[p].empty()) continue;
            UOPstream os(p, buffers);
            os << label(sendGhosts_[p].size());
            for (const label i : sendGhosts_[p])
            {
                const dem::ParticleRecord<Dim> r(system.particleRecord(i));
                os << label(r.id) << r.radius << r.apparentRadius << r.inverseMass << r.inverseInertia;
                putVec<Dim>(os, r.position);
                putVec<Dim>(os, r.velocity);
                putSpin(os, r.angularVelocity);
            }
        }
        labelList recvSizes;
        buffers.finishedSends(recvSizes);
        recvGhosts_ = 0;
        for (label p = 0; p < nProcs_; ++p)
        {
            if (p == me_ || !recvSizes[p]) continue;
            stats.migrateBytes += recvSizes[p];
            ++stats.migrateMessages;
            UIPstream is(p, buffers);
            label n;
            is >> n;
            recvGhosts_[p] = n;
            for (label k = 0; k < n; ++k)
            {
                dem::GhostParticle<Dim> g;
                label id;
                is >> id >> g.radius >> g.apparentRadius >> g.inverseMass >> g.inverseInertia;
                g.id = id;
                getVec<Dim>(is, g.state.position);
                getVec<Dim>(is, g.state.velocity);
                getSpin(is, g.state.angularVelocity);
                ghosts.push_back(g);
            }
        }
    }

    void updateGhosts
    (
        const dem::System<Dim>& system,
        std::vector<dem::GhostState<Dim>>& ghosts
    )
    {
        const timer t(stats.seconds);
        ++stats.substeps;
        exchangeStates(system, ghosts, nullptr);
    }

    //- The rebuild decision and the ghosts' states in one round of
    //  messages: each processor's flag travels ahead of its ghost states,
    //  to every other processor (an empty message where it sends no
    //  ghosts), so every processor ORs the same flags. One round of
    //  nProcs - 1 messages per processor instead of a reduction and then
    //  the ghost messages; beyond maxFlagRanks processors the reduction's
    //  log2(nProcs) steps are cheaper and the two calls are made.
    bool anyElseUpdateGhosts
    (
        bool local,
        const dem::System<Dim>& system,
        std::vector<dem::GhostState<Dim>>& ghosts
    )
    {
        if (nProcs_ > maxFlagRanks)
        {
            return dem::DomainExchange<Dim>::anyElseUpdateGhosts(local, system, ghosts);
        }
        const timer t(stats.seconds);
        ++stats.substeps;
        ++stats.reductions;
        bool rebuild = local;
        exchangeStates(system, ghosts, &rebuild);
        return rebuild;
    }

    //- Processors up to which the rebuild flag travels with the ghosts
    static constexpr label maxFlagRanks = 16;

    //- The ghost states of this substep; with flag, each message starts
    //  with the sender's flag, every processor sends to every other, and
    //  *flag becomes the OR of all (the states are read only if it is
    //  false)
    void exchangeStates
    (
        const dem::System<Dim>& system,
        std::vector<dem::GhostState<Dim>>& ghosts,
        bool* flag
    )
    {
        const label tag = UPstream::msgType();
        const label start = UPstream::nRequests();
        const label head = flag ? 1 : 0;
        List<scalarList>& recvBuf = stateRecv_;
        List<scalarList>& sendBuf = stateSend_;
        for (label p = 0; p < nProcs_; ++p)
        {
            if (p == me_ || (!flag && !recvGhosts_[p])) continue;
            recvBuf[p].setSize(head + recvGhosts_[p]*stateSize);
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking, p,
                reinterpret_cast<char*>(recvBuf[p].data()), recvBuf[p].byteSize(), tag
            );
        }
        for (label p = 0; p < nProcs_; ++p)
        {
            if (p == me_ || (!flag && sendGhosts_[p].empty())) continue;
            scalarList& b = sendBuf[p];
            b.setSize(head + sendGhosts_[p].size()*stateSize);
            double* out = b.data();
            if (flag) *out++ = *flag ? 1 : 0;
            for (const label i : sendGhosts_[p])
            {
                for (int k = 0; k < Dim; ++k) *out++ = system.positions()[i][k];
                for (int k = 0; k < Dim; ++k) *out++ = system.velocities()[i][k];
                packSpin(out, system.angularVelocities()[i]);
            }
            UOPstream::write
            (
                Pstream::commsTypes::nonBlocking, p,
                reinterpret_cast<const char*>(b.cdata()), b.byteSize(), tag
            );
            stats.ghostBytes += b.byteSize();
            ++stats.ghostMessages;
        }
        UPstream::waitRequests(start);
        if (flag)
        {
            for (label p = 0; p < nProcs_; ++p)
            {
                if (p != me_ && recvBuf[p][0] != 0) *flag = true;
            }
            if (*flag) return;
        }
        std::size_t g = 0;
        for (label p = 0; p < nProcs_; ++p)
        {
            if (p == me_ || !recvGhosts_[p]) continue;
            const double* in = recvBuf[p].cdata() + head;
            for (label k = 0; k < recvGhosts_[p]; ++k, ++g)
            {
                for (int d = 0; d < Dim; ++d) ghosts[g].position[d] = *in++;
                for (int d = 0; d < Dim; ++d) ghosts[g].velocity[d] = *in++;
                unpackSpin(in, ghosts[g].angularVelocity);
            }
        }
    }

    //- A value per owned particle to its ghost copies (in ghost order)
    void toGhosts(const scalarList& ownedValue, scalarList& ghostValue)
    {
        const label tag = UPstream::msgType();
        const label start = UPstream::nRequests();
        List<scalarList> recvBuf(nProcs_), sendBuf(nProcs_);
        label nGhosts = 0;
        for (label p = 0; p < nProcs_; ++p)
        {
            nGhosts += recvGhosts_[p];
            if (!recvGhosts_[p]) continue;
            recvBuf[p].setSize(recvGhosts_[p]);
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking, p,
                reinterpret_cast<char*>(recvBuf[p].data()), recvBuf[p].byteSize(), tag
            );
        }
        for (label p = 0; p < nProcs_; ++p)
        {
            if (sendGhosts_[p].empty()) continue;
            sendBuf[p].setSize(sendGhosts_[p].size());
            forAll(sendGhosts_[p], k) sendBuf[p][k] = ownedValue[sendGhosts_[p][k]];
            UOPstream::write
            (
                Pstream::commsTypes::nonBlocking, p,
                reinterpret_cast<const char*>(sendBuf[p].cdata()), sendBuf[p].byteSize(), tag
            );
        }
        UPstream::waitRequests(start);
        ghostValue.setSize(nGhosts);
        label g = 0;
        for (label p = 0; p < nProcs_; ++p)
        {
            forAll(recvBuf[p], k) ghostValue[g++] = recvBuf[p][k];
        }
    }

    //- Reverse of the ghost update: a value per ghost back to its owner,
    //  summed into ownedSum (by owned index)
    void sumToOwners(const scalarList& ghostValue, scalarList& ownedSum)
    {
        const label tag = UPstream::msgType();
        const label start = UPstream::nRequests();
        List<scalarList> recvBuf(nProcs_), sendBuf(nProcs_);
        for (label p = 0; p < nProcs_; ++p)
        {
            if (sendGhosts_[p].empty()) continue;
            recvBuf[p].setSize(sendGhosts_[p].size());
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking, p,
                reinterpret_cast<char*>(recvBuf[p].data()), recvBuf[p].byteSize(), tag
            );
        }
        label g = 0;
        for (label p = 0; p < nProcs_; ++p)
        {
            if (!recvGhosts_[p]) continue;
            sendBuf[p] = SubList<scalar>(ghostValue, recvGhosts_[p], g);
            g += recvGhosts_[p];
            UOPstream::write
            (
                Pstream::commsTypes::nonBlocking, p,
                reinterpret_cast<const char*>(sendBuf[p].cdata()), sendBuf[p].byteSize(), tag
            );
        }
        UPstream::waitRequests(start);
        for (label p = 0; p < nProcs_; ++p)
        {
            forAll(recvBuf[p], k) ownedSum[sendGhosts_[p][k]] += recvBuf[p][k];
        }
    }
};


// ************************************************************************* //
