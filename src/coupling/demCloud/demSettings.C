/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSettings.H"
#include "checkedDict.H"

// Forwarders to checkedDict, the one implementation of the checks and
// their messages (kept for code written against this interface)

Foam::scalar Foam::slurry::readScalar
(
    const dictionary& dict, const word& key, scalar deflt,
    scalar lo, scalar hi, bool loOpen, bool hiOpen, const char* what
)
{
    return checkedDict(dict).number(key, deflt, {lo, hi, loOpen, hiOpen}, what);
}


Foam::scalar Foam::slurry::readRequiredScalar
(
    const dictionary& dict, const word& key,
    scalar lo, scalar hi, bool loOpen, bool hiOpen, const char* what
)
{
    return checkedDict(dict).requiredNumber(key, {lo, hi, loOpen, hiOpen}, what);
}


Foam::word Foam::slurry::readChoice
(
    const dictionary& dict, const word& key, const word& deflt,
    const wordList& choices
)
{
    return checkedDict(dict).choice(key, deflt, choices);
}


void Foam::slurry::checkKeywords(const dictionary& dict, const wordList& known)
{
    checkedDict c(dict);
    for (const word& key : known) c.allow(key);
    c.checkUnknown();
}
