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

Description
    Free surface of class Foam::functionObjects::drumObservables: the
    crossings of alpha = isoValue on the faces within a cell layer, also
    across processor boundaries (calcSurface), and the line fit of each
    layer's surface points with the angle, the surface midpoint, normal
    and tangent (fitLayers, by class lineFit).

\*---------------------------------------------------------------------------*/

#include "drumObservables.H"
#include "drumObservablesTools.H"
#include "lineFit.H"
#include "mathematicalConstants.H"
#include "syncTools.H"
#include "processorPolyPatch.H"

using namespace Foam::functionObjects::drumObservablesTools;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::functionObjects::drumObservables::calcSurface(const scalar t)
{
    surfLayer_.clear();
    surfPoint_.clear();
    surfU_.clear();

    autoPtr<volScalarField> alphaHold;
    autoPtr<volVectorField> UHold;
    const volScalarField* alphaPtr =
        lookupOrRead(mesh_, alphaName_, alphaHold);
    const volVectorField* UPtr = lookupOrRead(mesh_, UName_, UHold);
    if (!alphaPtr || !UPtr)
    {
        WarningInFunction
            << "drumObservables " << name() << ": field "
            << (alphaPtr ? UName_ : alphaName_)
            << " neither registered nor readable at time "
            << time_.timeName() << ": nothing measured" << endl;
        return false;
    }
    betaCase_ = readBeta(*UPtr);

    const scalarField& alpha = alphaPtr->primitiveField();
    const vectorField& U = UPtr->primitiveField();
    const vectorField& C = mesh_.C();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();

    // A face whose two cells lie in the same layer and whose alpha values
    // bracket isoValue: its linearly interpolated crossing
    auto addCrossing = [&]
    (
        const label layer,
        const scalar ao, const scalar an,
        const point& Co, const point& Cn,
        const vector& Uo, const vector& Un
    )
    {
        if ((ao < isoValue_) == (an < isoValue_))
        {
            return;
        }
        const scalar w = (isoValue_ - ao)/(an - ao);
        const point p = Co + w*(Cn - Co);
        const vector u = Uo + w*(Un - Uo);
        surfLayer_.append(layer);
        surfPoint_.append(frame_->labPosition(p, t));
        surfU_.append(frame_->labVelocity(p, u, t));
    };

    forAll(nei, facei)
    {
        const label o = own[facei];
        const label n = nei[facei];
        if (cellLayer_[o] == cellLayer_[n])
        {
            addCrossing
            (
                cellLayer_[o], alpha[o], alpha[n], C[o], C[n], U[o], U[n]
            );
        }
    }

    // Processor faces (a decomposed case): the neighbour cell's values from
    // the other side, each face counted by the lower-ranked processor only,
    // so that the crossings are those of the undecomposed mesh
    if (Pstream::parRun())
    {
        labelList nbrLayer;
        scalarField nbrAlpha;
        vectorField nbrU;
        pointField nbrC;
        syncTools::swapBoundaryCellList(mesh_, cellLayer_, nbrLayer);
        syncTools::swapBoundaryCellList(mesh_, alpha, nbrAlpha);
        syncTools::swapBoundaryCellList(mesh_, U, nbrU);
        syncTools::swapBoundaryCellPositions(mesh_, C, nbrC);

        const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
        forAll(pbm, patchi)
        {
            if (!isA<processorPolyPatch>(pbm[patchi]))
            {
                continue;
            }
            const processorPolyPatch& pp =
                refCast<const processorPolyPatch>(pbm[patchi]);
            if (!pp.owner())
            {
                continue;
            }
            forAll(pp, i)
            {
                const label facei = pp.start() + i;
                const label bFacei = facei - mesh_.nInternalFaces();
                const label o = own[facei];
                if (cellLayer_[o] == nbrLayer[bFacei])
                {
                    addCrossing
                    (
                        cellLayer_[o], alpha[o], nbrAlpha[bFacei],
                        C[o], nbrC[bFacei], U[o], nbrU[bFacei]
                    );
                }
            }
        }
    }

    allGatherAppend(surfLayer_);
    allGatherAppend(surfPoint_);
    allGatherAppend(surfU_);

    return true;
}


void Foam::functionObjects::drumObservables::fitLayers(const scalar t)
{
    const point& o = frame_->origin();
    const vector& a = frame_->axis();
    const label nL = layerZ_.size();
    const scalar sgn = (frame_->Omega(t) < 0) ? -1 : 1;

    results_.clear();
    results_.setSize(nL);

    // Surface points per layer, in (s, y)
    List<DynamicList<scalar>> sL(nL), yL(nL);
    List<scalar> uzSum(nL, Zero);
    forAll(surfPoint_, i)
    {
        const label l = surfLayer_[i];
        const vector r = surfPoint_[i] - o;
        sL[l].append(r & eh_);
        yL[l].append(r & up_);
        uzSum[l] += surfU_[i] & a;
    }

    // Fit the central part of the chord, without the points under the
    // surface and the outliers (class lineFit)
    const scalar dOut = (outlierDistance_ > 0) ? outlierDistance_ : 0.05*D_;
    lineFit fit(fitFraction_, dOut);
    forAll(results_, l)
    {
        layerResult& res = results_[l];
        const DynamicList<scalar>& s = sL[l];
        if (s.size() < 2)
        {
            continue;
        }
        res.uzMean = uzSum[l]/s.size();
        if (!fit.fit(s, yL[l]))
        {
            continue;
        }
        res.valid = true;
        res.b = fit.b();
        res.c = fit.c();
        res.theta = sgn*::atan(res.b)*180/constant::mathematical::pi;
        const scalar N = ::sqrt(1 + sqr(res.b));
        res.n = (up_ - res.b*eh_)/N;
        res.t = (eh_ + res.b*up_)/N;
        res.Ps = o + (res.c/N)*res.n + layerZ_[l]*a;
    }
}


// ************************************************************************* //
