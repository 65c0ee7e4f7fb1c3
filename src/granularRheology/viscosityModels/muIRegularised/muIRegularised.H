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
    Foam::viscosityModels::muIRegularised

Description
    The mu(I) granular viscosity regularised as Chauchat & Medale (2014):

        eta   = min(mu(I) p_reg/sqrt(gammaDot^2 + lambda_eta^2), eta_max)
        p_reg = (p + sqrt(p^2 + lambda_p^2))/2
        I     = d gammaDot/sqrt(p_reg/rho_p)
        mu(I) = mu_s + (mu_2 - mu_s) I/(I0 + I)        (frictionLaw JFP)
        eta_max = rho_grain nuMax

    and nu = eta/rho_grain, rho_grain the phase's rho; gammaDot =
    sqrt(2) |symm(grad U)|.

    p_reg is a smooth positive part of p: p_reg -> p for p >> lambda_p,
    p_reg -> lambda_p^2/(4 |p|) -> 0 for p << -lambda_p, p_reg(0) =
    lambda_p/2 (for p < 0 it is evaluated as lambda_p^2/(2 (sqrt(p^2 +
    lambda_p^2) - p)), free of cancellation).

    Note: the form without the 1/2, p_reg = p + sqrt(p^2 + lambda_p^2),
    tends to 2p for p >> lambda_p and would double the granular stress
    (the Bagnold inclined-plane solution would be missed by a factor 2);
    this class uses the form with 1/2, which tends to p (doc/theory.md
    section 2).

    Unlike the thesis' capped model (muI) the stress |tau| = eta gammaDot
    stays below mu(I) p_reg for every gammaDot, so a layer that is loaded
    beyond mu_s p cannot stand as a rigid "capped plug": the inclined-plane
    flow reaches the Bagnold profile from rest. Where the stress ratio is
    below mu_s the material creeps at gammaDot ~ lambda_eta |tau|/(mu_s p).

    Defaults and their justification:
    - lambda_eta = 1e-3 1/s: flowing layers shear at 1 .. 100 1/s (Bagnold
      at 24 deg, d = 0.5 mm: gammaDot ~ 10 1/s one grain below the
      surface), where the relative change of the stress is
      (lambda_eta/gammaDot)^2/2 < 1e-8; the creep of a bed below yield,
      gammaDot ~ 1e-3 1/s, is smaller than with the thesis' cap (there
      gammaDot = tau/(rho nuMax) ~ 1e-2 1/s in a 0.5 m drum); the largest
      viscosity is mu_2 p/lambda_eta (~3e3 m2/s at the bottom of a 0.5 m
      drum, ~1e2 m2/s at the base of a 20 mm incline layer).
    - lambda_p = 1e-3 Pa: the hydrostatic pressure of a grain layer 1e-7 m
      thick (1e-4 grain diameters), so p_reg = p to a relative
      (lambda_p/2p)^2 < 1e-8 one grain below the surface.
    - nuMax = 1e6 m2/s: far above mu_2 p/(rho_grain lambda_eta) for beds up
      to ~100 m, i.e. the cap does not bind and the model is purely the
      regularised law; it only bounds nu (and is the value "at rest" before
      the pressure field exists). If it binds anywhere the model warns once
      (the capped branch would be back there).

    Usage (phase dictionary of constant/transportProperties, with
    libs ("libgranularRheology.so") in system/controlDict):
    \verbatim
        phases (grains air);

        grains
        {
            transportModel  muIRegularised;
            muIRegularisedCoeffs            // or muICoeffs
            {
                frictionLaw JFP;            // optional, default JFP
                mu_s        0.364;
                mu_2        0.649;
                I0          0.279;
                d           0.5e-3;         // m
                rho_p       2450;           // kg/m3
                lambda_eta  1e-3;           // 1/s, optional
                lambda_p    1e-3;           // Pa, optional
                nuMax       1e6;            // m2/s, optional
                phi         0.6;            // optional: rho ~= phi rho_p
                p           p;              // optional pressure field name
            }
            rho             1470;
        }
    \endverbatim

    \table
        Property  | Description                   | Units | Required | Default
        frictionLaw | friction law: JFP, linear   | -     | no  | JFP
        mu_s      | static friction coefficient, >= 0 | - | yes |
        mu_2      | limiting friction (JFP), > mu_s | -   | JFP |
        I0        | inertial number scale (JFP), > 0 | -  | JFP |
        b         | slope of mu (linear), >= 0    | -     | linear |
        d         | particle diameter, > 0        | m     | yes |
        rho_p     | particle density, > 0         | kg/m3 | yes |
        lambda_eta | strain-rate regularisation, > 0 | 1/s | no | 1e-3
        lambda_p  | pressure regularisation, > 0  | Pa    | no  | 1e-3
        nuMax     | cap of nu, > 0                | m2/s  | no  | 1e6
        phi       | solid fraction, 0 < phi <= 1; then
                    abs(rho - phi rho_p) <= 0.01 phi rho_p | - | no | -
        p         | pressure field name (in Pa)   | -     | no  | p
        rho       | (phase dictionary) bulk density of the granular
                    phase, > 0                    | kg/m3 | yes |
    \endtable
    The coefficients are read from muIRegularisedCoeffs, else from
    muICoeffs (so that switching transportModel is enough), else from the
    phase dictionary itself.

    Registered fields: I, muI, nuGranular (see granularViscosityModel).

    Reference:
    \verbatim
        Chauchat, J., Medale, M. (2014). A three-dimensional numerical model
        for dense granular flows based on the mu(I) rheology. Journal of
        Computational Physics 256, 696-712.
    \endverbatim

SourceFiles
    muIRegularised.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_muIRegularised_H
#define viscosityModels_muIRegularised_H

#include "granularViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                        Class muIRegularised Declaration
\*---------------------------------------------------------------------------*/

class muIRegularised
:
    public granularViscosityModel
{
    // Private Data

        //- Strain-rate regularisation [1/s]
        scalar lambdaEta_;

        //- Pressure regularisation [Pa]
        scalar lambdaP_;


    // Private Member Functions

        //- Read and check lambda_eta, lambda_p
        void readRegularisation();


protected:

        //- Warn once if the cap binds
        virtual bool warnCap() const
        {
            return true;
        }


public:

    //- Runtime type information
    TypeName("muIRegularised");


    // Constructors

        //- Construct from components
        muIRegularised
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~muIRegularised() = default;


    // Member Functions

        //- The regularised pressure (p + sqrt(p^2 + lambda_p^2))/2 > 0
        scalar pReg(const scalar p) const;

        //- I(p_reg), mu(I) and
        //  eta = min(mu p_reg/sqrt(gammaDot^2 + lambda_eta^2), eta_max)
        virtual void evaluate
        (
            const scalar gammaDot,
            const scalar p,
            scalar& I,
            scalar& mu,
            scalar& eta
        ) const;

        scalar lambdaEta() const
        {
            return lambdaEta_;
        }

        scalar lambdaP() const
        {
            return lambdaP_;
        }

        //- Re-read the phase dictionary
        virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
