/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    A case path OpenFOAM cannot take, said before it fails. OpenFOAM's
    fileName drops blanks and quotes from a path (fileName::valid), so a
    case in "/data/my runs/channel" became "/data/myruns/channel" and the
    run stopped at once with only "fileName::stripInvalid() called for
    invalid fileName ...", before any banner. checkCasePath(argc, argv)
    runs first in main(): the working directory (OpenFOAM reads it even
    with -case) and the -case folder must hold none of them.

\*---------------------------------------------------------------------------*/

#ifndef slurryCasePath_H
#define slurryCasePath_H

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <utility>
#include <unistd.h>

namespace Foam
{
namespace slurry
{

inline void checkCasePath(int argc, char* argv[], const char* application)
{
    std::string given;
    for (int i = 1; i + 1 < argc; ++i)
    {
        if (std::strcmp(argv[i], "-case") == 0) given = argv[i + 1];
    }
    char buffer[4096];
    const std::string cwd(getcwd(buffer, sizeof buffer) ? buffer : "");
    // (OpenFOAM reads the working directory even with -case)
    const std::pair<std::string, std::string> paths[] = {
        {"the working directory", cwd},
        {"the case folder given with -case",
         given.empty() ? std::string() : given[0] == '/' ? given : cwd + "/" + given}};
    for (const auto& p : paths)
    {
        for (const char c : p.second)
        {
            if (c != '"' && c != '\'' && !std::isspace(static_cast<unsigned char>(c))) continue;
            std::cerr
                << "\n--> FOAM FATAL ERROR: \n" << p.first << " \"" << p.second << "\" holds "
                << (c == ' ' ? "a blank"
                    : std::isspace(static_cast<unsigned char>(c)) ? "a tab or newline" : "a quote")
                << ": OpenFOAM's file names cannot (it drops the character and would run in"
                << " another folder).\n    Run from a folder without blanks or quotes, and"
                << " give the case through such a path, e.g. ln -s \"<case>\" /tmp/case; cd"
                << " /tmp; " << application << " -case /tmp/case\n\nFOAM exiting\n\n";
            std::exit(1);
        }
    }
}

} // End namespace slurry
} // End namespace Foam

#endif
