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
    Foam::airDamping

Description
    An implicit drag on the air towards the frame's velocity (rest in the
    drum frame), acting only where the grains' volume fraction is small:

        f = -c U,   c = rho_2 max(1 - alpha_1/alphaMax, 0) / timeScale

    The air of the granular drum only stands in for the void above the bed
    (rho_air/rho_grains = 7e-4): its own motion is not an observable, but
    the spurious currents of the VoF buoyancy term where the free surface
    cuts cells (metres per second, far above the grains' speed) set the
    Courant time step. The drag lets the air co-rotate with the drum; at
    alpha_1 >= alphaMax it is zero, so the surface cells and the bed are not
    touched. The term is implicit (in the momentum matrix' diagonal, hence
    in rAU), so it is stable for any timeScale.

    Off unless timeScale is given. The thesis has no such term.

Usage
    system/fvSolution:
    \verbatim
    PIMPLE
    {
        airDamping
        {
            timeScale   1e-3;   // s, > 0
            alphaMax    0.01;   // 0 < alphaMax <= 0.5 (default 0.01)
        }
    }
    \endverbatim

    A bad entry stops with a FatalIOError that names it, the dictionary and
    the allowed range.

SourceFiles
    airDamping.C

\*---------------------------------------------------------------------------*/

#ifndef airDamping_H
#define airDamping_H

#include "volFields.H"
#include "fvMatrices.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class airDamping Declaration
\*---------------------------------------------------------------------------*/

class airDamping
{
    // Private data

        //- Volume fraction of the grains (phase 1)
        const volScalarField& alpha1_;

        //- Density of the air (phase 2)
        const dimensionedScalar rho2_;

        //- Active (a sub-dictionary airDamping is present)
        bool active_;

        //- Relaxation time of the air [s]
        scalar timeScale_;

        //- Volume fraction of the grains from which on there is no drag
        scalar alphaMax_;


    // Private Member Functions

        //- No copy construct
        airDamping(const airDamping&) = delete;

        //- No copy assignment
        void operator=(const airDamping&) = delete;


public:

    // Constructors

        //- From the grains' volume fraction, the air density and the
        //  PIMPLE dictionary
        airDamping
        (
            const volScalarField& alpha1,
            const dimensionedScalar& rho2,
            const dictionary& pimpleDict
        );


    // Member Functions

        //- Re-read and validate the entries
        void read(const dictionary& pimpleDict);

        //- Is the drag on?
        bool active() const
        {
            return active_;
        }

        //- The implicit drag -c U for the momentum equation (call only when
        //  active)
        tmp<fvVectorMatrix> Sp(const volVectorField& U) const;

        //- Log the settings
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
