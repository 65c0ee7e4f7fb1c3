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
    Navier slip velocity condition with a mesh-independent slip length
    lambda [m]: on the wall u . n = 0 and u_t,wall = lambda du_t/dn.

    A partialSlip whose valueFraction f = 1/(1 + lambda deltaCoeffs) is
    recomputed per face in updateCoeffs() from the current deltaCoeffs, so
    refined, moved or changed meshes keep the same slip length (a fixed
    partialSlip beta is the slip length delta (1 - beta)/beta, which scales
    with the wall cell). lambda = 0 is no slip, the word inf full slip. The
    discretisation and its relation to the thesis' beta: doc/wallSlip.md.

Usage
    \table
        Property   | Description                                | Required | Default
        slipLength | slip length lambda [m]: >= 0 or inf        | either   |
        slipLengthInDiameters | slip length / d: >= 0 or inf    | or       |
        d          | grain diameter [m] > 0, only with slipLengthInDiameters | with it |
        value      | wall value (re-evaluated from the cells)   | no       |
    \endtable

    Exactly one of slipLength and slipLengthInDiameters must be given; bad
    input stops with a FatalIOError naming the keyword, the file and the
    allowed range.

    Example of the boundary condition specification (with
    libs ("libgranularBoundaryConditions.so") in the controlDict):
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

See also
    Foam::granularWallFvPatchVectorField
    Foam::partialSlipFvPatchField

SourceFiles
    navierSlipFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef navierSlipFvPatchVectorField_H
#define navierSlipFvPatchVectorField_H

#include "granularWallFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                 Class navierSlipFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class navierSlipFvPatchVectorField
:
    public granularWallFvPatchVectorField
{
    // Private Data

        //- The slip length as given
        struct slipLengthEntry
        {
            //- Slip length [m] (zero if fullSlip)
            scalar length = 0;

            //- Infinite slip length (full slip)
            bool fullSlip = false;

            //- Given in grain diameters: nDiameters and d (for write())
            bool inDiameters = false;
            scalar nDiameters = 0;
            scalar d = 0;

            slipLengthEntry() = default;

            //- Read and check slipLength or slipLengthInDiameters and d
            explicit slipLengthEntry(const dictionary& dict);

            //- Write the entries as given
            void write(Ostream& os) const;
        };

        slipLengthEntry slip_;


protected:

    // Protected Member Functions

        //- Write the slip length entries
        virtual void writeCoeffs(Ostream& os) const
        {
            slip_.write(os);
        }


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

        //- Construct by mapping onto a new patch
        navierSlipFvPatchVectorField
        (
            const navierSlipFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        navierSlipFvPatchVectorField(const navierSlipFvPatchVectorField&);

        //- Construct as copy setting internal field reference
        navierSlipFvPatchVectorField
        (
            const navierSlipFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new navierSlipFvPatchVectorField(*this)
            );
        }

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

        //- Slip length [m] (VGREAT for full slip)
        scalar slipLength() const
        {
            return slip_.fullSlip ? VGREAT : slip_.length;
        }

        //- True for an infinite slip length
        bool fullSlip() const
        {
            return slip_.fullSlip;
        }

        //- Update valueFraction = 1/(1 + lambda deltaCoeffs) per face
        virtual void updateCoeffs();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
