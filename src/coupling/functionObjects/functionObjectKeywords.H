/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The keywords every function object takes (functionObject, timeControl,
    writeFile): the slurryFoam function objects refuse any other keyword
    than these and their own.

\*---------------------------------------------------------------------------*/

#ifndef slurryFunctionObjectKeywords_H
#define slurryFunctionObjectKeywords_H

#include "wordList.H"

namespace Foam
{
namespace slurry
{

inline wordList functionObjectKeywords()
{
    return wordList
    ({
        "type", "libs", "enabled", "log", "region", "executeControl",
        "executeInterval", "writeControl", "writeInterval", "timeStart",
        "timeEnd", "writePrecision", "writeToFile", "useUserTime"
    });
}

} // End namespace slurry
} // End namespace Foam

#endif
