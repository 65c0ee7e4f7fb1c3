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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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

    surfaceScalarField::Boundary& ghfBbf = ghfB.boundaryFieldRef();
    forAllCoupledNeighbours
    (
        isCut, level,
        [&](label patchi, label i, label P, scalar cN, scalar lN)
        {
            scalar& g = ghfBbf[patchi][i];
            g = faceLevel(isCut[P], level[P], cN, lN, g);
        }
    );

    return tghfB;
}


// ************************************************************************* //
