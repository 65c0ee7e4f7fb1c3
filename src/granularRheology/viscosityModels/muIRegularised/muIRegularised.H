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

    The stress stays below mu(I) p_reg at every shear rate, so a layer
    loaded beyond mu_s p cannot stand as a rigid plug; the default nuMax
    does not bind (the model warns once if it does). The method and the
    defaults: doc/granularRheology.md; the common entries:
    granularViscosityModel.

Usage
    As muI, with transportModel muIRegularised and two more optional
    entries, lambda_eta [1/s] > 0 (default 1e-3) and lambda_p [Pa] > 0
    (default 1e-3); nuMax defaults to 1e6 m2/s:
    \verbatim
        grains
        {
            transportModel  muIRegularised;
            muIRegularisedCoeffs            // or muICoeffs
            {
                mu_s        0.364;
                mu_2        0.649;
                I0          0.279;
                d           0.5e-3;         // m
                rho_p       2450;           // kg/m3
                lambda_eta  1e-3;           // 1/s, optional
                lambda_p    1e-3;           // Pa, optional
            }
            rho             1470;
        }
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
