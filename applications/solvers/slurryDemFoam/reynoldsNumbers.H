/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    At every write: the channel Reynolds number D_h U/nu (D_h = 4 V/A_wall,
    2 W for a plane channel; U the mean interstitial fluid velocity
    sum(eps U V)/sum(eps V)) and the largest grain Reynolds number
    eps |U_cell - v| d/nu, as the drag closures define it (nu molecular);
    a warning, once, when the channel's exceeds the laminar range and the
    carrier is laminar (laminarCarrier, createTurbulence.H).

\*---------------------------------------------------------------------------*/

if (hydraulicDiameter > 0)
{
    const scalarField& V = mesh.V();
    const scalarField& eps = porosity.primitiveField();
    const scalar fluidVolume = gSum(eps*V);
    const vector Umean = gSum(eps*V*U.primitiveField())/fluidVolume;
    const scalar nuMean = gSum(eps*V*nu.primitiveField())/fluidVolume;
    const scalar channelRe = hydraulicDiameter*mag(Umean)/nuMean;

    scalar grainRe = 0;
    if (particles)
    {
        // each grain's cell as the coupling located it (no mesh search)
        const labelList cells(particles->cells());
        const vectorField v(particles->velocities());
        const scalarField r(particles->radii());
        forAll(cells, i)
        {
            const label c = cells[i];
            if (c < 0) continue;
            grainRe = max(grainRe, eps[c]*mag(U[c] - v[i])*2*r[i]/nu[c]);
        }
        reduce(grainRe, maxOp<scalar>());
    }

    Info<< "Reynolds numbers: channel D_h U/nu = " << channelRe
        << " (D_h = 4 V/A_wall = " << hydraulicDiameter << " m, 2 W for a plane"
        << " channel; mean fluid velocity " << mag(Umean) << " m/s)";
    if (particles)
    {
        Info<< ", largest grain eps |U - v| d/nu = " << grainRe;
    }
    Info<< endl;

    if (laminarCarrier && channelRe > laminarReynoldsLimit && !laminarRangeWarned)
    {
        laminarRangeWarned = true;
        WarningInFunction
            << "the channel Reynolds number D_h U/nu = " << channelRe
            << " (D_h " << hydraulicDiameter << " m, mean fluid velocity "
            << mag(Umean) << " m/s, nu " << nuMean << " m2/s) at time "
            << runTime.timeName() << " is above the laminar range of channel"
            << " flow (" << laminarReynoldsLimit << "), and the carrier is"
            << " laminar (simulationType laminar, or no constant/"
            << turbulenceModel::propertiesName << "): the wall shear and the"
            << " fluid velocities are the laminar ones, an underestimate of the"
            << " friction of a turbulent channel. A RAS model (kEpsilon or"
            << " kOmegaSST, with wall functions instead of poiseuilleWall) is"
            << " selected in constant/" << turbulenceModel::propertiesName
            << " (README, \"Turbulence\"). (Reported once.)" << endl;
    }
}
