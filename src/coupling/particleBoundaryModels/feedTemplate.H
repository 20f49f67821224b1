/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::particleBoundaryModels::feedTemplate

Description
    The pack that placement packed of the feed (inletFeed.H) advects
    through the inlet: grains with sizes from the feed's diameter
    distribution, overlap-free, at the set concentration in a box of the
    inlet's cross-section (width x height; in 2D width x slab depth, the
    grains in one plane) and a length along the flow, periodic along the
    flow, walls on the sides.

    Made once at start, deterministic for a seed: the diameters are drawn
    until their volume reaches cv A minLength, and the length is then set
    to (their volume)/(cv A), so that the template holds exactly the set
    cv. The centres are drawn uniform in the box, overlapping, and pushed
    apart by relaxation: Gauss-Seidel sweeps over all pairs (nearest
    periodic image along the flow), each overlapping pair moved apart along
    its line of centres by half the overlap each, then every centre put
    back at least its radius from the side walls; the radii grow from half
    to full size over the first sweeps (the pack settles while loose), and
    the sweeps stop when no pair overlaps and no grain crosses a wall (a
    gap of 1e-9 of the radii sum kept: round-off). O(N^2) per sweep; N is
    a few tens to hundreds of grains.

    The clearance: the radii are relaxed inflated, by the factor that
    brings the packing fraction to 0.70 in 2D, 0.45 in 3D (1 above it),
    1.25 at most, so
    that every pair and every wall keeps a gap (in the 2 mm channel 25 % of
    the radii sum at cv 0.30, 8 % at 0.40, 1.8 % at 0.45; if that pack is
    not reached, the relaxation starts again from the same centres with
    half the clearance, a quarter, none): relaxation alone stops as soon as no pair
    overlaps and leaves most grains touching, and the least lag of a grain
    that entered (the wall's lubrication and friction slow a grain placed
    against it) would then block the one behind it.

    The limit: packing fraction (2D: the discs' area over width x length;
    3D: the spheres' volume fraction) at most maxPackingFraction(dim), 0.72
    in 2D (relaxed random discs in a slot of 3.3 to 6.7 diameters: 20 of 20
    seeds converged at 0.72, 17 of 20 at 0.735, 2 of 10 at 0.75) and 0.48
    in 3D (a duct of 3.3 x 3.3 diameters: 5 of 5 seeds at 0.48, 2 of 3
    failed at 0.52 and at 0.55; random close packing is 0.64). In the slab
    convention of a
    2D run (sphere volume over slab volume, depth D) cv = (2/3) fraction
    <d^3>/(<d^2> D): cv 0.48 for grains as thick as the slab.

    Each grain also has its entry coordinate: (the volume of the grains
    before it along the flow + half its own)/(cv A), so that a grain enters
    when the volume set reaches that of the grains before it plus half its
    own (the fed volume then stays within half a grain of the set one), and
    lead(), the largest amount a grain's entry coordinate lies ahead of its
    place (the template is put that much deeper so that every grain enters
    whole).

SourceFiles
    feedTemplate.C

\*---------------------------------------------------------------------------*/

#ifndef slurryFeedTemplate_H
#define slurryFeedTemplate_H

#include "diameterDistribution.H"
#include "dictionary.H"
#include "List.H"

namespace Foam
{
namespace slurry
{
namespace particleBoundaryModels
{

class feedTemplate
{
public:

    struct grain
    {
        //- Distance upstream of the template's front along the flow,
        //  [0, length)
        scalar s;
        //- Across: [r, width - r] and (3D) [r, height - r]
        scalar y;
        scalar z;
        scalar d;
        //- Entry coordinate [m] (see Description), increasing with s
        scalar entry;
    };

private:

    List<grain> grains_;
    scalar length_;
    scalar lead_;
    scalar packingFraction_;
    scalar inflate_;
    label sweeps_;

public:

    //- The densest packing fraction the relaxation is trusted to reach
    static scalar maxPackingFraction(const label dim)
    {
        return dim == 2 ? 0.72 : 0.48;
    }

    //- The pack for concentration cv through a cross-section of area A
    //  (width x height; 2D: height = slab depth) at least minLength long;
    //  errors name coeffs' file and keywords
    feedTemplate
    (
        const dictionary& coeffs,
        const seeding::diameterDistribution& diameter,
        label seed,
        scalar cv,
        scalar width,
        scalar height,
        label dim,
        scalar minLength
    );

    //- The grains, sorted by s (= by entry)
    const List<grain>& grains() const { return grains_; }
    label size() const { return grains_.size(); }
    //- Period along the flow [m]
    scalar length() const { return length_; }
    //- max(s - entry, 0) [m]
    scalar lead() const { return lead_; }
    //- 2D: area fraction of the discs; 3D: volume fraction
    scalar packingFraction() const { return packingFraction_; }
    //- The radii were relaxed at inflate() times their size
    scalar inflate() const { return inflate_; }
    //- Sweeps the relaxation took
    label sweeps() const { return sweeps_; }
};

} // End namespace particleBoundaryModels
} // End namespace slurry
} // End namespace Foam

#endif
