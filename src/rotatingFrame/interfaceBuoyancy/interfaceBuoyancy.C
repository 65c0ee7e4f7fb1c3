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

\*---------------------------------------------------------------------------*/

#include "interfaceBuoyancy.H"
#include "granularInput.H"
#include "zeroGradientFvPatchFields.H"
#include "midPoint.H"
#include "alphaCrossings.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::interfaceBuoyancy::potentialMode>
Foam::interfaceBuoyancy::potentialModeNames
({
    { potentialMode::faceCentre, "faceCentre" },
    { potentialMode::freeSurface, "freeSurface" },
    { potentialMode::cutLevel, "cutLevel" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::interfaceBuoyancy::interfaceBuoyancy
(
    const volScalarField& alpha,
    const dictionary& pimpleDict
)
:
    alpha_(alpha),
    mode_(potentialMode::faceCentre),
    nLayers_(3),
    cutTolerance_(1e-6)
{
    read(pimpleDict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::interfaceBuoyancy::read(const dictionary& pimpleDict)
{
    using namespace granularInput;

    mode_ = potentialModeNames.get
    (
        getWordInListOrDefault
        (
            pimpleDict, "buoyancyPotential",
            potentialModeNames[potentialMode::faceCentre],
            potentialModeNames.toc(), "where the buoyancy flux takes gh"
        )
    );

    nLayers_ = getLabelInRangeOrDefault
    (
        pimpleDict, "buoyancyLayers", 3, 1, labelMax,
        "the cells on either side of the free surface that take its"
        " potential, an integer >= 1"
    );
}


Foam::tmp<Foam::volScalarField> Foam::interfaceBuoyancy::surfacePotential
(
    const volScalarField& gh
) const
{
    const fvMesh& mesh = alpha_.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalar iso = 0.5;

    // Sums of the crossings' potential and weights per cell
    tmp<volScalarField> tghs
    (
        new volScalarField
        (
            IOobject("ghSurface", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar(gh.dimensions(), Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    );
    volScalarField& ghs = tghs.ref();

    volScalarField known
    (
        IOobject("ghSurfaceKnown", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );

    scalarField sumW(mesh.nCells(), Zero);
    scalarField& ghsI = ghs.primitiveFieldRef();

    forAllAlphaCrossings
    (
        alpha_, gh, iso,
        [&](label P, label N, scalar magSf, scalar ghc)
        {
            ghsI[P] += magSf*ghc;
            sumW[P] += magSf;
            if (N >= 0)
            {
                ghsI[N] += magSf*ghc;
                sumW[N] += magSf;
            }
        }
    );

    scalarField& knownI = known.primitiveFieldRef();
    forAll(ghsI, celli)
    {
        if (sumW[celli] > 0)
        {
            ghsI[celli] /= sumW[celli];
            knownI[celli] = 1;
        }
    }

    // Carry the surface potential nLayers cells out: each unknown cell
    // takes the mean of its known neighbours of the previous layer
    for (label layer = 0; layer < nLayers_; ++layer)
    {
        ghs.correctBoundaryConditions();
        known.correctBoundaryConditions();

        scalarField sumGh(mesh.nCells(), Zero);
        scalarField count(mesh.nCells(), Zero);

        forAll(own, facei)
        {
            const label P = own[facei];
            const label N = nei[facei];

            if (knownI[P] > 0.5 && knownI[N] < 0.5)
            {
                sumGh[N] += ghsI[P];
                count[N] += 1;
            }
            else if (knownI[N] > 0.5 && knownI[P] < 0.5)
            {
                sumGh[P] += ghsI[N];
                count[P] += 1;
            }
        }

        forAllCoupledNeighbours
        (
            known, ghs,
            [&](label, label, label P, scalar knownN, scalar ghsN)
            {
                if (knownN > 0.5 && knownI[P] < 0.5)
                {
                    sumGh[P] += ghsN;
                    count[P] += 1;
                }
            }
        );

        forAll(ghsI, celli)
        {
            if (count[celli] > 0)
            {
                ghsI[celli] = sumGh[celli]/count[celli];
                knownI[celli] = 1;
            }
        }
    }

    // No surface near: the cell's own potential
    forAll(ghsI, celli)
    {
        if (knownI[celli] < 0.5)
        {
            ghsI[celli] = gh[celli];
        }
    }

    ghs.correctBoundaryConditions();

    return tghs;
}


Foam::tmp<Foam::surfaceScalarField> Foam::interfaceBuoyancy::ghfB
(
    const volScalarField& gh,
    const surfaceScalarField& ghf
) const
{
    if (faceCentre())
    {
        return tmp<surfaceScalarField>(ghf);
    }
    if (mode_ == potentialMode::cutLevel)
    {
        FatalErrorInFunction
            << "buoyancyPotential cutLevel needs the potential at the mesh"
            << " points (ghfB(gh, ghf, ghPoints))" << exit(FatalError);
    }

    tmp<surfaceScalarField> tghfB
    (
        midPoint<scalar>(alpha_.mesh()).interpolate(surfacePotential(gh))
    );
    tghfB.ref().rename("ghfB");
    return tghfB;
}


void Foam::interfaceBuoyancy::writeInfo(Ostream& os) const
{
    os  << "Buoyancy potential: " << potentialModeNames[mode_];
    if (faceCentre())
    {
        os  << " (gh at the face centres, interFoam's)" << nl;
    }
    else if (mode_ == potentialMode::cutLevel)
    {
        os  << " (gh of the level surface that cuts each interface cell at"
            << " its volume fraction)" << nl;
    }
    else
    {
        os  << " (gh of the free surface, carried " << nLayers_
            << " cells out from the alpha = 0.5 crossings)" << nl;
    }
}


// ************************************************************************* //
