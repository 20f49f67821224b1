/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    A standard error that never fails, for slurryDemFoam and seedParticles.

    OpenFOAM v1912 writes every fatal message to Perr (std::cerr) and checks
    the stream after each item. When that write fails (the log on a full
    disk, stderr on /dev/full), the check raises a FatalIOError whose exit()
    writes to Perr again, and so on until the stack overflows: the run died
    of a segmentation fault (exit 139) instead of exit 1, and the
    postProcessing guard's exit handler never ran. Here std::cerr writes
    with write(2) and reports no failure: a message that cannot be written
    is lost (there is nowhere to put it), and the error ends the process
    with its exit code as it should.

\*---------------------------------------------------------------------------*/

#ifndef slurrySafeStderr_H
#define slurrySafeStderr_H

#include <cerrno>
#include <iostream>
#include <streambuf>
#include <unistd.h>

namespace Foam
{
namespace slurry
{

class safeStderrBuffer : public std::streambuf
{
    static void writeAll(const char* s, std::streamsize n)
    {
        while (n > 0)
        {
            const ssize_t done = ::write(STDERR_FILENO, s, size_t(n));
            if (done < 0 && errno == EINTR) continue;
            if (done <= 0) return;  // the disk is full or stderr is gone
            s += done;
            n -= done;
        }
    }

protected:
    int_type overflow(int_type c) override
    {
        if (!traits_type::eq_int_type(c, traits_type::eof()))
        {
            const char ch = traits_type::to_char_type(c);
            writeAll(&ch, 1);
        }
        return traits_type::not_eof(c);
    }

    std::streamsize xsputn(const char* s, std::streamsize n) override
    {
        writeAll(s, n);
        return n;
    }
};

//- Install it first thing in main(). The buffer is never deleted: static
//  destructors may still write to Perr at exit
inline void safeStderr()
{
    std::cerr.rdbuf(new safeStderrBuffer);
    std::cerr.clear();
}

} // End namespace slurry
} // End namespace Foam

#endif
