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
    Foam::coulombFrictionFvPatchVectorField

Group
    grpWallBoundaryConditions

Description
    Coulomb friction of a granular wall: the wall holds the grains while the
    tangential stress it carries is below mu_w p, and lets them slide with
    the stress held at mu_w p beyond that; where p <= 0 it is free slip.

    A partialSlip decided per face from the no-slip stress of the current
    wall-cell velocity, tau_0 = mu_f |u_t,c| deltaCoeffs (mu_f = rho nu on
    the face): tau_0 <= mu_w p sticks (valueFraction 1, implicit), beyond
    that the face slides (valueFraction 0) with the wall value
    u_t,c - (mu_w p/(mu_f deltaCoeffs)) t, so that a sliding face carries
    exactly mu_w p. The state is decided again whenever U's boundary
    conditions are evaluated. The discretisation, why the switch does not
    chatter and the tests: doc/wallSlip.md section 4.

    The wall is at rest in the solver's frame. The condition needs
    registered fields p and nu (the interFoam family's; without them it
    stops at the first time step); with a density field rho, p and the
    stresses are in Pa, without one p is kinematic and mu_f = nu.

Usage
    \table
        Property   | Description                                | Required | Default
        mu_w       | wall friction coefficient, >= 0            | either   |
        wallFrictionAngle | wall friction angle [deg], 0 <= . < 90: mu_w = tan(angle) | or |
        p          | name of the pressure field                 | no       | p
        rho        | name of the density field (if present)     | no       | rho
        nu         | name of the kinematic viscosity field      | no       | nu
        value      | wall value: zero sticks, else slides       | no       |
    \endtable

    Exactly one of mu_w and wallFrictionAngle must be given; bad input
    stops with a FatalIOError naming the keyword, the file and the allowed
    range. The written wall value carries the state, so a restart
    continues the run.

    Example of the boundary condition specification (with
    libs ("libgranularBoundaryConditions.so") in the controlDict):
    \verbatim
    wall
    {
        type            coulombFriction;
        mu_w            0.3;
        value           uniform (0 0 0);
    }

    endWall
    {
        type            coulombFriction;
        wallFrictionAngle 17;   // glass beads on glass
        value           uniform (0 0 0);
    }
    \endverbatim

See also
    Foam::granularWallFvPatchVectorField
    Foam::navierSlipFvPatchVectorField

SourceFiles
    coulombFrictionFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef coulombFrictionFvPatchVectorField_H
#define coulombFrictionFvPatchVectorField_H

#include "granularWallFvPatchVectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
               Class coulombFrictionFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class coulombFrictionFvPatchVectorField
:
    public granularWallFvPatchVectorField
{
    // Private Data

        //- The friction and the fields it needs, as given
        struct frictionEntry
        {
            //- Wall friction coefficient
            scalar muW = 0;

            //- Given as a friction angle [deg] (for write())
            bool asAngle = false;
            scalar angle = 0;

            //- Names of the pressure, density and viscosity fields
            word pName = "p";
            word rhoName = "rho";
            word nuName = "nu";

            frictionEntry() = default;

            //- Read and check mu_w or wallFrictionAngle and the names
            explicit frictionEntry(const dictionary& dict);

            //- Write the entries as given
            void write(Ostream& os) const;
        };

        frictionEntry friction_;

        //- Wall value less the tangential cell velocity on sliding faces,
        //  -(mu_w p/(mu_f deltaCoeffs)) t (zero elsewhere) [m/s]
        vectorField slipDeficit_;


protected:

    // Protected Member Functions

        //- Write the friction entries
        virtual void writeCoeffs(Ostream& os) const
        {
            friction_.write(os);
        }


public:

    //- Runtime type information
    TypeName("coulombFriction");


    // Constructors

        //- Construct from patch and internal field (no slip)
        coulombFrictionFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        coulombFrictionFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        coulombFrictionFvPatchVectorField
        (
            const coulombFrictionFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        coulombFrictionFvPatchVectorField
        (
            const coulombFrictionFvPatchVectorField&
        );

        //- Construct as copy setting internal field reference
        coulombFrictionFvPatchVectorField
        (
            const coulombFrictionFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new coulombFrictionFvPatchVectorField(*this)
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
                new coulombFrictionFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- The wall friction coefficient
        scalar muW() const
        {
            return friction_.muW;
        }

        //- Decide stick, slide or free slip per face
        virtual void updateCoeffs();

        //- Wall-normal gradient, with the sliding faces' stress
        virtual tmp<vectorField> snGrad() const;

        //- Evaluate the wall value
        virtual void evaluate
        (
            const Pstream::commsTypes commsType =
                Pstream::commsTypes::blocking
        );

        //- Map (and resize as needed) from self given a mapping object
        virtual void autoMap(const fvPatchFieldMapper&);

        //- Reverse map the given fvPatchField onto this fvPatchField
        virtual void rmap(const fvPatchVectorField&, const labelList&);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
