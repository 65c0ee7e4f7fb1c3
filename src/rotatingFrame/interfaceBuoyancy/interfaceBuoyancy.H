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
    Foam::interfaceBuoyancy

Description
    The face potential ghfB of the VoF buoyancy flux -ghfB snGrad(rho) |Sf|.

    faceCentre (the default, interFoam's and the thesis'): ghfB = ghf.
    freeSurface: the potential of the alpha = 0.5 surface itself, from the
    crossings of the lines between cell centres, carried buoyancyLayers
    cells out on either side. cutLevel: in each interface cell the level
    of gh whose level surface cuts the cell at its volume fraction (a drum
    at rest is then balanced to round-off wherever the surface cuts
    cells; verified at rest only). The method and the measurements:
    doc/rotatingFrame.md section 4.

Usage
    system/fvSolution:
    \verbatim
    PIMPLE
    {
        buoyancyPotential   faceCentre;     // or freeSurface, cutLevel
        buoyancyLayers      3;              // freeSurface: integer >= 1
    }
    \endverbatim

    Bad values stop with a FatalIOError naming the entry, the file and the
    allowed values.

SourceFiles
    interfaceBuoyancy.C
    interfaceBuoyancyCutLevel.C

\*---------------------------------------------------------------------------*/

#ifndef interfaceBuoyancy_H
#define interfaceBuoyancy_H

#include "volFields.H"
#include "surfaceFields.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class interfaceBuoyancy Declaration
\*---------------------------------------------------------------------------*/

class interfaceBuoyancy
{
public:

    //- Where the buoyancy's potential is taken
    enum class potentialMode { faceCentre, freeSurface, cutLevel };

    static const Enum<potentialMode> potentialModeNames;


private:

    // Private data

        //- Volume fraction whose 0.5 iso-surface is the free surface
        const volScalarField& alpha_;

        potentialMode mode_;

        //- Cells beyond the crossings that take the surface potential
        label nLayers_;

        //- cutLevel: cells with tol < alpha < 1 - tol are interface cells
        scalar cutTolerance_;


    // Private Member Functions

        //- A zero cell field for the interface-cell flags
        tmp<volScalarField> interfaceCellFlags() const;

        //- cutLevel: per interface cell the potential of the level surface
        //  that cuts it at its volume fraction (gh elsewhere); isCut = 1 in
        //  the interface cells
        tmp<volScalarField> cutLevels
        (
            const volScalarField& gh,
            const scalarField& ghPoints,
            volScalarField& isCut,
            scalarField& isoArea
        ) const;

        //- No copy construct
        interfaceBuoyancy(const interfaceBuoyancy&) = delete;

        //- No copy assignment
        void operator=(const interfaceBuoyancy&) = delete;


public:

    // Constructors

        //- From the volume fraction and the PIMPLE dictionary
        interfaceBuoyancy
        (
            const volScalarField& alpha,
            const dictionary& pimpleDict
        );


    // Member Functions

        //- Re-read and validate the entries
        void read(const dictionary& pimpleDict);

        //- Is it interFoam's face-centre potential?
        bool faceCentre() const
        {
            return mode_ == potentialMode::faceCentre;
        }

        //- The cell field of the surface potential gh_s (gh where no
        //  surface is near)
        tmp<volScalarField> surfacePotential(const volScalarField& gh) const;

        //- The face potential of the buoyancy flux: ghf (faceCentre) or the
        //  mid-point of gh_s (freeSurface)
        tmp<surfaceScalarField> ghfB
        (
            const volScalarField& gh,
            const surfaceScalarField& ghf
        ) const;

        //- The face potential, with the potential at the mesh points
        //  (needed by cutLevel)
        tmp<surfaceScalarField> ghfB
        (
            const volScalarField& gh,
            const surfaceScalarField& ghf,
            const scalarField& ghPoints
        ) const
        {
            return mode_ == potentialMode::cutLevel
                ? cutLevelGhfB(gh, ghf, ghPoints)
                : ghfB(gh, ghf);
        }

        //- Does the face potential need the potential at the points?
        bool needsPointPotential() const
        {
            return mode_ == potentialMode::cutLevel;
        }

        //- cutLevel: the iso-area-weighted mean level of the interface
        //  cells (false when there is none)
        bool meanCutLevel
        (
            const volScalarField& gh,
            const scalarField& ghPoints,
            scalar& level
        ) const;

        //- cutLevel's face potential
        tmp<surfaceScalarField> cutLevelGhfB
        (
            const volScalarField& gh,
            const surfaceScalarField& ghf,
            const scalarField& ghPoints
        ) const;

        //- Log the settings
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
