/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    inletFeed, placement packed: the template pack made at start
    (feedTemplate.H) and advected through the inlet.

\*---------------------------------------------------------------------------*/

#include "inletFeed.H"
#include "OStringStream.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <numeric>

void Foam::slurry::particleBoundaryModels::inletFeed::makeTemplate()
{
    const word& name = mesh_.boundaryMesh()[inletPatch_].name();
    // A plane inlet: one normal, every vertex on the plane
    const vector nOut = faceAreas_[0]/mag(faceAreas_[0]);
    area_ = 0;
    forAll(faceAreas_, k)
    {
        area_ += mag(faceAreas_[k]);
        if ((faceAreas_[k]/mag(faceAreas_[k]) & nOut) < 1 - 1e-9)
        {
            FatalIOErrorInFunction(coeffs_)
                << "placement packed in " << coeffs_.name() << " needs a plane inlet: the faces"
                << " of patch " << name << " do not share one normal" << exit(FatalIOError);
        }
    }
    inward_ = -nOut;
    if (mesh_.nSolutionD() == 2)
    {
        // Across the slot in its plane; the height is the slab's depth
        const Vector<label>& D = mesh_.solutionD();
        vector empty(Zero);
        for (direction k = 0; k < 3; ++k) if (D[k] < 0) empty[k] = 1;
        across1_ = inward_ ^ empty;
        across2_ = empty;
    }
    else
    {
        // The axis least aligned with the normal gives the first direction
        direction a = 0;
        for (direction k = 1; k < 3; ++k) if (mag(inward_[k]) < mag(inward_[a])) a = k;
        vector e(Zero);
        e[a] = 1;
        across1_ = e ^ inward_;
    }
    across1_ /= mag(across1_);
    if (mesh_.nSolutionD() == 3) across2_ = inward_ ^ across1_;
    scalar lo1 = GREAT, hi1 = -GREAT, lo2 = GREAT, hi2 = -GREAT;
    for (const triangle& tri : triangles_)
    {
        for (const point& p : {tri.a, tri.b, tri.c})
        {
            lo1 = min(lo1, p & across1_); hi1 = max(hi1, p & across1_);
            lo2 = min(lo2, p & across2_); hi2 = max(hi2, p & across2_);
        }
    }
    const scalar plane = triangles_[0].a & inward_;
    const scalar width = hi1 - lo1, height = hi2 - lo2;
    bool flat = true;
    for (const triangle& tri : triangles_)
    {
        for (const point& p : {tri.a, tri.b, tri.c})
        {
            flat = flat && mag((p & inward_) - plane) <= 1e-9*width;
        }
    }
    if (!flat || mag(area_ - width*height) > 1e-6*area_)
    {
        FatalIOErrorInFunction(coeffs_)
            << "placement packed in " << coeffs_.name() << " needs a plane, rectangular inlet"
            << " (the template is a box of its cross-section): patch " << name << " is "
            << (flat ? "not a rectangle (area " : "not plane (area ") << area_
            << " m2, bounding rectangle " << width << " x " << height << " m)"
            << exit(FatalIOError);
    }
    corner_ = plane*inward_ + lo1*across1_ + lo2*across2_;

    template_.reset
    (
        new feedTemplate
        (
            coeffs_, diameter_, seed_, concentration_, width, height, mesh_.nSolutionD(),
            templateLength_
        )
    );
    const feedTemplate& tp = template_();
    Info<< "particleBoundaryModel feed, placement packed: a template of " << tp.size()
        << " grains, " << tp.length() << " m long (periodic) x the inlet's " << width << " x "
        << height << " m, packing fraction " << tp.packingFraction()
        << (mesh_.nSolutionD() == 2 ? " (the discs' area)" : " (volume)")
        << ", no overlap after " << tp.sweeps() << " relaxation sweeps with the radii at "
        << tp.inflate() << " times their size (the clearance); advected at the"
        << " mixture's speed, each grain entering whole (the template " << tp.lead()
        << " m + the largest radius behind the inlet)" << nl;
}


void Foam::slurry::particleBoundaryModels::inletFeed::injectPacked
(
    cloudAccess& cloud, const scalar advance
)
{
    framePhase_ += advance;
    const feedTemplate& tp = template_();
    const List<feedTemplate::grain>& g = tp.grains();
    const scalar depth0 = 0.5*diameter_.maxDiameter() + tp.lead();
    while (true)
    {
        // The next grain in the order of entry: period k, grain j
        const label k = templateGrains_/tp.size(), j = templateGrains_ % tp.size();
        const scalar start = k*tp.length();
        if (framePhase_ < start + g[j].entry) break;
        const scalar r = 0.5*g[j].d;
        point x = corner_ + (depth0 + framePhase_ - start - g[j].s)*inward_
            + g[j].y*across1_ + g[j].z*across2_;
        if (cloud.dimension() == 2) x.z() = cloud.zMid();
        label celli = -1;
        const label placedBy = placer(cloud, x, r, celli);
        if (placedBy == labelMax)
        {
            // It waits at its place: the template stands still this step
            ++blockedSteps_;
            framePhase_ -= advance;
            break;
        }
        add(cloud, placedBy, x, celli, g[j].d);
        ++templateGrains_;
        nextDiameter_ = g[templateGrains_ % tp.size()].d;
    }
}


// ************************************************************************* //
