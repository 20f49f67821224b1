/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "feedTemplate.H"
#include "Random.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <cmath>

namespace
{
using Foam::scalar;
using Foam::label;

// Gaps the relaxation keeps (relative to the radii sum) and checks
const scalar pushGap = 1e-6;
const scalar checkGap = 1e-9;
const label maxSweeps = 20000;
const label growSweeps = 2000;
const label maxGrains = 1000;
// Packing fraction of the inflated radii (2D, 3D), and the largest
// inflation
const scalar clearFraction[2] = {0.70, 0.45};
const scalar maxInflate = 1.25;

struct box
{
    scalar length, width, height;
    bool threeD;
    //- Radii relaxed at inflate times their size: the clearance
    scalar inflate;
};

// One Gauss-Seidel sweep at radius scale lambda (with move false only the
// check); returns the largest overlap found (relative to the radii sum,
// before the pushes; > 0 when some pair or wall is closer than the check
// gap)
scalar sweep
(
    Foam::List<Foam::slurry::particleBoundaryModels::feedTemplate::grain>& g,
    const box& b,
    const scalar lambda,
    const bool move
)
{
    scalar worst = -1;
    const label n = g.size();
    for (label i = 0; i < n; ++i)
    {
        for (label j = i + 1; j < n; ++j)
        {
            scalar ds = g[j].s - g[i].s;
            ds -= b.length*std::round(ds/b.length);
            const scalar dy = g[j].y - g[i].y;
            const scalar dz = b.threeD ? g[j].z - g[i].z : 0;
            const scalar dist = std::sqrt(ds*ds + dy*dy + dz*dz);
            const scalar need = 0.5*lambda*b.inflate*(g[i].d + g[j].d);
            worst = std::max(worst, (need*(1 + checkGap) - dist)/need);
            if (move && dist < need*(1 + pushGap))
            {
                // Coincident centres (never in practice): apart across
                scalar us = 0, uy = 1, uz = 0;
                if (dist > 0)
                {
                    us = ds/dist;
                    uy = dy/dist;
                    uz = dz/dist;
                }
                const scalar h = 0.5*(need*(1 + pushGap) - dist);
                g[i].s -= h*us; g[i].y -= h*uy; g[i].z -= h*uz;
                g[j].s += h*us; g[j].y += h*uy; g[j].z += h*uz;
            }
        }
    }
    for (auto& gi : g)
    {
        const scalar r = 0.5*lambda*b.inflate*gi.d;
        const scalar keep = r*(1 + pushGap);
        if (r*(1 + checkGap) > std::min(gi.y, b.width - gi.y)) worst = 1;
        if (b.threeD && r*(1 + checkGap) > std::min(gi.z, b.height - gi.z)) worst = 1;
        if (!move) continue;
        gi.y = std::min(std::max(gi.y, keep), b.width - keep);
        if (b.threeD) gi.z = std::min(std::max(gi.z, keep), b.height - keep);
        gi.s -= b.length*std::floor(gi.s/b.length);
    }
    return worst;
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::particleBoundaryModels::feedTemplate::feedTemplate
(
    const dictionary& coeffs,
    const seeding::diameterDistribution& diameter,
    const label seed,
    const scalar cv,
    const scalar width,
    const scalar height,
    const label dim,
    const scalar minLength
)
:
    length_(0),
    lead_(0),
    packingFraction_(0),
    inflate_(1),
    sweeps_(0)
{
    using constant::mathematical::pi;
    const scalar A = width*height;
    if (!(width > diameter.maxDiameter() && (dim == 2 || height > diameter.maxDiameter())))
    {
        FatalIOErrorInFunction(coeffs)
            << "placement packed in " << coeffs.name() << ": the inlet's cross-section "
            << width << " x " << height << " m is not wider than the largest diameter "
            << diameter.maxDiameter() << " m" << exit(FatalIOError);
    }

    // Diameters until the volume reaches cv A minLength; the length then
    // makes the template's cv the set one exactly
    Random rnd(seed);
    DynamicList<scalar> d;
    scalar volume = 0, sumD2 = 0, sumD3 = 0;
    while (volume < cv*A*minLength)
    {
        d.append(diameter.sample(rnd));
        volume += pi/6*pow3(d.last());
        sumD2 += sqr(d.last());
        sumD3 += pow3(d.last());
        if (d.size() > maxGrains)
        {
            FatalIOErrorInFunction(coeffs)
                << "placement packed in " << coeffs.name() << ": the template would hold more"
                << " than " << maxGrains << " grains (the relaxation is O(N^2) per sweep):"
                << " reduce templateLength (" << minLength << " m)" << exit(FatalIOError);
        }
    }
    length_ = volume/(cv*A);
    packingFraction_ = dim == 2 ? pi/4*sumD2/(width*length_) : cv;

    // The limit, at read time: the set cv against the densest the
    // relaxation reaches, for the grains drawn
    const scalar fMax = maxPackingFraction(dim);
    if (packingFraction_ > fMax*(1 + 1e-9))
    {
        const scalar cvMax = dim == 2 ? fMax*(2.0/3.0)*sumD3/(sumD2*height) : fMax;
        FatalIOErrorInFunction(coeffs)
            << "keyword concentration = " << cv << " in " << coeffs.name()
            << " is out of range for placement packed: valid (0, " << cvMax << "] ("
            << (dim == 2 ? "area fraction of the discs " : "volume fraction ") << fMax
            << " at most, the densest the template's relaxation is trusted to reach; it"
            << " would be " << packingFraction_ << ")" << exit(FatalIOError);
    }

    // Overlapping centres, uniform in the box (the walls respected), then
    // pushed apart
    grains_.setSize(d.size());
    forAll(grains_, i)
    {
        grain& g = grains_[i];
        const scalar r = 0.5*d[i];
        g.d = d[i];
        g.s = rnd.sample01<scalar>()*length_;
        g.y = r + rnd.sample01<scalar>()*(width - 2*r);
        g.z = dim == 3 ? r + rnd.sample01<scalar>()*(height - 2*r) : 0;
        g.entry = 0;
    }
    // The clearance: the radii inflated (up to packing fraction
    // clearFraction) so that every pair and wall keeps a gap; if that pack
    // is not reached, again from the same centres with half the clearance,
    // a quarter, none
    const List<grain> start(grains_);
    const scalar fClear = clearFraction[dim == 3];
    const scalar clear = packingFraction_ < fClear
        ? min(std::pow(fClear/packingFraction_, 1.0/dim), maxInflate) : scalar(1);
    bool done = false;
    for (const scalar share : {1.0, 0.5, 0.25, 0.0})
    {
        if (done || (share < 1 && clear == 1)) break;
        inflate_ = 1 + share*(clear - 1);
        grains_ = start;
        const box b{length_, width, height, dim == 3, inflate_};
        for (sweeps_ = 1; sweeps_ <= maxSweeps && !done; ++sweeps_)
        {
            const scalar lambda = min(scalar(1), 0.5 + 0.5*scalar(sweeps_)/growSweeps);
            // done when a sweep found no overlap and the pack it left
            // passes the check unmoved
            done = sweep(grains_, b, lambda, true) <= 0 && lambda == 1
                && sweep(grains_, b, 1, false) <= 0;
        }
        --sweeps_;
    }
    if (!done)
    {
        FatalIOErrorInFunction(coeffs)
            << "placement packed in " << coeffs.name() << ": the template of " << size()
            << " grains at concentration " << cv << " (packing fraction " << packingFraction_
            << ") still overlaps after " << maxSweeps << " relaxation sweeps; change seed"
            << " or lower concentration" << exit(FatalIOError);
    }

    // Sorted along the flow; entry coordinates and the lead
    std::stable_sort(grains_.begin(), grains_.end(),
        [](const grain& a, const grain& b) { return a.s < b.s; });
    scalar before = 0;
    for (grain& g : grains_)
    {
        const scalar V = pi/6*pow3(g.d);
        g.entry = (before + 0.5*V)/(cv*A);
        before += V;
        lead_ = max(lead_, g.s - g.entry);
    }
}
