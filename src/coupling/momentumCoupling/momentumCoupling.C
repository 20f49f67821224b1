/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "momentumCoupling.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace slurry
{
    defineTypeNameAndDebug(momentumCoupling, 0);
    defineRunTimeSelectionTable(momentumCoupling, dictionary);
}
}


// * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::slurry::momentumCoupling>
Foam::slurry::momentumCoupling::New
(
    const dictionary& couplingDict, const fvMesh& mesh
)
{
    const word scheme
    (
        couplingDict.getOrDefault<word>("dragCoupling", "semiImplicit", keyType::LITERAL)
    );
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(scheme);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(couplingDict)
            << "keyword dragCoupling = " << scheme << " is not a valid choice in "
            << couplingDict.name() << "; valid: " << modelNames() << exit(FatalIOError);
    }
    return cstrIter()(couplingDict, mesh);
}


// ************************************************************************* //
