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
    Foam::rotatingFrame

Description
    A frame of reference rotating about a fixed axis (the frame of a
    rotating drum), with a rotation rate that may vary in time: the
    rotation w(t) = Omega(t) axis and its exact angle theta(t), gravity
    seen from the frame g(t) = R(-theta(t)) & g_lab, the Coriolis and Euler
    forces (explicit sources), the gravity-plus-centrifugal potential gh,
    ghf of the p_rgh formulation, and the transforms to the laboratory
    frame. A frame whose rate is identically zero is static (isStatic()):
    g(t) = g_lab and no fictitious term is built. The method:
    doc/rotatingFrame.md section 1.

Usage
    constant/rotatingFrameProperties:
    \verbatim
    origin      (0 0 0);    // a point on the axis; pressure reference point
    axis        (0 0 1);    // direction of the axis, any non-zero vector
    rpm         5;          // or: omega 0.5236;  (rad/s)
    \endverbatim

    A spin-up as a Function1 (types with an exact integral: constant, zero,
    one, polynomial, table, tableFile, csv):
    \verbatim
    omega       table ((0 0) (0.001 0.5236) (100 0.5236));
    \endverbatim

    \table
        Property | Description                            | Required | Default
        origin   | point on the axis [m]; the reference of gh and p | yes |
        axis     | axis direction (normalised), non-zero  | yes      |
        omega    | rotation rate [rad/s], a Function1 of t [s] | one of |
        rpm      | rotation rate [rev/min], a Function1 of t [s] | one of |
    \endtable

    Exactly one of omega and rpm; positive rates turn right-handed about the
    axis; a table is clamped beyond its range. Any other input stops with a
    FatalIOError naming the keyword, the file and what is allowed.

SourceFiles
    rotatingFrame.C
    rotatingFrameRead.C
    rotatingFrameFields.C

\*---------------------------------------------------------------------------*/

#ifndef rotatingFrame_H
#define rotatingFrame_H

#include "Function1.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "tensor.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class rotatingFrame Declaration
\*---------------------------------------------------------------------------*/

class rotatingFrame
{
    // Private Data

        //- Name of the dictionary read (its file, for messages)
        fileName dictName_;

        //- A point on the axis
        point origin_;

        //- Unit vector of the axis
        vector axis_;

        //- Name of the rate entry read: omega or rpm
        word rateName_;

        //- Conversion of the rate entry to rad/s
        scalar rateFactor_;

        //- The rate entry as a function of time
        autoPtr<Function1<scalar>> rate_;

        //- The rate is a constant
        bool constantRate_;

        //- The rate is identically zero
        bool static_;

        //- The rate is a table (TableBase: table, tableFile, csv)
        bool table_;

        //- Range of the table's time values
        scalar tableStart_;
        scalar tableEnd_;


    // Private Member Functions

        //- Read and check the entries
        void read(const dictionary& dict);

        //- Integral of the rate entry from t1 to t2 >= t1 (tables: extended
        //  beyond their range by their end values, i.e. clamped)
        scalar integrateRate(const scalar t1, const scalar t2) const;

        //- The potential gPotential.(C - origin) + 0.5 |w x (C - origin)|^2
        //  on the centres C of a vol or surface field, named name
        template<class GeoField, class CentreField>
        tmp<GeoField> potentialField
        (
            const word& name,
            const CentreField& C,
            const scalar t,
            const vector& gPotential
        ) const;

        //- No copy construct
        rotatingFrame(const rotatingFrame&) = delete;

        //- No copy assignment
        void operator=(const rotatingFrame&) = delete;


public:

    //- Runtime type information
    ClassName("rotatingFrame");


    // Static Data

        //- Default dictionary name: constant/rotatingFrameProperties
        static const word dictName;


    // Constructors

        //- Construct from a dictionary
        explicit rotatingFrame(const dictionary& dict);

        //- Construct by reading constant/rotatingFrameProperties of the
        //  mesh (its region's constant directory)
        explicit rotatingFrame(const fvMesh& mesh);


