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
    Foam::navierSlipFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    Navier slip velocity condition with a mesh-independent slip length.

    On the wall (outward unit normal n, tangential projector I - n n)

        u . n    = 0
        u_t,wall = lambda (du_t/dn)            (du/dn into the fluid)

    with the slip length lambda [m] >= 0: lambda = 0 is no slip (adherence),
    lambda -> inf is full slip. Discretised with the patch's deltaCoeffs
    (1/delta, delta = wall-normal distance of the cell centre):

        u_t,wall (1 + lambda/delta) = (lambda/delta) u_t,c

        u_wall   = (1 - f) (I - n n) & u_c,   f = 1/(1 + lambda deltaCoeffs)

    i.e. OpenFOAM's partialSlip whose valueFraction f is recomputed per face
    in updateCoeffs() from the current deltaCoeffs (so moved or changed
    meshes keep the same slip length). The normal component and the
    tangential part are treated implicitly as in partialSlip
    (snGradTransformDiag), so a linear velocity profile next to the wall
    is represented exactly.

    Relation to the thesis' partial slip (partialSlip, valueFraction = beta,
    beta = 0 full slip, 1 adherence): beta corresponds to

        lambda = delta (1 - beta)/beta,   beta = 1/(1 + lambda/delta)

    so a fixed beta gives a slip length that scales with the wall cell size,
    whereas navierSlip keeps lambda fixed when the mesh is refined.

    The slip length is given either in metres (slipLength) or in grain
    diameters (slipLengthInDiameters with the diameter d; lambda = n d).
    The word inf (for either form) selects full slip (f = 0). See also
    doc/wallSlip.md.

Usage
    \table
        Property   | Description                                | Required | Default
        slipLength | slip length lambda [m]: >= 0 or inf        | either   |
        slipLengthInDiameters | slip length / d: >= 0 or inf    | or       |
        d          | grain diameter [m] > 0, only with slipLengthInDiameters | with it |
        value      | wall value (re-evaluated from the cells)   | no       |
    \endtable

    Exactly one of slipLength and slipLengthInDiameters must be given.
    Negative, missing or unreadable entries stop with a FatalIOError naming
    the keyword, the dictionary file and the allowed range.

    Example of the boundary condition specification:
    \verbatim
    walls
    {
        type            navierSlip;
        slipLength      1e-3;
        value           uniform (0 0 0);
    }

    endWall
    {
        type            navierSlip;
        slipLengthInDiameters 2;
        d               0.5e-3;
        value           uniform (0 0 0);
    }
    \endverbatim

    Load the library in the controlDict:
    \verbatim
    libs ("libgranularBoundaryConditions.so");
    \endverbatim

See also
    Foam::partialSlipFvPatchField
    Foam::transformFvPatchField

SourceFiles
    navierSlipFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef navierSlipFvPatchVectorField_H
#define navierSlipFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                 Class navierSlipFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class navierSlipFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    // Private data

        //- Slip length [m] (meaningless if fullSlip_)
        scalar slipLength_;

        //- Infinite slip length (full slip)
        bool fullSlip_;

        //- Slip length was given in diameters (for write())
        bool inDiameters_;

        //- Slip length in diameters (if inDiameters_)
        scalar slipLengthInDiameters_;

        //- Grain diameter [m] (if inDiameters_)
        scalar d_;


    // Private Member Functions

        //- Read the slip length entries of the dictionary
        void readSlipLength(const dictionary& dict);


public:

    //- Runtime type information
    TypeName("navierSlip");


    // Constructors

        //- Construct from patch and internal field (no slip)
        navierSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        navierSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping given navierSlipFvPatchVectorField
        //  onto a new patch
        navierSlipFvPatchVectorField
        (
            const navierSlipFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        navierSlipFvPatchVectorField
        (
            const navierSlipFvPatchVectorField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new navierSlipFvPatchVectorField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        navierSlipFvPatchVectorField
        (
            const navierSlipFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new navierSlipFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        // Access

            //- Slip length [m] (VGREAT for full slip)
            scalar slipLength() const
            {
                return fullSlip_ ? VGREAT : slipLength_;
            }

            //- True for an infinite slip length
            bool fullSlip() const
            {
                return fullSlip_;
            }


        // Evaluation functions

            //- Update valueFraction = 1/(1 + lambda deltaCoeffs) per face
            virtual void updateCoeffs();


        //- Write type, slip length entries and value
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
