/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Reading settings with defaults and range checks: every error names the
    file, the keyword and the valid range; unknown keywords (typos) are
    refused with the list of valid ones. Forwarders to checkedDict
    (checkedDict/checkedDict.H), which new code uses directly: it also
    builds the list of valid keywords from the reads themselves.

\*---------------------------------------------------------------------------*/

#ifndef slurryDemSettings_H
#define slurryDemSettings_H

#include "dictionary.H"
#include "wordList.H"

namespace Foam
{
namespace slurry
{

//- Scalar keyword in [lo, hi] (open ends where loOpen / hiOpen)
scalar readScalar
(
    const dictionary& dict, const word& key, scalar deflt,
    scalar lo, scalar hi, bool loOpen = false, bool hiOpen = false,
    const char* what = ""
);

//- Scalar keyword that must be given, in [lo, hi]
scalar readRequiredScalar
(
    const dictionary& dict, const word& key,
    scalar lo, scalar hi, bool loOpen = false, bool hiOpen = false,
    const char* what = ""
);

//- A word keyword out of a list of choices
word readChoice
(
    const dictionary& dict, const word& key, const word& deflt,
    const wordList& choices
);

//- Refuse keywords not in the list (a misspelt keyword would otherwise
//  silently fall back to its default)
void checkKeywords(const dictionary& dict, const wordList& known);

} // End namespace slurry
} // End namespace Foam

#endif