    // Member Functions

        // Access

            //- The point on the axis (reference of gh and of p)
            const point& origin() const
            {
                return origin_;
            }

            //- The unit axis
            const vector& axis() const
            {
                return axis_;
            }

            //- The rate is identically zero: no fictitious forces
            bool isStatic() const
            {
                return static_;
            }

            //- The rate varies in time (Euler force, dOmega/dt != 0)
            bool rateVaries() const
            {
                return !constantRate_;
            }


        // Kinematics

            //- Rotation rate Omega(t) [rad/s]
            scalar Omega(const scalar t) const;

            //- Rotation vector w(t) = Omega(t) axis [rad/s]
            vector omega(const scalar t) const;

            //- dOmega/dt [rad/s2]; zero for a constant rate
            scalar dOmegadt(const scalar t) const;

            //- Rotation angle theta(t) = integral_0^t Omega [rad]
            scalar theta(const scalar t) const;

            //- Number of revolutions theta(t)/(2 pi)
            scalar revolutions(const scalar t) const;

            //- Rotation tensor by angle phi [rad] about the axis
            tensor R(const scalar phi) const;

            //- Gravity seen from the frame, g(t) = R(-theta(t)) & gLab
            vector g(const scalar t, const vector& gLab) const;


        // Laboratory frame

            //- Lab position of the frame point x at time t
            point labPosition(const point& x, const scalar t) const;

            //- Lab velocity of the frame velocity U at the frame point x
            vector labVelocity
            (
                const point& x,
                const vector& U,
                const scalar t
            ) const;

            //- Lab-frame velocity field of U at time t (cell centres and
            //  boundary face centres), named "U_lab"
            tmp<volVectorField> labVelocity
            (
                const volVectorField& U,
                const scalar t
            ) const;


        // Fields

            //- Hydrostatic-centrifugal potential at the cell centres at time
            //  t, with the gravity gPotential kept in the potential:
            //  gPotential.(C - origin) + 0.5 |w x (C - origin)|^2
            tmp<volScalarField> gh
            (
                const fvMesh& mesh,
                const scalar t,
                const vector& gPotential
            ) const;

            //- The same potential at the face centres
            tmp<surfaceScalarField> ghf
            (
                const fvMesh& mesh,
                const scalar t,
                const vector& gPotential
            ) const;

            //- The same potential at the points x
            tmp<scalarField> potential
            (
                const pointField& x,
                const scalar t,
                const vector& gPotential
            ) const;

            //- Set gh and ghf (as above) at time t
            void calcGh
            (
                const scalar t,
                const vector& gPotential,
                volScalarField& gh,
                surfaceScalarField& ghf
            ) const;

            //- Centrifugal potential 0.5 |w x (C - origin)|^2 [m2/s2]
            tmp<volScalarField> centrifugalPotential
            (
                const fvMesh& mesh,
                const scalar t
            ) const;

            //- Coriolis force -rho 2 w x U
            tmp<volVectorField> CoriolisForce
            (
                const volScalarField& rho,
                const volVectorField& U,
                const scalar t
            ) const;

            //- Centrifugal force -rho w x (w x r) (the solver uses its
            //  potential, in gh; this is for checks and post-processing)
            tmp<volVectorField> centrifugalForce
            (
                const volScalarField& rho,
                const scalar t
            ) const;

            //- Euler force -rho (dw/dt) x r
            tmp<volVectorField> EulerForce
            (
                const volScalarField& rho,
                const scalar t
            ) const;

            //- The explicit (non-potential) sources: Coriolis, plus Euler
            //  when the rate varies. Not to be called for a static frame.
            tmp<volVectorField> fictitiousForce
            (
                const volScalarField& rho,
                const volVectorField& U,
                const scalar t
            ) const;


        // Output

            //- Describe the frame (at construction)
            void writeInfo(Ostream& os) const;

            //- One-line state at time t: Omega, angle, g(t)
            void report(Ostream& os, const scalar t, const vector& gLab)
                const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
