/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "diameterDistribution.H"
#include "checkedDict.H"
#include "OStringStream.H"

const Foam::Enum<Foam::seeding::diameterDistribution::distributionType>
Foam::seeding::diameterDistribution::typeNames
({
    { distributionType::fixed, "fixed" },
    { distributionType::uniform, "uniform" },
    { distributionType::normal, "normal" },
});


Foam::seeding::diameterDistribution::diameterDistribution
(
    const dictionary& dict
)
:
    type_(distributionType::fixed),
    min_(0),
    max_(0),
    mean_(0),
    sigma_(0)
{
    slurry::checkedDict c(dict);
    const slurry::validRange positive{0, 0.1, true, false};
    // The diameters slurryDemFoam accepts (particle radius in [1e-6, 0.1]
    // m; the feed and seedParticles draw from here): a file seeded below
    // was refused by the solver only
    const slurry::validRange diameterRange{2e-6, 0.1, false, false};
    const wordList types(typeNames.sortedToc());
    if (!c.found("type"))
    {
        FatalIOErrorInFunction(dict)
            << "missing keyword type in " << dict.name() << "; valid types: "
            << flatOutput(types) << exit(FatalIOError);
    }
    type_ = typeNames[c.choice("type", "fixed", types)];

    switch (type_)
    {
        case distributionType::fixed:
        {
            mean_ = c.requiredNumber("value", diameterRange, "diameter, m");
            min_ = max_ = mean_;
            break;
        }
        case distributionType::uniform:
        {
            min_ = c.requiredNumber("min", diameterRange, "smallest diameter, m");
            max_ = c.requiredNumber("max", {min_, 0.1, false, false}, "largest diameter, m");
            mean_ = 0.5*(min_ + max_);
            break;
        }
        case distributionType::normal:
        {
            mean_ = c.requiredNumber("mean", diameterRange, "mean diameter, m");
            sigma_ = c.requiredNumber("sigma", positive, "standard deviation, m");
            min_ = c.requiredNumber("min", {2e-6, mean_, false, false}, "smallest diameter, m");
            max_ = c.requiredNumber("max", {mean_, 0.1, false, false}, "largest diameter, m");
            if (max_ - min_ < 1e-3*sigma_)
            {
                FatalIOErrorInFunction(dict)
                    << "keywords 'min' " << min_ << " and 'max' " << max_
                    << " in " << dict.name() << ": the truncation interval"
                    << " must be wider than 1e-3 sigma (" << sigma_ << ")"
                    << exit(FatalIOError);
            }
            break;
        }
    }
    c.checkUnknown();
}


Foam::scalar Foam::seeding::diameterDistribution::sample(Random& rnd) const
{
    switch (type_)
    {
        case distributionType::fixed:
            return mean_;

        case distributionType::uniform:
            return min_ + (max_ - min_)*rnd.sample01<scalar>();

        case distributionType::normal:
        {
            // min <= mean <= max and max - min > 1e-3 sigma: at least
            // about 4e-4 of the draws fall inside, so rejection ends
            scalar d;
            do
            {
                d = mean_ + sigma_*rnd.GaussNormal<scalar>();
            } while (d < min_ || d > max_);
            return d;
        }
    }
    return mean_;
}


Foam::string Foam::seeding::diameterDistribution::description() const
{
    OStringStream os;
    os  << typeNames[type_];
    switch (type_)
    {
        case distributionType::fixed:
            os  << " " << mean_;
            break;
        case distributionType::uniform:
            os  << " in [" << min_ << ", " << max_ << "]";
            break;
        case distributionType::normal:
            os  << " mean " << mean_ << " sigma " << sigma_
                << " truncated to [" << min_ << ", " << max_ << "]";
            break;
    }
    return os.str();
}
