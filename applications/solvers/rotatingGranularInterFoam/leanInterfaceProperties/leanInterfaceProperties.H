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
    Foam::leanInterfaceProperties

Description
    The interface properties interFoam's VoF needs, computing only what the
    case uses.

    MULES interface compression needs the face unit-normal flux

        nHatf = (grad(alpha1)_f/(|grad(alpha1)_f| + deltaN)) . Sf,
        deltaN = 1e-8/cbrt(average(V))

    (the formula of OpenFOAM's interfaceProperties); surface tension also
    needs the curvature K = -div(nHatf) and the force
    interpolate(sigma K) snGrad(alpha1).

    - Surface tension active (sigma a non-zero number, a surfaceTensionModel
      dictionary, or alphaContactAngle conditions on alpha1): OpenFOAM's
      interfaceProperties does everything (nHatf, contact angle, K, force).
    - sigma = 0 (the granular cases): only nHatf, no curvature, no force.
      nHatf is computed on demand: correct() only marks it stale, nHatf()
      recomputes a stale one from the current alpha1. interFoam's
      alphaEqn.H calls correct() after every alpha update; with MULESCorr
      the normal after the last one was never used (the next alpha
      solve's predictor does not use nHatf and is itself followed by
      correct()): one gradient, interpolation and normalisation fewer per
      alpha solve (sub-cycle, outer corrector). alpha1 is read at
      construction and then changes only in alphaEqn.H, each time
      followed by correct(), and the mesh does not move: the normal is
      the one an eager correct() gave.

    Either way nHatf equals OpenFOAM's (no contact-angle patches in the
    second case), so the results equal interFoam's.

Usage
    transportProperties (with the phases' entries):
    \verbatim
    sigma   0;      // N/m, >= 0; or a surfaceTensionModel dictionary
    \endverbatim
    fvSolution, solvers dictionary of alpha1:
    \verbatim
    cAlpha  1;      // interface compression coefficient, >= 0
    \endverbatim

    \table
        Property | Description                                | Required
        sigma    | surface tension [N/m] (>= 0) or a model dictionary | yes
        cAlpha   | compression coefficient (>= 0), fvSolution | yes
    \endtable

SourceFiles
    leanInterfaceProperties.C

\*---------------------------------------------------------------------------*/

#ifndef leanInterfaceProperties_H
#define leanInterfaceProperties_H

#include "interfaceProperties.H"
#include "IOdictionary.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class leanInterfaceProperties Declaration
\*---------------------------------------------------------------------------*/

class leanInterfaceProperties
{
    // Private Data

        //- Phase fraction of phase 1
        const volScalarField& alpha1_;

        //- Complete interface properties, only with surface tension
        autoPtr<interfaceProperties> full_;

        //- Compression coefficient (without surface tension)
        scalar cAlpha_;

        //- Stabilisation of the normal (without surface tension)
        dimensionedScalar deltaN_;

        //- Face unit-normal flux (without surface tension), computed
        //  on demand by nHatf()
        mutable surfaceScalarField nHatf_;

        //- Is nHatf_ out of date with alpha1 (set by correct())?
        mutable bool nHatfStale_;


    // Private Member Functions

        //- Does the case need surface tension (and so K)?
        static bool needSurfaceTension
        (
            const volScalarField& alpha1,
            const dictionary& dict
        );

        //- Read and check cAlpha
        void readCAlpha();

        //- Compute nHatf from alpha1 (without surface tension)
        void calcNHatf() const;

        //- No copy construct
        leanInterfaceProperties(const leanInterfaceProperties&) = delete;

        //- No copy assignment
        void operator=(const leanInterfaceProperties&) = delete;


public:

    // Constructors

        //- Construct from the phase fraction, velocity and the
        //  transportProperties dictionary
        leanInterfaceProperties
        (
            const volScalarField& alpha1,
            const volVectorField& U,
            const IOdictionary& dict
        );


    // Member Functions

        //- Is surface tension active (K and the force computed)?
        bool surfaceTension() const
        {
            return full_.valid();
        }

        //- Compression coefficient
        scalar cAlpha() const;

        //- Face unit-normal flux of the current alpha1 (without surface
        //  tension computed here if stale; with it, as of the last
        //  correct())
        const surfaceScalarField& nHatf() const;

        //- Surface tension force per unit area on the faces (only with
        //  surface tension; fatal otherwise)
        tmp<surfaceScalarField> surfaceTensionForce() const;

        //- Indicator of the interface: 1 where 0.01 <= alpha1 <= 0.99
        tmp<volScalarField> nearInterface() const;

        //- After each update of alpha1, where interFoam corrects its
        //  interfaceProperties: marks nHatf stale (with surface tension
        //  computes nHatf, the contact angles and the curvature)
        void correct();

        //- Re-read cAlpha (and sigma with surface tension)
        bool read();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
