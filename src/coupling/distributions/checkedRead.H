/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Reading a scalar keyword with a stated valid range: a missing mandatory
    keyword or a value out of range stops with a FatalIOError naming the
    file, the keyword and the range.

\*---------------------------------------------------------------------------*/

#ifndef checkedRead_H
#define checkedRead_H

#include "dictionary.H"
#include "OStringStream.H"

namespace Foam
{
namespace seeding
{

//- An interval, open or closed at either end (hi may be GREAT: unbounded)
struct validRange
{
    scalar lo;
    scalar hi;
    bool openLo;
    bool openHi;

    bool contains(const scalar x) const
    {
        return (openLo ? x > lo : x >= lo) && (openHi ? x < hi : x <= hi);
    }

    string text() const
    {
        OStringStream os;
        os  << (openLo ? "(" : "[") << lo << ", ";
        if (hi >= GREAT) { os << "inf)"; }
        else { os << hi << (openHi ? ")" : "]"); }
        return os.str();
    }
};


inline scalar checkRange
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const validRange& range
)
{
    if (!range.contains(value))
    {
        FatalIOErrorInFunction(dict)
            << "keyword '" << key << "' in " << dict.name() << ": "
            << value << " is outside the valid range " << range.text().c_str()
            << exit(FatalIOError);
    }
    return value;
}


//- A mandatory scalar keyword within range
inline scalar getInRange
(
    const dictionary& dict,
    const word& key,
    const validRange& range
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "mandatory keyword '" << key << "' missing in " << dict.name()
            << " (valid range " << range.text().c_str() << ")"
            << exit(FatalIOError);
    }
    return checkRange(dict, key, dict.get<scalar>(key), range);
}


//- An optional scalar keyword within range
inline scalar getInRangeOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const validRange& range
)
{
    return checkRange(dict, key, dict.getOrDefault<scalar>(key, deflt), range);
}

} // End namespace seeding
} // End namespace Foam

#endif
