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
#include "zeroGradientFvPatchFields.H"
#include "midPoint.H"
#include "alphaCrossings.H"

// * * * * * * * * * * * * * * Local Functions  * * * * * * * * * * * * * * //

namespace
{

// The mean over a triangle of max(h, 0), h linear with vertex values a, b, c
Foam::scalar positivePartMean(Foam::scalar a, Foam::scalar b, Foam::scalar c)
{
    using Foam::Swap;
    if (a > b) Swap(a, b);
    if (b > c) Swap(b, c);
    if (a > b) Swap(a, b);

    if (c <= 0)
    {
        return 0;
    }
    if (a >= 0)
    {
        return (a + b + c)/3;
    }
    if (b <= 0)
    {
        // Only the corner at c is positive: a sub-triangle of area ratio
        // s1 s2 and mean height c/3
        return (c/(c - a))*(c/(c - b))*c/3;
    }
    // Only the corner at a is negative: the whole minus that sub-triangle
    return (a + b + c)/3 - (a/(a - b))*(a/(a - c))*a/3;
}


// The cell's faces as triangles (face point-average, p_k, p_k+1), the
// decomposition of OpenFOAM's face areas and of makeDrumCase's exact fill:
// outward area vectors and the potential at the three corners
struct cellTriangles
{
    Foam::DynamicList<Foam::vector> area;
    Foam::DynamicList<Foam::FixedList<Foam::scalar, 3>> phi;

    cellTriangles
    (
        const Foam::polyMesh& mesh,
        const Foam::label celli,
        const Foam::scalarField& phiPoints
    )
    {
        const Foam::pointField& pts = mesh.points();
        for (const Foam::label facei : mesh.cells()[celli])
        {
            const Foam::face& f = mesh.faces()[facei];
            const Foam::scalar sign = (mesh.faceOwner()[facei] == celli) ? 1 : -1;

            Foam::point fc(Foam::Zero);
            Foam::scalar phic = 0;
            for (const Foam::label pi : f)
            {
                fc += pts[pi];
                phic += phiPoints[pi];
            }
            fc /= f.size();
            phic /= f.size();

            forAll(f, k)
            {
                const Foam::label p0 = f[k];
                const Foam::label p1 = f.fcIndex(k);
                area.append
                (
                    sign*0.5*((pts[p0] - fc) ^ (pts[f[p1]] - fc))
                );
                Foam::FixedList<Foam::scalar, 3> v;
                v[0] = phic;
                v[1] = phiPoints[p0];
                v[2] = phiPoints[f[p1]];
                phi.append(v);
            }
        }
    }

    // Volume where the (linear) potential exceeds level, by the divergence
    // theorem with F = max(phi - level, 0) G/|G|^2 (div F = 1 there, F = 0
    // on the level surface)
    Foam::scalar volumeAbove(const Foam::scalar level, const Foam::vector& G)
        const
    {
        const Foam::scalar magSqrG = Foam::magSqr(G);
        Foam::scalar v = 0;
        forAll(area, i)
        {
            v += (G & area[i])
               *positivePartMean
                (
                    phi[i][0] - level, phi[i][1] - level, phi[i][2] - level
                );
        }
        return v/magSqrG;
    }
};

} // End anonymous namespace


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
    const word key("buoyancyPotential");
    if (pimpleDict.found(key))
    {
        const word value(pimpleDict.get<word>(key));
        if (!potentialModeNames.found(value))
        {
            FatalIOErrorInFunction(pimpleDict)
                << "Entry '" << key << "' in " << pimpleDict.name() << " is '"
                << value << "': where the buoyancy flux takes gh, allowed: "
                << "faceCentre (interFoam, default), freeSurface or cutLevel"
                << nl << exit(FatalIOError);
        }
        mode_ = potentialModeNames.get(value);
    }
    else
    {
        mode_ = potentialMode::faceCentre;
    }

    nLayers_ = pimpleDict.lookupOrDefault<label>("buoyancyLayers", 3);
    if (nLayers_ < 1)
    {
        FatalIOErrorInFunction(pimpleDict)
            << "Entry 'buoyancyLayers' in " << pimpleDict.name() << " is "
            << nLayers_ << ": the cells on either side of the free surface"
            << " that take its potential, allowed range: an integer >= 1"
            << " (default 3)" << nl << exit(FatalIOError);
    }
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

        forAll(mesh.boundary(), patchi)
        {
            const fvPatch& pp = mesh.boundary()[patchi];

            if (!pp.coupled())
            {
                continue;
            }

            const scalarField kN(known.boundaryField()[patchi].patchNeighbourField());
            const scalarField gN(ghs.boundaryField()[patchi].patchNeighbourField());
            const labelUList& faceCells = pp.faceCells();

            forAll(pp, i)
            {
                if (kN[i] > 0.5 && knownI[faceCells[i]] < 0.5)
                {
                    sumGh[faceCells[i]] += gN[i];
                    count[faceCells[i]] += 1;
                }
            }
        }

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


