// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: cell-list neighbour search (see NeighbourList.hpp).

#include "slurryDem/neighbours/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace slurry::dem {

template <int Dim>
void NeighbourList<Dim>::bin(const std::vector<Vec<Dim>>& positions, const PeriodicBox<Dim>& box,
                             double reach)
{
    const std::size_t n = positions.size();
    if (!(reach > 0.0)) {
        // Particles have radii > 0: a reach of 0 is only legal for an empty
        // system (a channel without grains, the last grain gone), binned
        // into cells of unit size (a reach of 0 would divide by zero).
        if (n > 0)
            throw std::invalid_argument("NeighbourList: interaction reach " +
                                        std::to_string(reach) + " with " + std::to_string(n) +
                                        " particles; valid: > 0");
        reach = 1.0;
        if (box.hasBounds())
            for (int a = 0; a < Dim; ++a)
                if (box.upper[a] - box.lower[a] > 0.0)
                    reach = std::min(reach, 0.5 * (box.upper[a] - box.lower[a]));
    }
    Vec<Dim> lower, upper;
    if (box.hasBounds()) {
        lower = box.lower;
        upper = box.upper;
    } else {
        lower = Vec<Dim>::Constant(0.0);
        upper = Vec<Dim>::Constant(reach);
        if (n > 0) {
            lower = positions[0];
            upper = positions[0];
            for (const Vec<Dim>& x : positions) {
                lower = lower.cwiseMin(x);
                upper = upper.cwiseMax(x);
            }
        }
    }

    // Cells no smaller than the reach; coarser if the grid would hold far
    // more cells than particles (sparse systems in big boxes).
    double cellSize = reach;
    const double cellLimit = 4.0 * double(n) + 64.0;
    for (;;) {
        double cells = 1.0;
        for (int a = 0; a < Dim; ++a)
            cells *= std::max(1.0, std::floor((upper[a] - lower[a]) / cellSize));
        if (cells <= cellLimit) break;
        cellSize *= 1.25;
    }
    std::size_t cellTotal = 1;
    for (int a = 0; a < Dim; ++a) {
        const double length = upper[a] - lower[a];
        if (box.periodic[a] && length < 2.0 * reach)
            throw std::invalid_argument("NeighbourList: periodic length " + std::to_string(length) +
                                        " along axis " + std::to_string(a) +
                                        " is shorter than twice the interaction reach " +
                                        std::to_string(reach));
        cellCounts_[a] = std::max(1, int(std::floor(length / cellSize)));
        // Periodic axes: cells tile the box exactly; open axes: clamped ends.
        cellLength_[a] = box.periodic[a] ? length / cellCounts_[a] : cellSize;
        cellTotal *= std::size_t(cellCounts_[a]);
    }
    gridLower_ = lower;

    // Counting sort of the particles by cell: stable, so the order is
    // reproducible and an already sorted array stays as it is.
    particleCell_.resize(n);
    cellStart_.assign(cellTotal + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const Index c = Index(linearCell(cellCoordinates(positions[i])));
        particleCell_[i] = c;
        ++cellStart_[c + 1];
    }
    for (std::size_t c = 0; c < cellTotal; ++c) cellStart_[c + 1] += cellStart_[c];
    cellMembers_.resize(n);
    std::vector<Index> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cellMembers_[fill[particleCell_[i]]++] = Index(i);
}

template <int Dim>
std::array<int, Dim> NeighbourList<Dim>::cellCoordinates(const Vec<Dim>& x) const
{
    std::array<int, Dim> c;
    for (int a = 0; a < Dim; ++a) {
        const double s = std::floor((x[a] - gridLower_[a]) / cellLength_[a]);
        c[a] = int(std::clamp(s, 0.0, double(cellCounts_[a] - 1)));
    }
    return c;
}

template <int Dim>
int NeighbourList<Dim>::linearCell(const std::array<int, Dim>& c) const
{
    int index = c[Dim - 1];
    for (int a = Dim - 2; a >= 0; --a) index = index * cellCounts_[a] + c[a];
    return index;
}

template <int Dim>
int NeighbourList<Dim>::axisNeighbours(int axis, int c, bool periodic, int out[3]) const
{
    const int count = cellCounts_[axis];
    int k = 0;
    for (int offset = -1; offset <= 1; ++offset) {
        int m = c + offset;
        if (periodic)
            m = (m + count) % count;
        else if (m < 0 || m >= count)
            continue;
        // Fewer than three cells: periodic neighbours repeat.
        bool seen = false;
        for (int q = 0; q < k; ++q) seen = seen || out[q] == m;
        if (!seen) out[k++] = m;
    }
    return k;
}

