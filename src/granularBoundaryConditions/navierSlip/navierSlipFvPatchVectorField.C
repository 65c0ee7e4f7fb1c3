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

#include "navierSlipFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "granularInput.H"

// * * * * * * * * * * * * * * * Private Classes  * * * * * * * * * * * * * //

Foam::navierSlipFvPatchVectorField::slipLengthEntry::slipLengthEntry
(
    const dictionary& dict
)
{
    using namespace granularInput;

    inDiameters =
        !eitherKeyword
        (
            dict, "slipLength", "slipLengthInDiameters",
            "slipLength [m] (>= 0 or inf) or slipLengthInDiameters"
            " (>= 0 or inf) with d [m] (> 0)"
        );

    if (!inDiameters)
    {
        length = getScalarInRangeOrInf
        (
            dict, "slipLength", dimLength, interval::ge(0),
            "the navierSlip slip length [m], slipLength >= 0 or the word"
            " inf (full slip)"
        );
        fullSlip = !std::isfinite(length);
    }
    else
    {
        nDiameters = getScalarInRangeOrInf
        (
            dict, "slipLengthInDiameters", dimless, interval::ge(0),
            "the navierSlip slip length in grain diameters,"
            " slipLengthInDiameters >= 0 or the word inf (full slip)"
        );
        d = getScalarInRange
        (
            dict, "d", dimLength, interval::gt(0),
            "the grain diameter d [m] of slipLengthInDiameters, d > 0"
        );
        fullSlip = !std::isfinite(nDiameters);
        length = nDiameters*d;
    }

    // Full slip is held by the flag (and written as inf)
    if (fullSlip)
    {
        length = 0;
        nDiameters = 0;
    }
}


void Foam::navierSlipFvPatchVectorField::slipLengthEntry::write
(
    Ostream& os
) const
{
    const word key(inDiameters ? "slipLengthInDiameters" : "slipLength");

    if (fullSlip)
    {
        os.writeEntry(key, word("inf"));
    }
    else
    {
        os.writeEntry(key, inDiameters ? nDiameters : length);
    }

    if (inDiameters)
    {
        os.writeEntry("d", d);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    granularWallFvPatchVectorField(p, iF),
    slip_()
{}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    granularWallFvPatchVectorField(p, iF, dict),
    slip_(dict)
{
    // valueFraction from the slip length and the wall value from the cells
    evaluate();
}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const navierSlipFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    granularWallFvPatchVectorField(ptf, p, iF, mapper),
    slip_(ptf.slip_)
{}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const navierSlipFvPatchVectorField& ptf
)
:
    granularWallFvPatchVectorField(ptf),
    slip_(ptf.slip_)
{}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const navierSlipFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    granularWallFvPatchVectorField(ptf, iF),
    slip_(ptf.slip_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::navierSlipFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    // Recomputed every time: the mesh (and deltaCoeffs) may have changed
    scalarField& f = valueFraction();

    if (slip_.fullSlip)
    {
        f = 0;
    }
    else
    {
        f = 1.0/(1.0 + slip_.length*patch().deltaCoeffs());
    }

    partialSlipFvPatchVectorField::updateCoeffs();
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        navierSlipFvPatchVectorField
    );
}

// ************************************************************************* //
