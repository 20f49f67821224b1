/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSettings.H"
#include "error.H"
#include "StringStream.H"

namespace
{
Foam::string rangeText(Foam::scalar lo, Foam::scalar hi, bool loOpen, bool hiOpen)
{
    Foam::OStringStream os;
    os  << (loOpen ? "(" : "[") << lo << ", " << hi << (hiOpen ? ")" : "]");
    return os.str();
}


void checkRange
(
    const Foam::dictionary& dict, const Foam::word& key, Foam::scalar v,
    Foam::scalar lo, Foam::scalar hi, bool loOpen, bool hiOpen, const char* what
)
{
    const bool low = loOpen ? !(v > lo) : !(v >= lo);
    const bool high = hiOpen ? !(v < hi) : !(v <= hi);
    if (low || high)
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << key << " = " << v << " is out of range: valid "
            << rangeText(lo, hi, loOpen, hiOpen).c_str()
            << (what[0] ? " (" : "") << what << (what[0] ? ")" : "")
            << Foam::exit(Foam::FatalIOError);
    }
}
}


Foam::scalar Foam::slurry::readScalar
(
    const dictionary& dict, const word& key, scalar deflt,
    scalar lo, scalar hi, bool loOpen, bool hiOpen, const char* what
)
{
    const scalar v = dict.getOrDefault<scalar>(key, deflt);
    checkRange(dict, key, v, lo, hi, loOpen, hiOpen, what);
    return v;
}


Foam::scalar Foam::slurry::readRequiredScalar
(
    const dictionary& dict, const word& key,
    scalar lo, scalar hi, bool loOpen, bool hiOpen, const char* what
)
{
    if (!dict.found(key))
    {
        FatalIOErrorInFunction(dict)
            << "missing keyword " << key << " in " << dict.name()
            << (what[0] ? " (" : "") << what << (what[0] ? ")" : "") << "; valid "
            << rangeText(lo, hi, loOpen, hiOpen).c_str() << exit(FatalIOError);
    }
    const scalar v = dict.get<scalar>(key);
    checkRange(dict, key, v, lo, hi, loOpen, hiOpen, what);
    return v;
}


Foam::word Foam::slurry::readChoice
(
    const dictionary& dict, const word& key, const word& deflt,
    const wordList& choices
)
{
    const word v = dict.getOrDefault<word>(key, deflt);
    if (!choices.found(v))
    {
        FatalIOErrorInFunction(dict)
            << "keyword " << key << " = " << v << " is not a valid choice;"
            << " valid: " << choices << exit(FatalIOError);
    }
    return v;
}


void Foam::slurry::checkKeywords(const dictionary& dict, const wordList& known)
{
    for (const word& key : dict.toc())
    {
        if (!known.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "unknown keyword " << key << " in " << dict.name()
                << "; valid keywords: " << known << exit(FatalIOError);
        }
    }
}
