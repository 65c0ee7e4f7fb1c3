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

#include "granularWallFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularWallFvPatchVectorField::granularWallFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF)
{
    refValue() = Zero;
}


Foam::granularWallFvPatchVectorField::granularWallFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF)
{
    patchType() = dict.lookupOrDefault<word>("patchType", word::null);

    // The wall is at rest and the wall velocity tangential
    refValue() = Zero;
}


Foam::granularWallFvPatchVectorField::granularWallFvPatchVectorField
(
    const granularWallFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper)
{}


Foam::granularWallFvPatchVectorField::granularWallFvPatchVectorField
(
    const granularWallFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf)
{}


Foam::granularWallFvPatchVectorField::granularWallFvPatchVectorField
(
    const granularWallFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularWallFvPatchVectorField::write(Ostream& os) const
{
    // Not partialSlip's write: valueFraction is recomputed, not an input
    fvPatchVectorField::write(os);
    writeCoeffs(os);
    writeEntry("value", os);
}


// ************************************************************************* //
