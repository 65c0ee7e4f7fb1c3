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

#include "airDamping.H"
#include "granularInput.H"
#include "fvmSup.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::airDamping::airDamping
(
    const volScalarField& alpha1,
    const dimensionedScalar& rho2,
    const dictionary& pimpleDict
)
:
    alpha1_(alpha1),
    rho2_(rho2),
    active_(false),
    timeScale_(0),
    alphaMax_(0.01)
{
    read(pimpleDict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::airDamping::read(const dictionary& pimpleDict)
{
    const dictionary* dictPtr = pimpleDict.findDict("airDamping");

    active_ = (dictPtr != nullptr);

    if (!active_)
    {
        return;
    }

    const dictionary& dict = *dictPtr;

    using namespace granularInput;

    timeScale_ = getScalarInRange
    (
        dict, "timeScale", dimTime, interval::gt(0),
        "the relaxation time of the air [s]"
    );

    alphaMax_ = getScalarInRangeOrDefault
    (
        dict, "alphaMax", dimless, 0.01, interval::gtLe(0, 0.5),
        "the grains' volume fraction from which on the air is not damped"
        " (default 0.01)"
    );

    for (const entry& e : dict)
    {
        if (e.keyword() != "timeScale" && e.keyword() != "alphaMax")
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in " << dict.name()
                << ": allowed entries are timeScale and alphaMax"
                << nl << exit(FatalIOError);
        }
    }
}


Foam::tmp<Foam::fvVectorMatrix> Foam::airDamping::Sp
(
    const volVectorField& U
) const
{
    const volScalarField c
    (
        "airDampingCoeff",
        rho2_*max(1 - alpha1_/alphaMax_, scalar(0))
       /dimensionedScalar("timeScale", dimTime, timeScale_)
    );

    return fvm::Sp(c, U);
}


void Foam::airDamping::writeInfo(Ostream& os) const
{
    if (active_)
    {
        os  << "Air damping: timeScale " << timeScale_ << " s where "
            << alpha1_.name() << " < " << alphaMax_ << nl;
    }
    else
    {
        os  << "Air damping: off" << nl;
    }
}


// ************************************************************************* //
