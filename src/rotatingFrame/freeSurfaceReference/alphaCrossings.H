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
    forAllCoupledNeighbours visits the coupled faces with the other side's
    values of two cell fields.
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

//- Visits every face of the coupled (processor, cyclic) patches with the
//  values of the cell fields a and b on the other side:
//  visit(patchi, i, celli, aN, bN), celli the face's own cell
template<class Visitor>
void forAllCoupledNeighbours
(
    const volScalarField& a,
    const volScalarField& b,
    Visitor visit
)
{
    const fvMesh& mesh = a.mesh();

    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& pp = mesh.boundary()[patchi];

        if (!pp.coupled())
        {
            continue;
        }

        const scalarField aN(a.boundaryField()[patchi].patchNeighbourField());
        const scalarField bN(b.boundaryField()[patchi].patchNeighbourField());
        const labelUList& faceCells = pp.faceCells();

        forAll(pp, i)
        {
            visit(patchi, i, faceCells[i], aN[i], bN[i]);
        }
    }
}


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

    forAllCoupledNeighbours
    (
        alpha, f,
        [&](label patchi, label i, label P, scalar aN, scalar fN)
        {
            const scalar aP = alpha[P];

            if ((aP - iso)*(aN - iso) < 0)
            {
                visit
                (
                    P, label(-1), mesh.boundary()[patchi].magSf()[i],
                    f[P] + (iso - aP)/(aN - aP)*(fN - f[P])
                );
            }
        }
    );
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
