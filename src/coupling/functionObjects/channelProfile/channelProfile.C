/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "channelProfile.H"
#include "demCloud.H"
#include "demSettings.H"
#include "functionObjectKeywords.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "ListListOps.H"

#include <algorithm>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(channelProfile, 0);
    addToRunTimeSelectionTable(functionObject, channelProfile, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::channelProfile::channelProfile
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, name, dict),
    direction_(1, 0, 0),
    nBins_(50),
    frontFraction_(0.99),
    sMin_(0),
    sMax_(0),
    binVolume_(0)
{
    read(dict);
    if (Pstream::master() && writeToFile()) velocityFile_ = createFile("sandVelocity");
    writeHeaders();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::channelProfile::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    wordList known(slurry::functionObjectKeywords());
    known.append(wordList({"direction", "nBins", "frontFraction"}));
    slurry::checkKeywords(dict, known);
    direction_ = dict.getOrDefault<vector>("direction", vector(1, 0, 0));
    if (!(mag(direction_) > 0))
    {
        FatalIOErrorInFunction(dict)
            << "keyword direction " << direction_ << " in " << dict.name()
            << ": valid, a nonzero vector" << exit(FatalIOError);
    }
    direction_ /= mag(direction_);
    nBins_ = label(slurry::readScalar(dict, "nBins", 50, 1, 1e5, false, false, "bins along direction"));
    frontFraction_ = slurry::readScalar(dict, "frontFraction", 0.99, 0, 1, true, false,
        "fraction of the grains behind the front");

    const scalarField s(mesh_.points() & direction_);
    sMin_ = gMin(s);
    sMax_ = gMax(s);
    binVolume_ = gSum(mesh_.V())/nBins_;
    return true;
}


void Foam::functionObjects::channelProfile::writeHeaders()
{
    if (!Pstream::master() || !writeToFile()) return;
    const scalar ds = (sMax_ - sMin_)/nBins_;
    OStringStream centres;
    for (label b = 0; b < nBins_; ++b) centres << (b ? " " : "") << sMin_ + (b + 0.5)*ds;
    OFstream& os = file();
    writeHeader(os, "Sand along the channel (slurryFoam channelProfile)");
    writeHeader(os, "direction " + Foam::name(direction_) + ", " + Foam::name(nBins_)
        + " bins of " + Foam::name(ds) + " m from " + Foam::name(sMin_) + ", bin volume "
        + Foam::name(binVolume_) + " m3");
    writeHeader(os, "front: the position below which " + Foam::name(frontFraction_)
        + " of the grains lie; cv: sphere volume / bin volume per bin");
    writeHeader(os, "centres " + centres.str());
    os  << "# time\tfront\tN\tcv_1..cv_" << nBins_ << endl;
    OFstream& vs = velocityFile_();
    writeHeader(vs, "Mean sand velocity along direction per bin [m/s] (slurryFoam channelProfile " + name() + ")");
    writeHeader(vs, "centres " + centres.str());
    vs  << "# time\tv_1..v_" << nBins_ << endl;
}


bool Foam::functionObjects::channelProfile::write()
{
    if (!foundObject<slurry::demCloud>("particles")) return true;
    const auto& cloud = lookupObject<slurry::demCloud>("particles");
    // This processor's grains: position along direction, volume, speed
    const pointField x(cloud.positions());
    const vectorField v(cloud.velocities());
    const scalarField r(cloud.radii());
    List<scalarField> s(Pstream::nProcs()), vol(Pstream::nProcs()), vel(Pstream::nProcs());
    const label me = Pstream::myProcNo();
    s[me] = x & direction_;
    vol[me] = 4.0/3.0*constant::mathematical::pi*pow3(r);
    vel[me] = v & direction_;
    Pstream::gatherList(s);
    Pstream::gatherList(vol);
    Pstream::gatherList(vel);
    if (!Pstream::master() || !writeToFile()) return true;

    const scalarField all(ListListOps::combine<scalarField>(s, accessOp<scalarField>()));
    const scalarField allVol(ListListOps::combine<scalarField>(vol, accessOp<scalarField>()));
    const scalarField allVel(ListListOps::combine<scalarField>(vel, accessOp<scalarField>()));
    scalarField binVol(nBins_, 0), binVel(nBins_, 0);
    labelList binN(nBins_, 0);
    const scalar ds = (sMax_ - sMin_)/nBins_;
    forAll(all, i)
    {
        const label b = min(max(label((all[i] - sMin_)/ds), label(0)), nBins_ - 1);
        binVol[b] += allVol[i];
        binVel[b] += allVel[i];
        ++binN[b];
    }
    scalar front = 0;
    if (all.size())
    {
        std::vector<scalar> sorted(all.begin(), all.end());
        const std::size_t k = std::min
        (
            sorted.size() - 1, std::size_t(std::ceil(frontFraction_*sorted.size())) - 1
        );
        std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
        front = sorted[k];
    }

    OFstream& os = file();
    writeCurrentTime(os);
    os  << tab << front << tab << all.size();
    for (label b = 0; b < nBins_; ++b) os << tab << binVol[b]/binVolume_;
    os  << endl;
    OFstream& vs = velocityFile_();
    writeCurrentTime(vs);
    for (label b = 0; b < nBins_; ++b) vs << tab << (binN[b] ? binVel[b]/binN[b] : 0);
    vs  << endl;
    if (log)
    {
        Info<< type() << ' ' << name() << ": front " << front << " m, " << all.size()
            << " grains" << nl << endl;
    }
    return true;
}
