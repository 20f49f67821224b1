/*---------------------------------------------------------------------------*\
  slurryFoam                                   SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    Foam::slurry::windowTrend

Description
    The steady-state test shared by channelStats and channelFlowState: is a
    quantity, sampled as the means of consecutive windows of equal length,
    steady?

    Two windows whose means agree within a tolerance are not enough when the
    flow approaches its steady state slowly: a channel spins up on its
    viscous time (W/pi)^2/nu, 1.6 s for water in a 4 mm slot, and two 0.2 s
    windows of such an approach differ by only a ninth of what is still to
    come. So, with projectDrift, the test also continues the drift: with d2
    the last difference of window means and d1 the one before, an
    exponential approach shrinks the differences by the same factor
    q = d2/d1 every window, and what is still to come beyond the last
    window is their geometric sum d2 q/(1 - q) (Aitken's extrapolation).
    The quantity is steady when
      - the last two means agree within tol (|d2| <= tol max(|m2|, |m3|)),
      - and, with projectDrift, the drift's continuation is within tol too:
        d2 q/(1 - q) while the differences shrink (0 < q < 1), 2 d2 (the
        same difference over two more windows) when they do not (q >= 1),
        none when the last difference has the other sign (the means
        fluctuate about a level).
    With projectDrift a third window is needed before anything is steady.
    The projected level m3 + (the continuation) is returned for the report.

    Noise: when the window means only fluctuate, q is a ratio of two random
    differences: with the same sign and |q| >= 1 (one case in four) the
    last difference must be within half the tolerance, and with q just
    below 1 the projection is large and postpones the verdict by a window.
    Choose windows long enough that the noise of their means is well
    below the tolerance.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef slurryWindowTrend_H
#define slurryWindowTrend_H

#include "scalar.H"

namespace Foam
{
namespace slurry
{

struct windowTrendResult
{
    //- The steady-state verdict
    bool steady;
    //- The last two means within tol (the two-window test alone)
    bool close;
    //- The level the drift projects to (the last mean without a drift or
    //  without projectDrift; meaningful when steady)
    scalar projected;
};

//- m1, m2, m3: the last three window means, oldest first (m1 unused, and
//  may be anything, when haveM1 is false)
inline windowTrendResult windowTrend
(
    const scalar m1,
    const bool haveM1,
    const scalar m2,
    const scalar m3,
    const scalar tol,
    const bool projectDrift
)
{
    const scalar scale = max(mag(m2), mag(m3));
    const scalar d2 = m3 - m2;
    if (mag(d2) > tol*scale) return {false, false, m3};
    // Identical means (a quantity at rest, or nothing to measure)
    if (!projectDrift || d2 == 0) return {true, true, m3};
    if (!haveM1) return {false, true, m3};
    const scalar d1 = m2 - m1;
    // The difference changed sign: fluctuations about a level
    if (d1*d2 <= 0) return {true, true, m3};
    const scalar q = d2/d1;
    // A drift that does not shrink: continued as it is over two more
    // windows (noise about a level passes when the last difference is
    // within half the tolerance; a steady drift of that size does not)
    const scalar toCome = q >= 1 ? 2*d2 : d2*q/(1 - q);
    return {mag(toCome) <= tol*scale, true, m3 + toCome};
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
