/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | rotatingGranularInterFoam
   \\    /   O peration     |
    \\  /    A nd           | An add-on to OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
    GPL-3.0-or-later.

    It is free software: you can redistribute it and/or modify it under the
    terms of the GNU General Public License as published by the Free Software
    Foundation, either version 3 of the License, or (at your option) any
    later version. It is distributed in the hope that it will be useful, but
    WITHOUT ANY WARRANTY; see <http://www.gnu.org/licenses/>.

\*---------------------------------------------------------------------------*/

#include "muIRegularised.H"
#include "granularInput.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(muIRegularised, 0);
    addToRunTimeSelectionTable(viscosityModel, muIRegularised, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::viscosityModels::muIRegularised::readRegularisation()
{
    using namespace granularInput;

    lambdaEta_ = getScalarInRangeOrDefault
    (
        coeffs_, "lambda_eta", dimless/dimTime, 1e-3, interval::gt(0),
        "the strain-rate regularisation lambda_eta [1/s], lambda_eta > 0"
    );

    lambdaP_ = getScalarInRangeOrDefault
    (
        coeffs_, "lambda_p", dimPressure, 1e-3, interval::gt(0),
        "the pressure regularisation lambda_p [Pa], lambda_p > 0"
    );

    checkUnused(wordList({"lambda_eta", "lambda_p"}));
    writeCommonInfo();
    Info<< "        lambda_eta " << lambdaEta_ << " 1/s, lambda_p "
        << lambdaP_ << " Pa" << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::muIRegularised::muIRegularised
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    granularViscosityModel
    (
        name,
        viscosityProperties,
        U,
        phi,
        wordList({typeName + "Coeffs", "muICoeffs"}),
        1e6                                 // nuMax default: no cap
    ),
    lambdaEta_(1e-3),
    lambdaP_(1e-3)
{
    readRegularisation();
    correct();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::viscosityModels::muIRegularised::pReg
(
    const scalar p
) const
{
    const scalar s = hypot(p, lambdaP_);

    // (p + s)/2, for p < 0 written as lambda_p^2/(2 (s - p)): no
    // cancellation, positive
    return (p >= 0) ? 0.5*(p + s) : 0.5*sqr(lambdaP_)/(s - p);
}


void Foam::viscosityModels::muIRegularised::evaluate
(
    const scalar gammaDot,
    const scalar p,
    scalar& I,
    scalar& mu,
    scalar& eta
) const
{
    const scalar g = max(gammaDot, scalar(0));
    const scalar pr = pReg(p);

    I = inertialNumberFromPressure(g, pr);
    mu = frictionLaw_->mu(I);

    // hypot(g, lambda_eta) >= lambda_eta > 0
    eta = min(mu*pr/hypot(g, lambdaEta_), etaMax());
}


bool Foam::viscosityModels::muIRegularised::read
(
    const dictionary& viscosityProperties
)
{
    granularViscosityModel::read(viscosityProperties);
    readRegularisation();

    return true;
}


// ************************************************************************* //
