/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::postProcessingGuard

Description
    A run that stops on an error leaves no header-only result files. The
    function objects of system/controlDict (OpenFOAM's volFieldValue,
    surfaceFieldValue, ..., and ours) are built in the first runTime.run(),
    one after the other, and each opens its postProcessing/<name>/<time>/
    *.dat and writes its header then: when a later one refuses its
    dictionary, or a check of the first steps stops the run before the
    first sample was due, the files opened hold a header and no data, and
    look like the result of a run.

    OpenFOAM stops a serial run through std::exit (error::exit; the
    function object list itself calls std::exit(1) on a FatalIOError in a
    function object's constructor, so no exception reaches the solver):
    an atexit handler is the one place every such stop passes through.
    Armed before the function objects are built, it takes a list of the
    files already under <case>/postProcessing; at an exit before the
    solver's end (finished() not called) it removes the files made since
    that hold no data line (only blank lines and '#' comments), and the
    folders it made that are then empty. Files of earlier runs, and those
    of this run with data (a run that stopped after samples were written:
    they are the record up to the stop, and the log says why it stopped),
    are kept. A run that ends normally keeps everything (a short run may
    end before its first sample was due: that header is its result).

    Parallel runs: the master writes the result files and holds the guard.
    A stop in a function object's constructor passes std::exit on every
    processor (the handler runs); a stop elsewhere goes through MPI_Abort
    on the processor that stopped, which runs no exit handler, and mpirun
    ends the others with SIGTERM (then SIGKILL): the master's SIGTERM
    handler cleans up as at exit, then ends the process as SIGTERM would
    (unless OpenFOAM's stopAtWriteNowSignal holds SIGTERM).
    (Not async-signal-safe; the process is ending, and mpirun's SIGKILL
    follows should the handler not return.) A stop raised on the master
    alone through MPI_Abort runs neither: the demCloud's runaway check is
    therefore decided by all processors together, all ending by std::exit.

    Plain C++ (std::filesystem) in the handler: OpenFOAM's objects may be
    half torn down at exit.

\*---------------------------------------------------------------------------*/

#ifndef slurryPostProcessingGuard_H
#define slurryPostProcessingGuard_H

#include "Time.H"

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <system_error>
#include <vector>

namespace Foam
{
namespace slurry
{

class postProcessingGuard
{
    struct state
    {
        bool armed = false;
        std::filesystem::path root;
        std::set<std::string> before;
    };

    static state& guard()
    {
        static state s;
        return s;
    }

    //- Every file and folder under root (none if it does not exist)
    static std::vector<std::filesystem::path> entries(const std::filesystem::path& root)
    {
        std::vector<std::filesystem::path> list;
        std::error_code ec;
        if (!std::filesystem::is_directory(root, ec)) return list;
        for
        (
            std::filesystem::recursive_directory_iterator it(root, ec), end;
            !ec && it != end;
            it.increment(ec)
        )
        {
            list.push_back(it->path());
        }
        return list;
    }

    //- A line that is neither blank nor a '#' comment
    static bool hasData(const std::filesystem::path& file)
    {
        std::ifstream is(file);
        std::string line;
        while (std::getline(is, line))
        {
            const std::size_t i = line.find_first_not_of(" \t\r");
            if (i != std::string::npos && line[i] != '#') return true;
        }
        return false;
    }

    static void onTerminate(int sig)
    {
        atExit();
        std::signal(sig, SIG_DFL);
        std::raise(sig);
    }

    static void atExit()
    {
        state& s = guard();
        if (!s.armed) return;
        s.armed = false;
        std::error_code ec;
        std::vector<std::filesystem::path> made;
        for (const auto& p : entries(s.root))
        {
            if (!s.before.count(p.string())) made.push_back(p);
        }
        if (!s.before.count(s.root.string())) made.push_back(s.root);
        for (const auto& p : made)
        {
            if (std::filesystem::is_regular_file(p, ec) && !hasData(p))
            {
                std::filesystem::remove(p, ec);
            }
        }
        // the deepest folders first (a path sorts after its parent)
        std::set<std::string> dirs;
        for (const auto& p : made)
        {
            if (std::filesystem::is_directory(p, ec)) dirs.insert(p.string());
        }
        for (auto it = dirs.rbegin(); it != dirs.rend(); ++it)
        {
            if (std::filesystem::is_empty(*it, ec)) std::filesystem::remove(*it, ec);
        }
    }

public:

    //- Before the function objects are built: the files there now stay
    explicit postProcessingGuard(const Time& runTime)
    {
        if (!Pstream::master()) return;
        state& s = guard();
        s.root = std::filesystem::path(runTime.globalPath()/"postProcessing");
        s.before.clear();
        for (const auto& p : entries(s.root)) s.before.insert(p.string());
        if (std::filesystem::exists(s.root)) s.before.insert(s.root.string());
        static const bool registered = (std::atexit(atExit) == 0);
        s.armed = registered;
        // (not in place of a handler of OpenFOAM's: stopAtWriteNowSignal 15)
        struct sigaction current;
        if (Pstream::parRun() && ::sigaction(SIGTERM, nullptr, &current) == 0 && current.sa_handler == SIG_DFL)
        {
            static const bool terminate = (std::signal(SIGTERM, onTerminate) != SIG_ERR);
            (void)terminate;
        }
    }

    //- The run ended normally: keep every file
    void finished() const
    {
        guard().armed = false;
    }
};

} // End namespace slurry
} // End namespace Foam

#endif
