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
    Foam::granularViscosityModel

Description
    Abstract base class of the mu(I) granular viscosity models (muI,
    muIRegularised): an incompressible viscosityModel for the granular
    phase of an interFoam-family solver, returning

        nu_grain = eta_grain(gammaDot, p)/rho_grain

    with rho_grain the phase's rho, gammaDot = sqrt(2) |symm(grad U)|,
    I = d gammaDot/sqrt(p/rho_p) and mu(I) from a frictionLaw. A model
    implements the per-point evaluate(gammaDot, p, I, mu, eta), which the
    base applies to every cell and boundary face; it registers the fields
    I, muI and nuGranular. Until the pressure field exists the model is at
    rest (nu = nuMax). The method: doc/granularRheology.md.

Usage
    Entries common to the models (in the model's Coeffs dictionary; see
    muI and muIRegularised for an example):
    \table
        Property  | Description                            | Required | Default
        frictionLaw | friction law mu(I): JFP or linear    | no       | JFP
        (law's)   | coefficients of the law (JFP: mu_s, mu_2, I0) | yes |
        d         | particle diameter [m], > 0             | yes      |
        rho_p     | particle (material) density [kg/m3], > 0 | yes    |
        nuMax     | cap of nu_grain [m2/s], > 0            | no       | model's
        phi       | solid fraction, 0 < phi <= 1: then rho = phi rho_p
                    within 1%                              | no       |
        p         | name of the pressure field [Pa]        | no       | p
    \endtable
    and in the phase dictionary rho, the bulk density of the granular
    phase [kg/m3], > 0. Bad entries stop with a FatalIOError naming the
    keyword, the file and the allowed range; unused entries of the Coeffs
    dictionary are reported by a warning.

SourceFiles
    granularViscosityModel.C

\*---------------------------------------------------------------------------*/

#ifndef granularViscosityModel_H
#define granularViscosityModel_H

#include "viscosityModel.H"
#include "frictionLaw.H"
#include "volFields.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class granularViscosityModel Declaration
\*---------------------------------------------------------------------------*/

class granularViscosityModel
:
    public viscosityModel
{
    // Private Data

        //- Names of the coefficient dictionaries looked for, in order
        //  (if none exists the phase dictionary itself is used)
        const wordList coeffsDictNames_;

        //- Default of nuMax
        const scalar nuMaxDefault_;

        //- Has the missing pressure been reported?
        bool pMissingReported_;

        //- Has the pressure been found (and reported)?
        bool pFoundReported_;

        //- Has the cap been reported? (models that warn about it)
        bool capReported_;


    // Private Member Functions

        //- Select the coefficient dictionary from viscosityProperties_
        const dictionary& selectCoeffs() const;

        //- Set the rest state: I = 0, mu = mu(0), nu = nuMax
        void setRest();

        //- evaluate() at one point: (I, mu, eta)
        FixedList<scalar, 3> IMuEta
        (
            const scalar gammaDot,
            const scalar p
        ) const;

        //- evaluate() on every point of the fields, nu = eta/rho_grain;
        //  the number of points where the cap binds
        label evaluateFields
        (
            const scalarField& gammaDot,
            const scalarField& p,
            scalarField& I,
            scalarField& mu,
            scalarField& nu
        ) const;


protected:

    // Protected Data

        //- Coefficient dictionary (copy)
        dictionary coeffs_;

        //- Friction law mu(I)
        autoPtr<frictionLaw> frictionLaw_;

        //- Particle diameter [m]
        scalar d_;

        //- Particle density [kg/m3]
        scalar rhoP_;

        //- Bulk density of the granular phase (phase entry rho) [kg/m3]
        scalar rhoGrain_;

        //- Cap of the kinematic viscosity [m2/s]
        scalar nuMax_;

        //- Solid fraction if given, else -1
        scalar phiSolid_;

        //- Name of the pressure field
        word pName_;

        //- Inertial number
        volScalarField I_;

        //- Friction coefficient mu(I)
        volScalarField mu_;

        //- Granular kinematic viscosity
        volScalarField nu_;


    // Protected Member Functions

        //- Read and check the common coefficients (from viscosityProperties_)
        void readCommon();

        //- Warn about unused entries of the Coeffs dictionary; extraKeys are
        //  the derived model's own keywords
        void checkUnused(const wordList& extraKeys) const;

        //- Write the common coefficients to the log
        void writeCommonInfo() const;

        //- The inertial number d gammaDot/sqrt(pGrain/rho_p) for the
        //  pressure the model uses (pGrain); pGrain <= 0 or underflowing
        //  sqrt(pGrain/rho_p) < 1e-150 is replaced by 1e-150 (I is then very
        //  large but finite: I -> infinity for pGrain -> 0); I <= 1e300
        scalar inertialNumberFromPressure
        (
            const scalar gammaDot,
            const scalar pGrain
        ) const;

        //- Should the model warn (once) when the cap binds?
        virtual bool warnCap() const
        {
            return false;
        }


public:

    //- Runtime type information
    TypeName("granularViscosityModel");


    // Static Data

        //- Name of the registered inertial-number field: "I"
        static const word IName;

        //- Name of the registered friction-coefficient field: "muI"
        static const word muName;

        //- Name of the registered granular kinematic viscosity: "nuGranular"
        static const word nuName;


    // Constructors

        //- Construct from components; coeffsDictNames: the coefficient
        //  dictionaries to look for in order; nuMaxDefault: default of nuMax
        granularViscosityModel
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi,
            const wordList& coeffsDictNames,
            const scalar nuMaxDefault
        );


    //- Destructor
    virtual ~granularViscosityModel() = default;


    // Member Functions

        // Per-point rheology (called for every cell and boundary face)

            //- From the strain rate gammaDot [1/s] and the pressure p [Pa]:
            //  the inertial number I, the friction coefficient mu and the
            //  dynamic viscosity eta [Pa s] (finite for all finite input)
            virtual void evaluate
            (
                const scalar gammaDot,
                const scalar p,
                scalar& I,
                scalar& mu,
                scalar& eta
            ) const = 0;

            //- Dynamic viscosity eta(gammaDot, p) [Pa s]
            scalar eta(const scalar gammaDot, const scalar p) const
            {
                return IMuEta(gammaDot, p)[2];
            }

            //- Kinematic viscosity eta(gammaDot, p)/rho_grain [m2/s]
            scalar nuGrain(const scalar gammaDot, const scalar p) const
            {
                return eta(gammaDot, p)/rhoGrain_;
            }

            //- Inertial number I(gammaDot, p)
            scalar inertialNumber(const scalar gammaDot, const scalar p) const
            {
                return IMuEta(gammaDot, p)[0];
            }

            //- Friction coefficient mu(I(gammaDot, p))
            scalar friction(const scalar gammaDot, const scalar p) const
            {
                return IMuEta(gammaDot, p)[1];
            }


        // Access

            const frictionLaw& law() const
            {
                return *frictionLaw_;
            }

            const dictionary& coeffDict() const
            {
                return coeffs_;
            }

            scalar d() const
            {
                return d_;
            }

            scalar rhoP() const
            {
                return rhoP_;
            }

            scalar rhoGrain() const
            {
                return rhoGrain_;
            }

            scalar nuMax() const
            {
                return nuMax_;
            }

            //- The cap of the dynamic viscosity rho_grain nuMax [Pa s]
            scalar etaMax() const
            {
                return rhoGrain_*nuMax_;
            }

            const word& pName() const
            {
                return pName_;
            }

            const volScalarField& I() const
            {
                return I_;
            }

            const volScalarField& muI() const
            {
                return mu_;
            }


        // viscosityModel

            //- Return the laminar (kinematic) viscosity
            virtual tmp<volScalarField> nu() const
            {
                return nu_;
            }

            //- Return the laminar viscosity for patch
            virtual tmp<scalarField> nu(const label patchi) const
            {
                return nu_.boundaryField()[patchi];
            }

            //- Update I, mu and nu from the current U and p
            virtual void correct();

            //- Re-read the phase dictionary (common coefficients)
            virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
