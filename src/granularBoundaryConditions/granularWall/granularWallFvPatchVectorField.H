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

Class
    Foam::granularWallFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    Abstract base of the granular wall conditions (navierSlip,
    coulombFriction): OpenFOAM's partialSlip with the wall at rest
    (refValue zero), whose valueFraction the derived condition sets per face
    in updateCoeffs(). It reads the optional patchType and writes the type,
    the condition's own entries (writeCoeffs) and the wall value, but not
    partialSlip's valueFraction, which the condition recomputes.

Usage
    A derived condition implements updateCoeffs() (setting valueFraction,
    then calling partialSlipFvPatchVectorField::updateCoeffs()) and
    writeCoeffs():
    \verbatim
    class myWallFvPatchVectorField
    :
        public granularWallFvPatchVectorField
    {
        virtual void writeCoeffs(Ostream& os) const;
        ...
    };
    \endverbatim

SourceFiles
    granularWallFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef granularWallFvPatchVectorField_H
#define granularWallFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
               Class granularWallFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class granularWallFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
protected:

    // Protected Member Functions

        //- Write the condition's own entries (between type and value)
        virtual void writeCoeffs(Ostream& os) const = 0;


public:

    // Constructors

        //- Construct from patch and internal field
        granularWallFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary (patchType)
        granularWallFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        granularWallFvPatchVectorField
        (
            const granularWallFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        granularWallFvPatchVectorField(const granularWallFvPatchVectorField&);

        //- Construct as copy setting internal field reference
        granularWallFvPatchVectorField
        (
            const granularWallFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );


    // Member Functions

        //- Write type, the condition's entries and value
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
