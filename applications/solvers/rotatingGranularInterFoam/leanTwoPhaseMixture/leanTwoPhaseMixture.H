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
    Foam::leanTwoPhaseMixture

Description
    Two incompressible phases (OpenFOAM's incompressibleTwoPhaseMixture: the
    phases' viscosityModels, selected in transportProperties, and the
    arithmetic mixture viscosity with alpha1 limited to [0, 1]) with the
    interface properties of leanInterfaceProperties.

    interFoam's immiscibleIncompressibleTwoPhaseMixture::correct() evaluates
    the viscosity models and the interface after every alpha update, which
    a mu(I) viscosity makes costly; here
    - correct() (called by interFoam's alphaEqn.H after each alpha
      update): the interface only, nHatf of the current alpha1 (without
      surface tension only marked stale, computed when MULES uses it;
      with surface tension computed, with the contact angles and the
      curvature);
    - correctViscosity() (once per outer corrector, before the momentum
      equation): the phases' viscosities, and with surface tension the
      interface once more, as interFoam's mixture.correct() there does;
    - correctViscosity1() and mixViscosity(), its two halves: phase 1's
      model alone (viscosityPimpleControl's check after an outer loop),
      then the rest with the next loop's alpha1.

Usage
    constant/transportProperties, e.g.
    \verbatim
    phases (grains air);
    grains { transportModel Newtonian; nu 1e-2; rho 1470; }
    air    { transportModel Newtonian; nu 1.48e-5; rho 1; }
    sigma  0;
    \endverbatim

    \table
        Property  | Description                             | Required
        phases    | names of phase 1 (alpha1) and phase 2   | yes
        \<phase\> | transportModel, its coefficients, rho [kg/m3] | yes
        sigma     | surface tension, see leanInterfaceProperties | yes
    \endtable

SourceFiles
    leanTwoPhaseMixture.C

\*---------------------------------------------------------------------------*/

#ifndef leanTwoPhaseMixture_H
#define leanTwoPhaseMixture_H

#include "incompressibleTwoPhaseMixture.H"
#include "leanInterfaceProperties.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class leanTwoPhaseMixture Declaration
\*---------------------------------------------------------------------------*/

class leanTwoPhaseMixture
:
    public incompressibleTwoPhaseMixture,
    public leanInterfaceProperties
{
public:

    // Constructors

        //- Construct from the velocity and the volumetric flux
        leanTwoPhaseMixture
        (
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~leanTwoPhaseMixture() = default;


    // Member Functions

        //- The interface after an alpha update (not the viscosity)
        virtual void correct()
        {
            leanInterfaceProperties::correct();
        }

        //- The phases' viscosities; with surface tension the interface
        //  too (a contact angle moves alpha1's wall values at every pass,
        //  so interFoam's second pass there is kept)
        void correctViscosity()
        {
            correctViscosity1();
            mixViscosity();
        }

        //- Phase 1's viscosity model alone, from the current U and p
        //  (the outer-loop check of viscosityPimpleControl)
        void correctViscosity1()
        {
            nuModel1_->correct();
        }

        //- correctViscosity() without evaluating phase 1's model again
        //  (after correctViscosity1() from the same U and p): phase 2's
        //  model, the mixture viscosity with the current alpha1 and, with
        //  surface tension, the interface
        void mixViscosity();

        //- Re-read transportProperties (when modified)
        virtual bool read();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
