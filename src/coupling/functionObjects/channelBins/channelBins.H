/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::channelBins

Description
    The grains along a channel in nBins equal bins of the mesh's extent
    along a direction, shared by the channelProfile and channelFlowState
    function objects: reads their common keywords (direction, nBins,
    frontFraction) and, from the cloud, gathers on the master
      front     the position along direction below which frontFraction of
                the grains lie (0 with no grains)
      n         the grains in the mesh
      cv        per bin, the grains' sphere volume (centre in the bin) over
                the bin volume (the mesh volume / nBins: a channel of
                constant cross-section; 2D, the slab convention)
      velocity  per bin, the grains' mean velocity along direction (0 in an
                empty bin)
      meanVelocity  the mean velocity along direction of all the grains
    The sample's values are those of the master processor (the others get
    empty fields). It stops in a case without constant/demProperties (no
    grains to bin). Keywords:
    \verbatim
        direction       (1 0 0);    // default (1 0 0), normalised; 2D: in the
                                    // mesh's plane (no empty component)
        nBins           50;         // default 50, [1, 100000]
        frontFraction   0.99;       // default 0.99, (0, 1]
    \endverbatim

SourceFiles
    channelBins.C

\*---------------------------------------------------------------------------*/

#ifndef slurryChannelBins_H
#define slurryChannelBins_H

#include "fvMesh.H"
#include "scalarField.H"
#include "wordList.H"

namespace Foam
{
namespace slurry
{

class checkedDict;
class demCloud;

class channelBins
{
    vector direction_;
    label nBins_;
    scalar frontFraction_;
    scalar sMin_, sMax_, binVolume_;

public:

    //- One sample of the grains along the channel (on the master)
    struct sample
    {
        scalar front = 0;
        label n = 0;
        scalar meanVelocity = 0;
        scalarField cv;
        scalarField velocity;
    };

    //- The keywords read by read()
    static wordList keywords();

    //- The unit vector of keyword direction (default x): nonzero, and in
    //  a 2D mesh's plane
    static vector readDirection(checkedDict& dict, const fvMesh& mesh);

    channelBins();

    //- Read direction, nBins, frontFraction through the checked reader
    //  and set the bins on the mesh's extent along direction
    void read(checkedDict& dict, const fvMesh& mesh);

    const vector& direction() const { return direction_; }
    label nBins() const { return nBins_; }
    scalar frontFraction() const { return frontFraction_; }
    scalar sMin() const { return sMin_; }
    scalar sMax() const { return sMax_; }
    scalar binWidth() const { return (sMax_ - sMin_)/nBins_; }
    scalar binVolume() const { return binVolume_; }
    scalar centre(const label b) const { return sMin_ + (b + 0.5)*binWidth(); }

    //- The bin centres, space-separated (for a header line)
    string centres() const;

    //- The header lines that describe the bins and the front
    string describeBins() const;
    string describeFront() const;

    //- Sample the cloud (collective; the result on the master)
    sample measure(const demCloud& cloud) const;
};

} // End namespace slurry
} // End namespace Foam

#endif
