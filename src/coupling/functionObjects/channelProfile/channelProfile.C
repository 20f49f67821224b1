/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "channelProfile.H"
#include "demCloud.H"
#include "checkedDict.H"
#include "functionObjectKeywords.H"
#include "addToRunTimeSelectionTable.H"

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
    writeFile(mesh_, name, name)
{
    // The files once the keywords are checked: a refused dictionary leaves
    // no empty <name>.dat behind (writeFile's constructor from the
    // dictionary would create it first)
    read(dict);
    if (writeToFile()) resetFile(name);
    if (Pstream::master() && writeToFile()) velocityFile_ = createFile("sandVelocity");
    writeHeaders();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::channelProfile::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    slurry::checkedDict cd(dict);
    for (const word& key : slurry::functionObjectKeywords()) cd.allow(key);
    bins_.read(cd, mesh_);
    cd.checkUnknown();
    return true;
}


void Foam::functionObjects::channelProfile::writeHeaders()
{
    if (!Pstream::master() || !writeToFile()) return;
    OFstream& os = file();
    writeHeader(os, "Sand along the channel (slurryFoam channelProfile)");
    writeHeader(os, bins_.describeBins());
    writeHeader(os, bins_.describeFront() + "; cv: sphere volume / bin volume per bin");
    writeHeader(os, "centres " + bins_.centres());
    os  << "# time\tfront\tN\tcv_1..cv_" << bins_.nBins() << endl;
    OFstream& vs = velocityFile_();
    writeHeader(vs, "Mean sand velocity along direction per bin [m/s] (slurryFoam channelProfile " + name() + ")");
    writeHeader(vs, "centres " + bins_.centres());
    vs  << "# time\tv_1..v_" << bins_.nBins() << endl;
}


bool Foam::functionObjects::channelProfile::write()
{
    if (!foundObject<slurry::demCloud>("particles")) return true;
    const slurry::channelBins::sample p
    (
        bins_.measure(lookupObject<slurry::demCloud>("particles"))
    );
    if (!Pstream::master() || !writeToFile()) return true;

    OFstream& os = file();
    writeCurrentTime(os);
    os  << tab << p.front << tab << p.n;
    for (const scalar c : p.cv) os << tab << c;
    os  << endl;
    OFstream& vs = velocityFile_();
    writeCurrentTime(vs);
    for (const scalar u : p.velocity) vs << tab << u;
    vs  << endl;
    if (log)
    {
        Info<< type() << ' ' << name() << ": front " << p.front << " m, " << p.n
            << " grains" << nl << endl;
    }
    return true;
}
