/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The drag laws: thin run-time selectable wrappers of the pure closures
    of src/dem (slurryDem/closures/Drag.hpp), tested there.

\*---------------------------------------------------------------------------*/

#include "dragModel.H"
#include "addToRunTimeSelectionTable.H"
#include "checkedDict.H"
#include "slurryDem/closures/Drag.hpp"

namespace Foam
{
namespace slurry
{
    namespace dem = ::slurry::dem;
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);

//- Ergun below eps 0.8, Wen-Yu above (Bouillard et al. 1989)
class ErgunWenYu : public dragModel
{
public:
    TypeName("ErgunWenYu");
    explicit ErgunWenYu(const dictionary& coeffs)
    {
        checkedDict(coeffs).checkUnknown(" (ErgunWenYu has no coefficients)");
    }
    scalar K(scalar eps, scalar slip, scalar d, scalar rho, scalar mu) const
    {
        return dem::closures::ergunWenYuK(eps, slip, d, rho, mu);
    }
};

//- Di Felice 1994
class DiFelice : public dragModel
{
public:
    TypeName("DiFelice");
    explicit DiFelice(const dictionary& coeffs)
    {
        checkedDict(coeffs).checkUnknown(" (DiFelice has no coefficients)");
    }
    scalar K(scalar eps, scalar slip, scalar d, scalar rho, scalar mu) const
    {
        return dem::closures::diFeliceK(eps, slip, d, rho, mu);
    }
};

    defineTypeNameAndDebug(ErgunWenYu, 0);
    addToRunTimeSelectionTable(dragModel, ErgunWenYu, dictionary);
    defineTypeNameAndDebug(DiFelice, 0);
    addToRunTimeSelectionTable(dragModel, DiFelice, dictionary);
}
}


Foam::autoPtr<Foam::slurry::dragModel>
Foam::slurry::dragModel::New(const dictionary& couplingDict)
{
    const word modelType
    (
        couplingDict.getOrDefault<word>("dragModel", "ErgunWenYu")
    );
    Info<< "Selecting dragModel " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(couplingDict)
            << "Unknown dragModel " << modelType << nl << nl
            << "Valid dragModels :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    // The coefficients only (an empty dictionary when none are given)
    const dictionary coeffs(modelCoeffs(couplingDict, modelType));
    return cstrIter()(coeffs);
}
