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

#include "wallSlipCheck.H"
#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The range of beta over every processor's faces of the patch
struct betaRange
{
    Foam::scalar min;
    Foam::scalar max;
    bool finite;

    bool good() const
    {
        return finite && min >= 0 && max <= 1;
    }
};


betaRange range(const Foam::scalarField& beta)
{
    using namespace Foam;

    // Patches may be empty on some processors: reduce over all
    betaRange r{GREAT, -GREAT, true};
    forAll(beta, facei)
    {
        r.finite = r.finite && std::isfinite(beta[facei]);
        r.min = Foam::min(r.min, beta[facei]);
        r.max = Foam::max(r.max, beta[facei]);
    }
    reduce(r.min, minOp<scalar>());
    reduce(r.max, maxOp<scalar>());
    reduce(r.finite, andOp<bool>());
    return r;
}


// The partialSlip valueFraction of patch field Up, nullptr for another type
const Foam::scalarField* partialSlipBeta(const Foam::fvPatchVectorField& Up)
{
    using namespace Foam;

    if (!isA<partialSlipFvPatchVectorField>(Up))
    {
        return nullptr;
    }
    return &refCast<const partialSlipFvPatchVectorField>(Up).valueFraction();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallSlipCheck::wallSlipCheck(const volVectorField& U)
:
    U_(U)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallSlipCheck::check() const
{
    forAll(U_.boundaryField(), patchi)
    {
        const fvPatchVectorField& Up = U_.boundaryField()[patchi];
        const scalarField* beta = partialSlipBeta(Up);

        if (!beta)
        {
            continue;
        }

        const betaRange r(range(*beta));

        if (!r.good())
        {
            FatalIOError
            (
                FUNCTION_NAME, __FILE__, __LINE__, U_.objectPath(), -1
            )   << "Entry 'valueFraction' of the partialSlip patch "
                << Up.patch().name() << " in " << U_.objectPath()
                << " is out of range (min " << r.min << ", max " << r.max
                << (r.finite ? "" : ", not finite") << "): the wall-slip"
                << " coefficient beta, allowed range 0 (full slip) <= beta"
                << " <= 1 (no slip)" << nl
                << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
