/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "diameterDistribution.H"
#include "checkedRead.H"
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
    const validRange positive{0, GREAT, true, false};

    if (!dict.found("type", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "mandatory keyword 'type' missing in " << dict.name()
            << "; valid types: " << flatOutput(typeNames.sortedToc())
            << exit(FatalIOError);
    }
    type_ = typeNames.get("type", dict);

    switch (type_)
    {
        case distributionType::fixed:
        {
            mean_ = getInRange(dict, "value", positive);
            min_ = max_ = mean_;
            break;
        }
        case distributionType::uniform:
        {
            min_ = getInRange(dict, "min", positive);
            max_ = getInRange(dict, "max", {min_, GREAT, false, false});
            mean_ = 0.5*(min_ + max_);
            break;
        }
        case distributionType::normal:
        {
            mean_ = getInRange(dict, "mean", positive);
            sigma_ = getInRange(dict, "sigma", positive);
            min_ = getInRange(dict, "min", {0, mean_, true, false});
            max_ = getInRange(dict, "max", {mean_, GREAT, false, false});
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
