/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::caseLock

Description
    One solver per case folder: an exclusive flock on
    <case>/.slurryDemFoam.lock, held while the solver runs (by the master
    of a parallel run). The kernel drops the lock when the process ends,
    however it ends (a killed run leaves no stale lock: the file stays, the
    lock does not). A second solver started in the folder stops, naming the
    folder and the pid of the one running.

\*---------------------------------------------------------------------------*/

#ifndef slurryCaseLock_H
#define slurryCaseLock_H

#include "Time.H"
#include "OSspecific.H"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <unistd.h>

namespace Foam
{
namespace slurry
{

class caseLock
{
    int fd_;

public:

    explicit caseLock(const Time& runTime)
    :
        fd_(-1)
    {
        if (!Pstream::master()) return;
        const fileName file(runTime.globalPath()/".slurryDemFoam.lock");
        fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd_ < 0)
        {
            FatalErrorInFunction
                << "cannot open the lock file " << file << ": " << std::strerror(errno)
                << "; the case folder must be writable" << exit(FatalError);
        }
        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
        {
            char buf[64] = {0};
            const ssize_t got = ::pread(fd_, buf, sizeof(buf) - 1, 0);
            const std::string other(got > 0 ? std::string(buf, size_t(got)) : std::string("?"));
            FatalErrorInFunction
                << "another slurryDemFoam (pid " << other.substr(0, other.find('\n')).c_str()
                << ") is running in the case folder " << runTime.globalPath()
                << " (it holds " << file << "): two solvers in one folder would mix their"
                << " output." << nl << "    Wait for it to end or stop it, or run in a"
                << " copy of the case" << exit(FatalError);
        }
        const std::string pid(std::to_string(::getpid()) + "\n");
        if (::ftruncate(fd_, 0) == 0)
        {
            const ssize_t written = ::pwrite(fd_, pid.c_str(), pid.size(), 0);
            (void)written;
        }
    }

    ~caseLock()
    {
        if (fd_ >= 0) ::close(fd_);
    }

    caseLock(const caseLock&) = delete;
    void operator=(const caseLock&) = delete;
};

} // End namespace slurry
} // End namespace Foam

#endif
