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
    Foam::viscosityModels::muI

Description
    The mu(I) granular viscosity of the thesis: a constant cap, and no
    stress where the grains are not compressed,

        eta = min(mu(I) p/gammaDot, eta_max)   for p > 0
        eta = 0                                for p <= 0
        eta_max = rho_grain nuMax

    evaluated without division by zero. The constant cap admits a rigid
    "capped plug" on an incline, which muIRegularised has not. The method:
    doc/granularRheology.md; the entries: granularViscosityModel.

Usage
    Phase dictionary of constant/transportProperties, with
    libs ("libgranularRheology.so") in system/controlDict:
    \verbatim
        grains
        {
            transportModel  muI;
            muICoeffs                   // or muIRegularisedCoeffs
            {
                frictionLaw JFP;        // optional, default JFP
                mu_s        0.364;
                mu_2        0.649;
                I0          0.279;
                d           0.5e-3;     // m
                rho_p       2450;       // kg/m3
                nuMax       100;        // m2/s, optional, default 100
                phi         0.6;        // optional: checks rho ~= phi rho_p
                p           p;          // optional pressure field name
            }
            rho             1470;
        }
    \endverbatim

SourceFiles
    muI.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_muI_H
#define viscosityModels_muI_H

#include "granularViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                             Class muI Declaration
\*---------------------------------------------------------------------------*/

class muI
:
    public granularViscosityModel
{
public:

    //- Runtime type information
    TypeName("muI");


    // Constructors

        //- Construct from components
        muI
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~muI() = default;


    // Member Functions

        //- I, mu(I) and eta = min(mu p/gammaDot, eta_max), 0 for p <= 0
        virtual void evaluate
        (
            const scalar gammaDot,
            const scalar p,
            scalar& I,
            scalar& mu,
            scalar& eta
        ) const;

        //- Re-read the phase dictionary
        virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
