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
    Sampling along the normal line of class
    Foam::functionObjects::drumObservables (calcLayers): after the line fit
    of each layer (fitLayers), U, alpha and I are interpolated at nSamples
    points of the normal line through the axis (with the interpolation
    scheme of the entry interpolationScheme; the default, cellGradient, is
    class interpolationCellGradient), and the local free surface, the
    surface velocity (u_mid, |u|, u_axial) and the flowing-layer thickness
    h are taken from the samples.

\*---------------------------------------------------------------------------*/

#include "drumObservables.H"
#include "drumObservablesTools.H"
#include "interpolation.H"

using namespace Foam::functionObjects::drumObservablesTools;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::drumObservables::calcLayers(const scalar t)
{
    fitLayers(t);

    const point& o = frame_->origin();
    const vector& a = frame_->axis();
    const tensor RT = frame_->R(frame_->theta(t)).T();

    // Sample along the normal lines
    autoPtr<volVectorField> UHold;
    autoPtr<volScalarField> alphaHold, IHold;
    const volVectorField& U = *lookupOrRead(mesh_, UName_, UHold);
    const volScalarField& alpha = *lookupOrRead(mesh_, alphaName_, alphaHold);
    const volScalarField* IPtr = lookupOrRead(mesh_, IName_, IHold);

    const autoPtr<interpolation<vector>> interpU
    (
        interpolation<vector>::New(interpolationScheme_, U)
    );
    const autoPtr<interpolation<scalar>> interpAlpha
    (
        interpolation<scalar>::New(interpolationScheme_, alpha)
    );
    autoPtr<interpolation<scalar>> interpI;
    if (IPtr)
    {
        interpI = interpolation<scalar>::New(interpolationScheme_, *IPtr);
    }

    forAll(results_, l)
    {
        layerResult& res = results_[l];
        if (!res.valid)
        {
            continue;
        }
        const scalar dMax = res.c/::sqrt(1 + sqr(res.b)) + 0.5*D_;
        if (dMax <= 0)
        {
            continue;
        }
        // From above the fitted line: the local surface may lie above it
        const scalar dUp = 2*((outlierDistance_ > 0) ? outlierDistance_ : 0.05*D_);
        const scalar dd = (dUp + dMax)/(nSamples_ - 1);

        List<scalar> found(nSamples_, Zero);
        List<vector> uS(nSamples_, Zero);
        List<scalar> aS(nSamples_, Zero);
        List<scalar> iS(nSamples_, Zero);
        for (label k = 0; k < nSamples_; ++k)
        {
            const point pLab = res.Ps - (k*dd - dUp)*res.n;
            const point pFrame = o + (RT & (pLab - o));
            const label celli = mesh_.findCell(pFrame);
            if (celli < 0)
            {
                continue;
            }
            found[k] = 1;
            const vector u = interpU->interpolate(pFrame, celli);
            uS[k] = frame_->labVelocity(pFrame, u, t);
            aS[k] = interpAlpha->interpolate(pFrame, celli);
            if (interpI.valid())
            {
                iS[k] = interpI->interpolate(pFrame, celli);
            }
        }
        if (Pstream::parRun())
        {
            Pstream::listCombineGather(found, plusEqOp<scalar>());
            Pstream::listCombineGather(uS, plusEqOp<vector>());
            Pstream::listCombineGather(aS, plusEqOp<scalar>());
            Pstream::listCombineGather(iS, plusEqOp<scalar>());
            Pstream::listCombineScatter(found);
            Pstream::listCombineScatter(uS);
            Pstream::listCombineScatter(aS);
            Pstream::listCombineScatter(iS);
        }

        for (label k = 0; k < nSamples_; ++k)
        {
            if (found[k] > 0)
            {
                res.depth.append(k*dd - dUp);
                res.pts.append(res.Ps - (k*dd - dUp)*res.n);
                res.uLab.append(uS[k]/found[k]);
                res.alpha.append(aS[k]/found[k]);
                if (IPtr)
                {
                    // I = d gammaDot/sqrt(p/rho_p) is a property of the
                    // grains: in the air and the diffuse surface, where p
                    // -> 0, the model's capped value (up to 1e300) says
                    // nothing, so it is written as nan
                    res.I.append
                    (
                        res.alpha.last() >= alphaBed_
                      ? iS[k]/found[k]
                      : NaN
                    );
                }
            }
        }

        if (res.depth.empty())
        {
            continue;
        }

        // The local free surface: the crossing of isoValue from the air
        // above to the grains below nearest to P_s (depth 0)
        label kSurf = -1;
        for (label k = 1; k < res.depth.size(); ++k)
        {
            if (res.alpha[k] >= isoValue_ && res.alpha[k-1] < isoValue_)
            {
                const scalar dk =
                    res.depth[k-1]
                  + (isoValue_ - res.alpha[k-1])
                   /(res.alpha[k] - res.alpha[k-1])
                   *(res.depth[k] - res.depth[k-1]);
                if (kSurf < 0 || mag(dk) < mag(res.dSurface))
                {
                    kSurf = k;
                    res.dSurface = dk;
                }
            }
        }
        if (kSurf < 0)
        {
            continue;
        }
        res.surfaceValid = true;
        const scalar dSurf = res.dSurface;

        // Surface velocity: that of the grains at the local surface, not
        // of the air (whose spurious currents would enter a value taken on
        // the air's side). The velocity of the top of the bed (the first
        // sample below the surface with alpha >= alphaBed) and of a sample
        // below it is extrapolated linearly to the surface, over a
        // baseline at least as long as the extrapolation
        label kBed = -1;
        for (label k = kSurf; k < res.depth.size(); ++k)
        {
            if (res.alpha[k] >= alphaBed_)
            {
                kBed = k;
                break;
            }
        }
        vector uSurf = Zero;
        if (kBed >= 0)
        {
            const scalar dBed = res.depth[kBed];
            const scalar baseline = max(dBed - dSurf, dd);
            uSurf = res.uLab[kBed];
            for (label k = kBed + 1; k < res.depth.size(); ++k)
            {
                if (res.depth[k] >= dBed + baseline - 1e-9*dd)
                {
                    uSurf +=
                        (dSurf - dBed)/(res.depth[k] - dBed)
                       *(res.uLab[k] - res.uLab[kBed]);
                    break;
                }
            }
            // Down the slope: -t for a surface rising with s (b >= 0)
            const vector tDown = -sign(res.b)*res.t;
            res.uValid = true;
            res.uMid = uSurf & tDown;
            res.uAbs = mag(uSurf);
            res.uAxial = uSurf & a;
        }

        // Flowing layer: from the local surface down to the first depth
        // where the velocity down the slope vanishes (linear between the
        // samples, starting from the surface's own value); none (h = 0)
        // when the surface does not move down the slope
        if (res.uValid)
        {
            const vector tDown = -sign(res.b)*res.t;
            if (res.uMid <= 0)
            {
                res.h = 0;
                res.hValid = true;
            }
            else
            {
                scalar dPrev = dSurf;
                scalar uPrev = res.uMid;
                for (label k = kSurf; k < res.depth.size(); ++k)
                {
                    const scalar uk = res.uLab[k] & tDown;
                    if (uk <= 0)
                    {
                        res.h =
                            dPrev
                          + uPrev/(uPrev - uk)*(res.depth[k] - dPrev)
                          - dSurf;
                        res.hValid = true;
                        break;
                    }
                    dPrev = res.depth[k];
                    uPrev = uk;
                }
            }
        }
    }
}


// ************************************************************************* //
