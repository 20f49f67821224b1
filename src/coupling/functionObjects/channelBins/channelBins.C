/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "channelBins.H"
#include "checkedDict.H"
#include "demCloud.H"
#include "mathematicalConstants.H"
#include "ListListOps.H"

#include <algorithm>
#include <cmath>
#include <vector>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slurry::channelBins::channelBins()
:
    direction_(1, 0, 0),
    nBins_(50),
    frontFraction_(0.99),
    sMin_(0),
    sMax_(1),
    binVolume_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::slurry::channelBins::keywords()
{
    return wordList({"direction", "nBins", "frontFraction"});
}


Foam::vector Foam::slurry::channelBins::readDirection(checkedDict& dict, const fvMesh& mesh)
{
    const vector given(dict.vectorValue("direction", vector(1, 0, 0), GREAT, "the channel's axis"));
    // Scaled by its largest component first: a tiny vector is no zero one
    const scalar largest = cmptMax(cmptMag(given));
    if (!(largest > 0))
    {
        FatalIOErrorInFunction(dict.dict())
            << "keyword direction " << given << " in " << dict.dict().name()
            << ": valid, a nonzero vector" << exit(FatalIOError);
    }
    vector d(given/largest);
    d /= mag(d);
    // 2D: the mesh has no extent to bin along the empty direction (one cell
    // thick): every grain would fall in the bins of the slab's thickness
    const Vector<label>& dims = mesh.geometricD();
    for (Foam::direction k = 0; k < vector::nComponents; ++k)
    {
        if (dims[k] < 0 && mag(d[k]) > 1e-9)
        {
            FatalIOErrorInFunction(dict.dict())
                << "keyword direction = " << given << " is along "
                << vector::componentNames[k] << ", an empty direction of this 2D mesh:"
                << " valid, a direction in the mesh's plane (" << vector::componentNames[k]
                << " component 0), in " << dict.dict().name() << exit(FatalIOError);
        }
    }
    return d;
}


void Foam::slurry::channelBins::read(checkedDict& dict, const fvMesh& mesh)
{
    // Bins of grains: a run of water only has none (the function object
    // would write an empty front and an undecided state in silence)
    if
    (
        !IOobject("demProperties", mesh.time().constant(), mesh)
        .typeHeaderOk<IOdictionary>(true)
    )
    {
        FatalIOErrorInFunction(dict.dict())
            << dict.dict().lookupOrDefault<word>("type", "function object") << " "
            << dict.dict().dictName() << " in " << dict.dict().name() << " bins the"
            << " grains, but the case has no constant/demProperties (a run of water"
            << " only): there are no grains to bin." << nl << "    Remove "
            << dict.dict().dictName() << " from the functions, or give"
            << " constant/demProperties and the particles" << exit(FatalIOError);
    }
    direction_ = readDirection(dict, mesh);
    nBins_ = dict.integer("nBins", 50, 1, 100000, "bins along direction");
    frontFraction_ = dict.number
    (
        "frontFraction", 0.99, {0, 1, true, false}, "fraction of the grains behind the front"
    );
    const scalarField s(mesh.points() & direction_);
    sMin_ = gMin(s);
    sMax_ = gMax(s);
    binVolume_ = gSum(mesh.V())/nBins_;
}


Foam::string Foam::slurry::channelBins::centres() const
{
    OStringStream os;
    for (label b = 0; b < nBins_; ++b) os << (b ? " " : "") << centre(b);
    return os.str();
}


Foam::string Foam::slurry::channelBins::describeBins() const
{
    return "direction " + Foam::name(direction_) + ", " + Foam::name(nBins_) + " bins of "
        + Foam::name(binWidth()) + " m from " + Foam::name(sMin_) + " to " + Foam::name(sMax_)
        + " m, bin volume " + Foam::name(binVolume_) + " m3";
}


Foam::string Foam::slurry::channelBins::describeFront() const
{
    return "front: the position below which " + Foam::name(frontFraction_) + " of the grains lie";
}


Foam::slurry::channelBins::sample
Foam::slurry::channelBins::measure(const demCloud& cloud) const
{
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
    sample out;
    if (!Pstream::master()) return out;

    const scalarField all(ListListOps::combine<scalarField>(s, accessOp<scalarField>()));
    const scalarField allVol(ListListOps::combine<scalarField>(vol, accessOp<scalarField>()));
    const scalarField allVel(ListListOps::combine<scalarField>(vel, accessOp<scalarField>()));
    out.n = all.size();
    out.cv.setSize(nBins_, 0);
    out.velocity.setSize(nBins_, 0);
    labelList binN(nBins_, 0);
    const scalar ds = binWidth();
    forAll(all, i)
    {
        const label b = min(max(label((all[i] - sMin_)/ds), label(0)), nBins_ - 1);
        out.cv[b] += allVol[i];
        out.velocity[b] += allVel[i];
        ++binN[b];
    }
    for (label b = 0; b < nBins_; ++b)
    {
        out.cv[b] /= binVolume_;
        if (binN[b]) out.velocity[b] /= binN[b];
    }
    if (all.size())
    {
        out.meanVelocity = sum(allVel)/all.size();
        std::vector<scalar> sorted(all.begin(), all.end());
        const std::size_t k = std::min
        (
            sorted.size() - 1, std::size_t(std::ceil(frontFraction_*sorted.size())) - 1
        );
        std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
        out.front = sorted[k];
    }
    return out;
}
