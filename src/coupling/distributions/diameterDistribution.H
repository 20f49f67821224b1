/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::seeding::diameterDistribution

Description
    Particle diameters of a seeding, from the dictionary `diameter`:
    \verbatim
        diameter { type fixed;   value 0.6e-3; }
        diameter { type uniform; min 0.5e-3; max 0.7e-3; }   // uniform in d
        diameter { type normal;  mean 0.6e-3; sigma 0.05e-3;
                   min 0.45e-3; max 0.75e-3; }               // truncated
    \endverbatim
    The truncated normal is sampled by rejection, so every diameter lies in
    [min, max].
    In the coupling library: seedParticles and the feed particle boundary
    model (inletFeed.H) share it.

SourceFiles
    diameterDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef diameterDistribution_H
#define diameterDistribution_H

#include "dictionary.H"
#include "Random.H"
#include "Enum.H"

namespace Foam
{
namespace seeding
{

class diameterDistribution
{
public:

    enum class distributionType { fixed, uniform, normal };

    static const Enum<distributionType> typeNames;

private:

    distributionType type_;
    scalar min_;
    scalar max_;
    scalar mean_;
    scalar sigma_;

public:

    //- Construct from the `diameter` sub-dictionary
    explicit diameterDistribution(const dictionary& dict);

    //- Draw one diameter [m]
    scalar sample(Random& rnd) const;

    //- Smallest diameter it can return [m]
    scalar minDiameter() const { return min_; }

    //- Largest diameter it can return [m]
    scalar maxDiameter() const { return max_; }

    //- Only one size
    bool monodisperse() const { return type_ == distributionType::fixed; }

    //- One-line description for the log
    string description() const;
};

} // End namespace seeding
} // End namespace Foam

#endif
