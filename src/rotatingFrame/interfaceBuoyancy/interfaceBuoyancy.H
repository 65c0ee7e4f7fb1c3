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
    The face potential of the VoF buoyancy flux -ghfB snGrad(rho) |Sf|.

    In the continuum the buoyancy -gh grad(rho) lives on the free surface,
    where gh is the potential of the surface itself, gh_s:
    -gh grad(rho) = -gh_s grad(rho). interFoam evaluates gh at the face
    centres (ghfB = ghf), which differs from gh_s by g times the distance of
    the face from the surface: a flux that is not a discrete gradient where
    the surface cuts cells, and the air (rho_air/rho_grains = 7e-4) is
    driven by it (metres per second in a drum at rest).

    buoyancyPotential freeSurface evaluates it at the surface:
      1. at every line between neighbouring cell centres that the
         alpha = 0.5 surface crosses (internal, processor and cyclic faces),
         gh_c = gh_P + w (gh_N - gh_P), w = (0.5 - alpha_P)/(alpha_N - alpha_P);
      2. each cell next to a crossing takes the area-weighted mean of its
         crossings' gh_c as its surface potential gh_s;
      3. gh_s is carried nLayers cells further out on either side (each cell
         the mean of its known neighbours), across processor boundaries;
      4. the other cells keep their own gh (no surface near them: a drop of
         grains in the air, pure phases where snGrad(rho) = 0);
      5. ghfB = (gh_s,P + gh_s,N)/2 on the faces.

    A flat surface at rest on an isoline of gh whose alpha profile is linear
    in gh across the crossed lines (makeDrumCase --interface-width) has
    gh_c = gh_surface on every crossing: ghfB is uniform where rho varies,
    the buoyancy flux is the gradient of a constant times rho and p_rgh
    balances it exactly. Where the surface tilts, gh_s follows it: the
    buoyancy is the same force, taken at the surface.

    buoyancyPotential cutLevel takes, in every interface cell
    (1e-6 < alpha < 1 - 1e-6), the level of gh whose level surface cuts the
    cell at its volume fraction: with gh at the mesh points and its gradient
    G fitted to them (exact for a potential linear across the cell), the
    volume where gh > level is the flux of max(gh - level, 0) G/|G|^2
    through the cell's faces, triangulated about their point averages (the
    decomposition of OpenFOAM's face areas and of makeDrumCase's exact
    fill), and the level is found by bisection. (OpenFOAM's isoCutCell
    triangulates warped faces differently and left a 3D polyhedral drum
    off balance by 1e-4 m/s at the first step.) ghfB is that level on
    faces next to an interface cell (the mean of the two when both are),
    ghf elsewhere, and the solver references gh to the area-weighted mean
    of the levels (hydrostaticReference freeSurface). A level surface then
    has one potential, 0: the buoyancy flux vanishes and a drum at rest is
    balanced to round-off wherever the surface cuts cells (2D and 3D,
    O-grid and polyhedra, fills 0.2-0.8; tests/drumCase/restCutCells).
    Verified at rest only: while rotating it made the air faster (the
    solver warns).

    buoyancyPotential faceCentre (the default) is interFoam's and the
    thesis': ghfB = ghf. freeSurface is an option under test: it quiets the
    air of a drum (at rest 3.6 times, rotating 15-20 %), but on the
    Bagnold incline it raises the L2 error at coarse layers (10 cells
    1.2e-2 -> 8.8e-2, 20 cells 2.9e-3 -> 4.1e-2; doc/pressureReference.md).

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
