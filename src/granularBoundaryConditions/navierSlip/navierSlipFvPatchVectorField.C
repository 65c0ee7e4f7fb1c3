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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::navierSlipFvPatchVectorField::readSlipLength
(
    const dictionary& dict
)
{
    using namespace granularInput;

    inDiameters_ =
        !eitherKeyword
        (
            dict, "slipLength", "slipLengthInDiameters",
            "slipLength [m] (>= 0 or inf) or slipLengthInDiameters"
            " (>= 0 or inf) with d [m] (> 0)"
        );

    if (!inDiameters_)
    {
        slipLength_ = getScalarInRangeOrInf
        (
            dict, "slipLength", dimLength, interval::ge(0),
            "the navierSlip slip length [m], slipLength >= 0 or the word"
            " inf (full slip)"
        );
        slipLengthInDiameters_ = 0;
        d_ = 0;
        fullSlip_ = !std::isfinite(slipLength_);
    }
    else
    {
        slipLengthInDiameters_ = getScalarInRangeOrInf
        (
            dict, "slipLengthInDiameters", dimless, interval::ge(0),
            "the navierSlip slip length in grain diameters,"
            " slipLengthInDiameters >= 0 or the word inf (full slip)"
        );
        d_ = getScalarInRange
        (
            dict, "d", dimLength, interval::gt(0),
            "the grain diameter d [m] of slipLengthInDiameters, d > 0"
        );
        fullSlip_ = !std::isfinite(slipLengthInDiameters_);
        slipLength_ = slipLengthInDiameters_*d_;
    }

    // Full slip is held by the flag; the lengths are then written as inf
    if (fullSlip_)
    {
        slipLength_ = 0;
        slipLengthInDiameters_ = 0;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    slipLength_(0),
    fullSlip_(false),
    inDiameters_(false),
    slipLengthInDiameters_(0),
    d_(0)
{
    refValue() = Zero;
}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    slipLength_(0),
    fullSlip_(false),
    inDiameters_(false),
    slipLengthInDiameters_(0),
    d_(0)
{
    patchType() = dict.lookupOrDefault<word>("patchType", word::null);

    readSlipLength(dict);

    // The wall velocity is tangential to the wall: refValue is zero
    refValue() = Zero;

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
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    slipLength_(ptf.slipLength_),
    fullSlip_(ptf.fullSlip_),
    inDiameters_(ptf.inDiameters_),
    slipLengthInDiameters_(ptf.slipLengthInDiameters_),
    d_(ptf.d_)
{}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const navierSlipFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    slipLength_(ptf.slipLength_),
    fullSlip_(ptf.fullSlip_),
    inDiameters_(ptf.inDiameters_),
    slipLengthInDiameters_(ptf.slipLengthInDiameters_),
    d_(ptf.d_)
{}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const navierSlipFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    slipLength_(ptf.slipLength_),
    fullSlip_(ptf.fullSlip_),
    inDiameters_(ptf.inDiameters_),
    slipLengthInDiameters_(ptf.slipLengthInDiameters_),
    d_(ptf.d_)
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

    if (fullSlip_)
    {
        f = 0;
    }
    else
    {
        f = 1.0/(1.0 + slipLength_*patch().deltaCoeffs());
    }

    partialSlipFvPatchVectorField::updateCoeffs();
}


void Foam::navierSlipFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);

    if (inDiameters_)
    {
        if (fullSlip_)
        {
            os.writeEntry("slipLengthInDiameters", word("inf"));
        }
        else
        {
            os.writeEntry("slipLengthInDiameters", slipLengthInDiameters_);
        }
        os.writeEntry("d", d_);
    }
    else
    {
        if (fullSlip_)
        {
            os.writeEntry("slipLength", word("inf"));
        }
        else
        {
            os.writeEntry("slipLength", slipLength_);
        }
    }

    writeEntry("value", os);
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