template <int Dim>
void NeighbourList<Dim>::build(const Particles<Dim>& particles,
                               const std::vector<double>& reachRadius, const PeriodicBox<Dim>& box,
                               const std::vector<Wall<Dim>>& walls, double skin, std::size_t owned)
{
    const std::size_t n = particles.size();
    const auto& x = particles.position;
    owned = std::min(owned, n);

    pairStart.assign(n + 1, 0);
    pairPartner.clear();

    // Stencil of distinct neighbouring cells, per cell (3^Dim at most).
    std::vector<int> stencil;
    stencil.reserve(27);
    for (std::size_t i = 0; i < n; ++i) {
        if (i >= owned) {
            // A ghost's row: its pairs with owned particles are in theirs
            pairStart[i + 1] = Index(pairPartner.size());
            continue;
        }
        const std::array<int, Dim> ci = cellCoordinates(x[i]);
        int axisCells[Dim][3];
        int axisCount[Dim];
        for (int a = 0; a < Dim; ++a)
            axisCount[a] = axisNeighbours(a, ci[a], box.periodic[a], axisCells[a]);
        stencil.clear();
        std::array<int, Dim> c;
        if constexpr (Dim == 2) {
            for (int q1 = 0; q1 < axisCount[1]; ++q1)
                for (int q0 = 0; q0 < axisCount[0]; ++q0) {
                    c = {axisCells[0][q0], axisCells[1][q1]};
                    stencil.push_back(linearCell(c));
                }
        } else {
            for (int q2 = 0; q2 < axisCount[2]; ++q2)
                for (int q1 = 0; q1 < axisCount[1]; ++q1)
                    for (int q0 = 0; q0 < axisCount[0]; ++q0) {
                        c = {axisCells[0][q0], axisCells[1][q1], axisCells[2][q2]};
                        stencil.push_back(linearCell(c));
                    }
        }
        for (int cell : stencil) {
            for (Index k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
                const Index j = cellMembers_[k];
                if (j <= i) continue;
                const double cutoff = reachRadius[i] + reachRadius[j] + skin;
                if (box.minimumImage(x[i] - x[j]).squaredNorm() < cutoff * cutoff)
                    pairPartner.push_back(j);
            }
        }
        pairStart[i + 1] = Index(pairPartner.size());
    }
    pairHistory.assign(pairPartner.size(), TangentialHistoryTraits<Dim>::zero());
    buildWallPairs(particles, reachRadius, walls, skin, owned);
    referencePosition = x;
}

template <int Dim>
void NeighbourList<Dim>::buildWallPairs(const Particles<Dim>& particles,
                                        const std::vector<double>& reachRadius,
                                        const std::vector<Wall<Dim>>& walls, double skin,
                                        std::size_t owned)
{
    wallParticle.clear();
    wallIndex.clear();
    if (walls.empty()) {
        wallHistory.clear();
        return;
    }
    double largestReach = 0.0;
    for (double r : reachRadius) largestReach = std::max(largestReach, r);
    const double margin = largestReach + skin;

    // Bounded walls (segments, triangles) are binned to the cells their
    // bounds plus margin cover, so each particle checks only its own cell;
    // planes are checked by every particle.
    std::size_t cellTotal = cellStart_.size() - 1;
    std::vector<Index> wallCellStart(cellTotal + 1, 0);
    std::vector<Index> wallCellItems;
    std::vector<Index> planes;
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<Index> fill;
        if (pass == 1) {
            for (std::size_t c = 0; c < cellTotal; ++c) wallCellStart[c + 1] += wallCellStart[c];
            wallCellItems.resize(wallCellStart[cellTotal]);
            fill.assign(wallCellStart.begin(), wallCellStart.end() - 1);
        }
        for (std::size_t w = 0; w < walls.size(); ++w) {
            if (!walls[w].isBounded()) {
                if (pass == 0) planes.push_back(Index(w));
                continue;
            }
            Vec<Dim> lower, upper;
            wallBounds(walls[w], lower, upper);
            const std::array<int, Dim> c0 = cellCoordinates(lower - Vec<Dim>::Constant(margin));
            const std::array<int, Dim> c1 = cellCoordinates(upper + Vec<Dim>::Constant(margin));
            std::array<int, Dim> c = c0;
            for (;;) {
                const int cell = linearCell(c);
                if (pass == 0)
                    ++wallCellStart[cell + 1];
                else
                    wallCellItems[fill[cell]++] = Index(w);
                int a = 0;
                while (a < Dim && ++c[a] > c1[a]) {
                    c[a] = c0[a];
                    ++a;
                }
                if (a == Dim) break;
            }
        }
    }

    for (std::size_t i = 0; i < owned; ++i) {
        const Vec<Dim>& xi = particles.position[i];
        const double cutoff = reachRadius[i] + skin;
        auto consider = [&](Index w) {
            if ((closestPoint(walls[w], xi) - xi).squaredNorm() < cutoff * cutoff) {
                wallParticle.push_back(Index(i));
                wallIndex.push_back(w);
            }
        };
        for (Index w : planes) consider(w);
        const Index cell = Index(linearCell(cellCoordinates(xi)));
        for (Index k = wallCellStart[cell]; k < wallCellStart[cell + 1]; ++k)
            consider(wallCellItems[k]);
    }
    wallHistory.assign(wallParticle.size(), TangentialHistoryTraits<Dim>::zero());
}

