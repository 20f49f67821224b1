/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleFile.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "labelList.H"
#include "ListOps.H"

namespace
{

//- keyword List<T> N ( ... ); one item a line, never the compact N{value}
//  form of uniform lists (the contract has every item written out)
template<class T>
void writeListEntry
(
    Foam::Ostream& os,
    const Foam::word& keyword,
    const Foam::UList<T>& list
)
{
    using namespace Foam;
    os.writeKeyword(keyword);
    os  << word("List<" + word(pTraits<T>::typeName) + '>') << token::SPACE
        << list.size() << nl << token::BEGIN_LIST << nl;
    for (const T& item : list)
    {
        os  << item << nl;
    }
    os  << token::END_LIST << token::END_STATEMENT << nl << nl;
}

} // End anonymous namespace

Foam::fileName Foam::seeding::writeParticleFile
(
    const IOobject& io,
    const vectorField& position,
    const vectorField& velocity,
    const scalarField& radius
)
{
    const label n = position.size();
    const fileName path = io.objectPath();
    const fileName tmpPath = path + ".tmp";

    mkDir(path.path());
    {
        OFstream os(tmpPath);
        os.precision(17);

        io.writeHeader(os, "dictionary");
        os.writeEntry("nParticles", n);
        os.writeEntry("nextId", n);
        os  << nl;
        writeListEntry<label>(os, "id", identity(n));
        writeListEntry<vector>(os, "position", position);
        writeListEntry<vector>(os, "velocity", velocity);
        writeListEntry<vector>(os, "angularVelocity", vectorField(n, Zero));
        writeListEntry<scalar>(os, "radius", radius);
        IOobject::writeEndDivider(os);

        if (!os.good())
        {
            FatalErrorInFunction
                << "could not write " << tmpPath << exit(FatalError);
        }
    }

    if (!mv(tmpPath, path))
    {
        rm(tmpPath);
        FatalErrorInFunction
            << "could not rename " << tmpPath << " to " << path
            << exit(FatalError);
    }
    return path;
}
