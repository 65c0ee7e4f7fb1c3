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

#include "granularViscosityModel.H"
#include "granularInput.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(granularViscosityModel, 0);
}

const Foam::word Foam::granularViscosityModel::IName("I");
const Foam::word Foam::granularViscosityModel::muName("muI");
const Foam::word Foam::granularViscosityModel::nuName("nuGranular");


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The header of a field the model computes and writes (not read: it is
// derived from U and p on every correction)
Foam::IOobject writtenField
(
    const Foam::word& name,
    const Foam::volVectorField& U
)
{
    return Foam::IOobject
    (
        name,
        U.time().timeName(),
        U.db(),
        Foam::IOobject::NO_READ,
        Foam::IOobject::AUTO_WRITE
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::dictionary&
Foam::granularViscosityModel::selectCoeffs() const
{
    for (const word& dictName : coeffsDictNames_)
    {
        if (viscosityProperties_.isDict(dictName, keyType::LITERAL))
        {
            return viscosityProperties_.subDict(dictName);
        }
    }

    return viscosityProperties_;
}


void Foam::granularViscosityModel::setRest()
{
    I_ == dimensionedScalar(dimless, Zero);
    mu_ == dimensionedScalar("muStatic", dimless, frictionLaw_->muStatic());
    nu_ == dimensionedScalar("nuMax", dimViscosity, nuMax_);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::granularViscosityModel::readCommon()
{
    using namespace granularInput;

    coeffs_ = selectCoeffs();

    if (coeffs_.name() == viscosityProperties_.name())
    {
        Info<< "    " << type() << ": no sub-dictionary " << coeffsDictNames_
            << " in " << viscosityProperties_.name() << ": reading the"
            << " coefficients from the phase dictionary itself" << endl;
    }

    frictionLaw_ = frictionLaw::New(coeffs_);

    d_ = getScalarInRange
    (
        coeffs_, "d", dimLength, interval::gt(0),
        "the particle diameter d [m], d > 0"
    );

    rhoP_ = getScalarInRange
    (
        coeffs_, "rho_p", dimDensity, interval::gt(0),
        "the particle density rho_p [kg/m3], rho_p > 0"
    );

    nuMax_ = getScalarInRangeOrDefault
    (
        coeffs_, "nuMax", dimViscosity, nuMaxDefault_, interval::gt(0),
        "the cap nuMax of the granular kinematic viscosity [m2/s], nuMax > 0"
    );

    pName_ = getWordOrDefault
    (
        coeffs_, "p", "p",
        "the name of the pressure field (a volScalarField in Pa)"
    );

    rhoGrain_ = getScalarInRange
    (
        viscosityProperties_, "rho", dimDensity, interval::gt(0),
        "the bulk density rho of the granular phase [kg/m3], rho > 0"
    );

    // Optional: -1 if absent, else checked against rho and rho_p
    phiSolid_ = getScalarInRangeOrDefault
    (
        coeffs_, "phi", dimless, -1, interval::gtLe(0, 1),
        "the solid fraction phi [-], 0 < phi <= 1"
    );

    if (phiSolid_ > 0)
    {
        const scalar rhoBulk = phiSolid_*rhoP_;
        const scalar relDiff = mag(rhoGrain_ - rhoBulk)/rhoBulk;

        if (!(relDiff <= 0.01))
        {
            FatalIOErrorInFunction(coeffs_)
                << "Inconsistent densities: entry 'rho' = " << rhoGrain_
                << " of dictionary " << viscosityProperties_.name()
                << " differs from 'phi' x 'rho_p' = " << phiSolid_ << " x "
                << rhoP_ << " = " << rhoBulk << " (dictionary "
                << coeffs_.name() << ") by " << 100*relDiff << "%." << nl
                << "Allowed: |rho - phi rho_p| <= 1% of phi rho_p"
                << " (or remove the optional entry 'phi')" << nl
                << exit(FatalIOError);
        }
    }
}


void Foam::granularViscosityModel::checkUnused
(
    const wordList& extraKeys
) const
{
    // Coefficients given directly in the phase dictionary: that has other
    // entries too, nothing to check
    if (coeffs_.name() == viscosityProperties_.name())
    {
        return;
    }

    wordList allowed(frictionLaw_->keywords());
    allowed.append(wordList({"d", "rho_p", "nuMax", "phi", "p"}));
    allowed.append(extraKeys);

    granularInput::checkKeywords(coeffs_, allowed);
}


void Foam::granularViscosityModel::writeCommonInfo() const
{
    Info<< "    " << type() << " granular viscosity for phase "
        << viscosityProperties_.dictName() << ", coefficients from "
        << coeffs_.name() << nl << "        ";
    frictionLaw_->writeInfo(Info);
    Info<< "        d " << d_ << " m, rho_p " << rhoP_ << " kg/m3, rho "
        << rhoGrain_ << " kg/m3";
    if (phiSolid_ > 0)
    {
        Info<< ", phi " << phiSolid_;
    }
    Info<< ", nuMax " << nuMax_ << " m2/s (etaMax " << etaMax() << " Pa s)"
        << ", pressure field " << pName_ << nl
        << "        fields " << IName << ", " << muName << ", " << nuName
        << endl;
}


Foam::scalar Foam::granularViscosityModel::inertialNumberFromPressure
(
    const scalar gammaDot,
    const scalar pGrain
) const
{
    const scalar sqrtP = sqrt(max(pGrain, scalar(0))/rhoP_);

    return min(d_*max(gammaDot, scalar(0))/max(sqrtP, ROOTVSMALL), VGREAT);
}


Foam::label Foam::granularViscosityModel::evaluateFields
(
    const scalarField& gammaDot,
    const scalarField& p,
    scalarField& I,
    scalarField& mu,
    scalarField& nu
) const
{
    const scalar etaCap = etaMax();
    label nCapped = 0;

    forAll(nu, i)
    {
        scalar eta;
        evaluate(gammaDot[i], p[i], I[i], mu[i], eta);
        nu[i] = eta/rhoGrain_;

        if (eta >= etaCap)
        {
            ++nCapped;
        }
    }

    return nCapped;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularViscosityModel::granularViscosityModel
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi,
    const wordList& coeffsDictNames,
    const scalar nuMaxDefault
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    coeffsDictNames_(coeffsDictNames),
    nuMaxDefault_(nuMaxDefault),
    pMissingReported_(false),
    pFoundReported_(false),
    capReported_(false),
    coeffs_(),
    frictionLaw_(),
    d_(0),
    rhoP_(0),
    rhoGrain_(0),
    nuMax_(nuMaxDefault),
    phiSolid_(-1),
    pName_("p"),
    I_
    (
        writtenField(IName, U),
        U.mesh(),
        dimensionedScalar(dimless, Zero),
        calculatedFvPatchScalarField::typeName
    ),
    mu_
    (
        writtenField(muName, U),
        U.mesh(),
        dimensionedScalar(dimless, Zero),
        calculatedFvPatchScalarField::typeName
    ),
    nu_
    (
        writtenField(nuName, U),
        U.mesh(),
        dimensionedScalar("nuMax", dimViscosity, nuMaxDefault),
        calculatedFvPatchScalarField::typeName
    )
{
    // The field names are fixed: a second granular phase (or any other
    // object of these names) would silently not be registered
    for (const volScalarField* fieldPtr : {&I_, &mu_, &nu_})
    {
        if (U.db().cfindObject<volScalarField>(fieldPtr->name()) != fieldPtr)
        {
            FatalIOErrorInFunction(viscosityProperties_)
                << "Cannot register the field " << fieldPtr->name()
                << " of the granular viscosity of phase "
                << viscosityProperties_.dictName()
                << ": an object of that name exists already (only one"
                << " phase can use a granular viscosity model)" << nl
                << exit(FatalIOError);
        }
    }

    readCommon();
    setRest();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::FixedList<Foam::scalar, 3> Foam::granularViscosityModel::IMuEta
(
    const scalar gammaDot,
    const scalar p
) const
{
    FixedList<scalar, 3> values;
    evaluate(gammaDot, p, values[0], values[1], values[2]);
    return values;
}


void Foam::granularViscosityModel::correct()
{
    const volScalarField* pPtr =
        U_.db().cfindObject<volScalarField>(pName_);

    if (!pPtr)
    {
        if (!pMissingReported_)
        {
            Info<< type() << " (phase " << viscosityProperties_.dictName()
                << "): no pressure field " << pName_ << " yet: granular"
                << " viscosity at rest, nu = nuMax = " << nuMax_
                << " m2/s, until it exists" << endl;
            pMissingReported_ = true;
        }
        setRest();
        return;
    }

    const volScalarField& p = *pPtr;

    if (p.dimensions() != dimPressure)
    {
        FatalIOErrorInFunction(coeffs_)
            << "The pressure field " << pName_ << " (entry 'p' of "
            << coeffs_.name() << ") has the dimensions " << p.dimensions()
            << "; the granular viscosity needs a pressure in Pa "
            << dimPressure << nl << exit(FatalIOError);
    }

    if (!pFoundReported_)
    {
        Info<< type() << " (phase " << viscosityProperties_.dictName()
            << "): using the pressure field " << pName_ << endl;
        pFoundReported_ = true;
    }

    const tmp<volScalarField> tgammaDot(strainRate());
    const volScalarField& gammaDot = tgammaDot();

    // Cells, then boundary faces from the boundary values of gammaDot and p
    const label nCapped = evaluateFields
    (
        gammaDot.primitiveField(),
        p.primitiveField(),
        I_.primitiveFieldRef(),
        mu_.primitiveFieldRef(),
        nu_.primitiveFieldRef()
    );

    forAll(nu_.boundaryField(), patchi)
    {
        evaluateFields
        (
            gammaDot.boundaryField()[patchi],
            p.boundaryField()[patchi],
            I_.boundaryFieldRef()[patchi],
            mu_.boundaryFieldRef()[patchi],
            nu_.boundaryFieldRef()[patchi]
        );
    }

    // Coupled patches (processor, cyclic): interpolated from the cells
    I_.correctBoundaryConditions();
    mu_.correctBoundaryConditions();
    nu_.correctBoundaryConditions();

    if (warnCap() && !capReported_)
    {
        const label nCappedTotal = returnReduce(nCapped, sumOp<label>());

        if (nCappedTotal)
        {
            WarningInFunction
                << type() << " (phase " << viscosityProperties_.dictName()
                << "): the cap nuMax = " << nuMax_ << " m2/s binds in "
                << nCappedTotal << " cells: there the viscosity is the"
                << " constant cap, which admits a rigid capped plug; raise"
                << " nuMax (entry 'nuMax' of " << coeffs_.name() << ")"
                << nl << "    (reported once)" << endl;
            capReported_ = true;
        }
    }

    if (debug)
    {
        Info<< type() << ": I " << gMin(I_) << " .. " << gMax(I_)
            << ", mu " << gMin(mu_) << " .. " << gMax(mu_)
            << ", nu " << gMin(nu_) << " .. " << gMax(nu_) << " m2/s, "
            << returnReduce(nCapped, sumOp<label>()) << " cells capped"
            << endl;
    }
}


bool Foam::granularViscosityModel::read
(
    const dictionary& viscosityProperties
)
{
    viscosityModel::read(viscosityProperties);

    readCommon();

    return true;
}


// ************************************************************************* //
