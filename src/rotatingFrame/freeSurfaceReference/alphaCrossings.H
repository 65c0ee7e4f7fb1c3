/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Function
    Foam::forAllAlphaCrossings

Description
    Visits every line between neighbouring cell centres (internal faces and
    the coupled sides of processor and cyclic patches) that the alpha = iso
    surface crosses, with f interpolated linearly to the crossing point:

        f_c = f_P + w (f_N - f_P),  w = (iso - alpha_P)/(alpha_N - alpha_P)

    visit(P, N, magSf, f_c): N is the neighbour cell, or -1 on a coupled
    patch (the other side is visited by its own processor or patch half).
    Used by freeSurfaceReference and interfaceBuoyancy.

SourceFiles
    alphaCrossings.H (header only)

\*---------------------------------------------------------------------------*/

#ifndef alphaCrossings_H
#define alphaCrossings_H

#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class Visitor>
void forAllAlphaCrossings
(
    const volScalarField& alpha,
    const volScalarField& f,
    const scalar iso,
    Visitor visit
)
{
    const fvMesh& mesh = alpha.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& magSf = mesh.magSf();

    forAll(own, facei)
    {
        const label P = own[facei];
        const label N = nei[facei];
        const scalar aP = alpha[P];
        const scalar aN = alpha[N];

        if ((aP - iso)*(aN - iso) < 0)
        {
            visit
            (
                P, N, magSf[facei],
                f[P] + (iso - aP)/(aN - aP)*(f[N] - f[P])
            );
        }
    }

    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];

        if (!pp.coupled())
        {
            continue;
        }

        const scalarField aP(alpha.boundaryField()[patchi].patchInternalField());
        const scalarField aN(alpha.boundaryField()[patchi].patchNeighbourField());
        const scalarField fP(f.boundaryField()[patchi].patchInternalField());
        const scalarField fN(f.boundaryField()[patchi].patchNeighbourField());
        const labelUList& faceCells = pp.faceCells();
        const scalarField& pMagSf = pp.magSf();

        forAll(pp, i)
        {
            if ((aP[i] - iso)*(aN[i] - iso) < 0)
            {
                visit
                (
                    faceCells[i], label(-1), pMagSf[i],
                    fP[i] + (iso - aP[i])/(aN[i] - aP[i])*(fN[i] - fP[i])
                );
            }
        }
    }
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
