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
    the stress held at mu_w p beyond that.

    On the wall (outward unit normal n): u . n = 0, and with the wall's
    tangential stress tau_w, the wall pressure p (the pressure the rheology
    sees, relative to the free surface) and the friction coefficient mu_w

        |tau_w| <  mu_w p   ->  stick:  u_t,wall = 0
        |tau_w| =  mu_w p   ->  slide:  tau_w = mu_w p, against the slip
        p <= 0              ->  free slip (no stress)

    Discretised on OpenFOAM's partialSlip (the normal component implicit,
    u . n = 0), with mu_f = rho nu on the face (the face viscosity of the
    momentum equation's laplacian) and the no-slip stress of the current
    wall-cell velocity, tau_0 = mu_f |u_t,c| deltaCoeffs:

        p <= 0:            free slip, u_wall = u_t,c
        tau_0 <= mu_w p:   stick, u_wall = 0 (valueFraction 1, implicit)
        tau_0 >  mu_w p:   slide, u_wall = u_t,c - (mu_w p/(mu_f deltaCoeffs)) t
                           (valueFraction 0: the wall stress mu_w p along
                           t = u_t,c/|u_t,c| is an explicit source)

    so a sliding face carries exactly mu_w p at every solve, whatever the
    velocity does within the step, and the slip is what carries that stress
    through the wall cell. The state of each face is decided again from the
    current cell velocity whenever U's boundary conditions are evaluated
    (every momentum matrix and every pressure corrector). The switch cannot
    chatter: the sliding wall value tends to zero as tau_0 falls to mu_w p,
    so the wall velocity is continuous across the switch, and a face that
    slows down sticks (tau_0 falls with |u_t,c|) instead of reversing. (An
    implicit drag tau_0/|u_t,c| lagged by a step instead, the partialSlip
    valueFraction min(1, mu_w p/tau_0), let a sliding incline start as a
    sticking one and shear like a Bagnold layer: tests/boundaryConditions/
    coulombIncline.)

    The wall is at rest in the solver's frame (the drum frame of
    rotatingGranularInterFoam). The condition needs registered fields p and
    nu (the mixture viscosity of the interFoam family; a solver without
    them stops with an error at its first time step). With a density field
    (rho) p and the stresses are in Pa; without one p is kinematic and
    mu_f = nu.

Usage
    \table
        Property   | Description                                | Required | Default
        mu_w       | wall friction coefficient, >= 0            | either   |
        wallFrictionAngle | wall friction angle [deg], 0 <= . < 90: mu_w = tan(angle) | or |
        p          | name of the pressure field                 | no       | p
        rho        | name of the density field (if present)     | no       | rho
        nu         | name of the kinematic viscosity field      | no       | nu
        value      | wall value (re-evaluated from the cells)   | no       |
    \endtable

    The written wall value carries the state: zero is a sticking face,
    anything else a sliding one with the deficit from the cell (so a
    restart continues the run: tests/boundaryConditions/coulombIncline).
    Exactly one of mu_w and wallFrictionAngle must be given. Negative,
    missing, unreadable or doubly given entries stop with a FatalIOError
    naming the keyword, the dictionary file and the allowed range.

    Example of the boundary condition specification:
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

    Load the library in the controlDict:
    \verbatim
    libs ("libgranularBoundaryConditions.so");
    \endverbatim

See also
    Foam::partialSlipFvPatchField
    Foam::navierSlipFvPatchVectorField

SourceFiles
    coulombFrictionFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef coulombFrictionFvPatchVectorField_H
#define coulombFrictionFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
               Class coulombFrictionFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class coulombFrictionFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    // Private data

        //- Wall friction coefficient
        scalar muW_;

        //- Given as a friction angle (for write())
        bool asAngle_;

        //- The friction angle [deg] (if asAngle_)
        scalar angle_;

        //- Names of the pressure, density and viscosity fields
        word pName_;
        word rhoName_;
        word nuName_;

        //- Wall value less the tangential cell velocity on sliding faces,
        //  -(mu_w p/(mu_f deltaCoeffs)) t (zero elsewhere) [m/s]
        vectorField slipDeficit_;


    // Private Member Functions

        //- Read mu_w or wallFrictionAngle (exactly one)
        void readFriction(const dictionary& dict);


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

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new coulombFrictionFvPatchVectorField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        coulombFrictionFvPatchVectorField
        (
            const coulombFrictionFvPatchVectorField&,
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
                new coulombFrictionFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- The wall friction coefficient
        scalar muW() const
        {
            return muW_;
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

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