Foam::tmp<Foam::volScalarField> Foam::interfaceBuoyancy::cutLevels
(
    const volScalarField& gh,
    const scalarField& ghPoints,
    volScalarField& isCut,
    scalarField& isoArea
) const
{
    const fvMesh& mesh = alpha_.mesh();

    tmp<volScalarField> tlevel
    (
        new volScalarField
        (
            IOobject("ghCutLevel", mesh.time().timeName(), mesh),
            gh
        )
    );
    volScalarField& level = tlevel.ref();
    scalarField& levelI = level.primitiveFieldRef();
    scalarField& cutI = isCut.primitiveFieldRef();
    cutI = 0;
    isoArea.setSize(mesh.nCells());
    isoArea = 0;

    // The grains lie where gh is larger (deeper in the potential). Per
    // interface cell: the potential's gradient from its points (exact for
    // a linear potential), then the level whose super-level volume is
    // alpha V, by bisection on the triangulated cell
    const pointField& pts = mesh.points();
    const scalarField& a = alpha_.primitiveField();
    forAll(a, celli)
    {
        if (a[celli] <= cutTolerance_ || a[celli] >= 1 - cutTolerance_)
        {
            continue;
        }

        const labelList& cp = mesh.cellPoints(celli);
        point xm(Zero);
        scalar phim = 0;
        scalar lo = GREAT, hi = -GREAT;
        for (const label pi : cp)
        {
            xm += pts[pi];
            phim += ghPoints[pi];
            lo = min(lo, ghPoints[pi]);
            hi = max(hi, ghPoints[pi]);
        }
        xm /= cp.size();
        phim /= cp.size();

        symmTensor M(Zero);
        vector b(Zero);
        for (const label pi : cp)
        {
            const vector d(pts[pi] - xm);
            M += sqr(d);
            b += d*(ghPoints[pi] - phim);
        }
        const vector G(inv(M) & b);
        if (hi - lo < SMALL || magSqr(G) < VSMALL)
        {
            continue;
        }

        const cellTriangles tris(mesh, celli, ghPoints);
        const scalar V = tris.volumeAbove(lo - 1, G);
        const scalar target = a[celli]*V;

        for (label iter = 0; iter < 100 && hi - lo > 1e-14*(mag(hi) + mag(lo) + 1); ++iter)
        {
            const scalar mid = 0.5*(lo + hi);
            if (tris.volumeAbove(mid, G) > target)
            {
                lo = mid;
            }
            else
            {
                hi = mid;
            }
        }
        const scalar level = 0.5*(lo + hi);

        // The level surface's area, |G| |dV/dlevel|, weights the mean level
        const scalar dl = 1e-6*mag(G)*cbrt(V);
        isoArea[celli] =
            mag(G)*(tris.volumeAbove(level - dl, G) - tris.volumeAbove(level + dl, G))
           /(2*dl);
        levelI[celli] = level;
        cutI[celli] = 1;
    }

    level.correctBoundaryConditions();
    isCut.correctBoundaryConditions();

    return tlevel;
}


Foam::tmp<Foam::volScalarField>
Foam::interfaceBuoyancy::interfaceCellFlags() const
{
    const fvMesh& mesh = alpha_.mesh();
    return tmp<volScalarField>::New
    (
        IOobject("isCut", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
}


bool Foam::interfaceBuoyancy::meanCutLevel
(
    const volScalarField& gh,
    const scalarField& ghPoints,
    scalar& level
) const
{
    tmp<volScalarField> tisCut(interfaceCellFlags());
    volScalarField& isCut = tisCut.ref();
    scalarField isoArea;
    const tmp<volScalarField> tlevel(cutLevels(gh, ghPoints, isCut, isoArea));

    scalar sumA = gSum(isoArea);
    if (sumA <= 0)
    {
        return false;
    }
    level = gSum(isoArea*tlevel().primitiveField())/sumA;
    return true;
}


Foam::tmp<Foam::surfaceScalarField> Foam::interfaceBuoyancy::cutLevelGhfB
(
    const volScalarField& gh,
    const surfaceScalarField& ghf,
    const scalarField& ghPoints
) const
{
    const fvMesh& mesh = alpha_.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();

    tmp<volScalarField> tisCut(interfaceCellFlags());
    volScalarField& isCut = tisCut.ref();
    scalarField isoArea;
    const tmp<volScalarField> tlevel(cutLevels(gh, ghPoints, isCut, isoArea));
    const volScalarField& level = tlevel();

    tmp<surfaceScalarField> tghfB(new surfaceScalarField("ghfB", ghf));
    surfaceScalarField& ghfB = tghfB.ref();

    // The face takes the cut cells' level (their mean when both are cut);
    // faces between uncut cells keep their centre's potential
    auto faceLevel = [](scalar cP, scalar lP, scalar cN, scalar lN, scalar g)
    {
        if (cP > 0.5 && cN > 0.5)
        {
            return 0.5*(lP + lN);
        }
        else if (cP > 0.5)
        {
            return lP;
        }
        else if (cN > 0.5)
        {
            return lN;
        }
        return g;
    };

    scalarField& ghfBI = ghfB.primitiveFieldRef();
    forAll(own, facei)
    {
        const label P = own[facei];
        const label N = nei[facei];
        ghfBI[facei] = faceLevel
        (
            isCut[P], level[P], isCut[N], level[N], ghfBI[facei]
        );
    }

    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];
        if (!pp.coupled())
        {
            continue;
        }
        const scalarField cN(isCut.boundaryField()[patchi].patchNeighbourField());
        const scalarField lN(level.boundaryField()[patchi].patchNeighbourField());
        const labelUList& faceCells = pp.faceCells();
        scalarField& pghfB = ghfB.boundaryFieldRef()[patchi];

        forAll(pp, i)
        {
            const label P = faceCells[i];
            pghfB[i] = faceLevel(isCut[P], level[P], cN[i], lN[i], pghfB[i]);
        }
    }

    return tghfB;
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