template <int Dim>
void NeighbourList<Dim>::transferHistory(const NeighbourList& previous,
                                         const std::vector<Index>& previousToCurrent)
{
    using Traits = TangentialHistoryTraits<Dim>;
    const std::size_t previousCount =
        previous.pairStart.empty() ? 0 : previous.pairStart.size() - 1;
    for (std::size_t a = 0; a < previousCount; ++a) {
        for (Index k = previous.pairStart[a]; k < previous.pairStart[a + 1]; ++k) {
            if (Traits::isZero(previous.pairHistory[k])) continue;
            const Index i = previousToCurrent[a];
            const Index j = previousToCurrent[previous.pairPartner[k]];
            if (i == invalidIndex || j == invalidIndex) continue;
            const Index lo = std::min(i, j), hi = std::max(i, j);
            for (Index m = pairStart[lo]; m < pairStart[lo + 1]; ++m) {
                if (pairPartner[m] != hi) continue;
                pairHistory[m] =
                    i < j ? previous.pairHistory[k] : Traits::swapped(previous.pairHistory[k]);
                break;
            }
        }
    }
    // Wall pairs are grouped by particle: few per particle, scan them.
    std::vector<Index> firstWallPair(pairStart.size(), Index(wallParticle.size()));
    for (std::size_t m = wallParticle.size(); m-- > 0;) firstWallPair[wallParticle[m]] = Index(m);
    for (std::size_t k = 0; k < previous.wallParticle.size(); ++k) {
        if (Traits::isZero(previous.wallHistory[k])) continue;
        const Index i = previousToCurrent[previous.wallParticle[k]];
        if (i == invalidIndex) continue;
        for (std::size_t m = firstWallPair[i]; m < wallParticle.size() && wallParticle[m] == i;
             ++m) {
            if (wallIndex[m] != previous.wallIndex[k]) continue;
            wallHistory[m] = previous.wallHistory[k];
            break;
        }
    }
}

template <int Dim>
void NeighbourList<Dim>::selectActive(const Particles<Dim>& particles,
                                      const std::vector<double>& reachRadius,
                                      const PeriodicBox<Dim>& box,
                                      const std::vector<Wall<Dim>>& walls, double activeSkin,
                                      std::size_t owned)
{
    using Traits = TangentialHistoryTraits<Dim>;
    // A relative margin of 1e-9 on the squared cut-off: round-off in the
    // moves and distances never drops a pair that reaches within the skin
    constexpr double slack = 1.0 + 1e-9;
    const std::size_t rows = pairStart.empty() ? 0 : pairStart.size() - 1;
    const Vec<Dim>* x = particles.position.data();
    const bool periodic = box.anyPeriodic();
    activeStart.resize(rows + 1);
    activeSlot.clear();
    activeStart[0] = 0;
    for (std::size_t i = 0; i < rows; ++i) {
        const Vec<Dim> xi = x[i];
        const double reachI = reachRadius[i] + activeSkin;
        for (Index k = pairStart[i]; k < pairStart[i + 1]; ++k) {
            const Index j = pairPartner[k];
            Vec<Dim> d = xi - x[j];
            if (periodic) d = box.minimumImage(d);
            const double cutoff = reachI + reachRadius[j];
            if (j >= owned || d.squaredNorm() < slack * cutoff * cutoff)
                activeSlot.push_back(k);
            else
                pairHistory[k] = Traits::zero();
        }
        activeStart[i + 1] = Index(activeSlot.size());
    }
    activeWallSlot.clear();
    for (std::size_t k = 0; k < wallParticle.size(); ++k) {
        const Index i = wallParticle[k];
        const double cutoff = reachRadius[i] + activeSkin;
        if (periodic || (closestPoint(walls[wallIndex[k]], x[i]) - x[i]).squaredNorm() <
                            slack * cutoff * cutoff)
            activeWallSlot.push_back(Index(k));
        else
            wallHistory[k] = Traits::zero();
    }
}

template <int Dim>
std::size_t NeighbourList<Dim>::bytes() const
{
    std::size_t total = 0;
    auto add = [&total](const auto& v) { total += v.capacity() * sizeof(v[0]); };
    add(pairStart);
    add(pairPartner);
    add(pairHistory);
    add(wallParticle);
    add(wallIndex);
    add(wallHistory);
    add(referencePosition);
    add(activeStart);
    add(activeSlot);
    add(activeWallSlot);
    add(cellStart_);
    add(cellMembers_);
    add(particleCell_);
    return total;
}

template class NeighbourList<2>;
template class NeighbourList<3>;

} // namespace slurry::dem
