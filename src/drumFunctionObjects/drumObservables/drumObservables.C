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

#include "drumObservables.H"
#include "windowStatistics.H"
#include "addToRunTimeSelectionTable.H"
#include "uniformDimensionedFields.H"
#include "interpolation.H"
#include "gradScheme.H"
#include "IStringStream.H"
#include "partialSlipFvPatchFields.H"
#include "OFstream.H"
#include "IFstream.H"
#include "mathematicalConstants.H"
#include "Switch.H"
#include "syncTools.H"
#include "processorPolyPatch.H"
#include <algorithm>
#include <limits>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(drumObservables, 0);
    addToRunTimeSelectionTable(functionObject, drumObservables, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

const Foam::scalar NaN = std::numeric_limits<Foam::scalar>::quiet_NaN();

//- Gather a list from all processors onto all processors (appended in
//  processor order)
template<class T>
void allGatherAppend(Foam::DynamicList<T>& list)
{
    using namespace Foam;
    if (!Pstream::parRun())
    {
        return;
    }
    List<List<T>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = list;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    list.clear();
    for (const List<T>& l : all)
    {
        list.append(l);
    }
}

//- Write a value or nan
void writeValue(Foam::Ostream& os, const bool valid, const Foam::scalar v)
{
    if (valid && std::isfinite(v))
    {
        os << v;
    }
    else
    {
        os << "nan";
    }
}

//- A value or null (JSON)
void writeJson(Foam::Ostream& os, const Foam::scalar v)
{
    if (std::isfinite(v))
    {
        os << v;
    }
    else
    {
        os << "null";
    }
}

//- Field from the registry, or read from the current time (held)
template<class FieldType>
const FieldType* lookupOrRead
(
    const Foam::fvMesh& mesh,
    const Foam::word& name,
    Foam::autoPtr<FieldType>& holder
)
{
    using namespace Foam;
    if (mesh.foundObject<FieldType>(name))
    {
        return &mesh.lookupObject<FieldType>(name);
    }
    IOobject io
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (io.typeHeaderOk<FieldType>(true))
    {
        holder.reset(new FieldType(io, mesh));
        return holder.get();
    }
    return nullptr;
}

//- Values of a field at points in known cells: an interpolation scheme of
//  OpenFOAM, or "cellGradient": the cell value plus the least-squares
//  gradient times the offset from the cell centre (exact for linear fields
//  on any mesh; on an extruded mesh at the cell-centre z the wall values of
//  the end walls do not enter)
template<class Type>
class lineInterpolator
{
    typedef Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>
        fieldType;
    typedef Foam::GeometricField
    <
        typename Foam::outerProduct<Foam::vector, Type>::type,
        Foam::fvPatchField,
        Foam::volMesh
    > gradFieldType;

    const fieldType& vf_;
    Foam::autoPtr<Foam::interpolation<Type>> interp_;
    Foam::tmp<gradFieldType> grad_;

public:

    lineInterpolator(const Foam::word& scheme, const fieldType& vf)
    :
        vf_(vf)
    {
        using namespace Foam;
        if (scheme == "cellGradient")
        {
            IStringStream is("leastSquares");
            grad_ = fv::gradScheme<Type>::New(vf.mesh(), is)().grad
            (
                vf,
                "drumObservablesGrad(" + vf.name() + ')'
            );
        }
        else
        {
            interp_ = interpolation<Type>::New(scheme, vf);
        }
    }

    Type operator()(const Foam::point& p, const Foam::label celli) const
    {
        if (interp_.valid())
        {
            return interp_->interpolate(p, celli);
        }
        return
            vf_[celli]
          + ((p - vf_.mesh().C()[celli]) & grad_()[celli]);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const char* const
Foam::functionObjects::drumObservables::columnNames[nColumns] =
{
    "theta_centre", "theta_wall", "h_centre", "h_wall",
    "u_mid_centre", "u_mid_wall", "u_abs_centre", "u_abs_wall",
    "u_axial_centre", "u_axial_wall"
};


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::functionObjects::drumObservables::readRanged
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar low,
    const bool lowOpen,
    const scalar high,
    const bool highOpen,
    const char* meaning
)
{
    const scalar v = dict.lookupOrDefault<scalar>(key, deflt);
    const bool okLow = lowOpen ? (v > low) : (v >= low);
    const bool okHigh = highOpen ? (v < high) : (v <= high);
    if (!okLow || !okHigh || !std::isfinite(v))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << v << " in dictionary "
            << dict.name() << " is out of range: " << meaning
            << ", allowed " << low << (lowOpen ? " < " : " <= ") << key
            << (highOpen ? " < " : " <= ") << high << nl
            << exit(FatalIOError);
    }
    return v;
}


Foam::label Foam::functionObjects::drumObservables::readLabelRanged
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label low,
    const label high,
    const char* meaning
)
{
    const scalar v = readRanged(dict, key, deflt, low, false, high, false, meaning);
    if (v != std::round(v))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << " must be an integer, allowed " << low << " <= " << key
            << " <= " << high << Foam::nl << exit(FatalIOError);
    }
    return label(v);
}


Foam::scalar Foam::functionObjects::drumObservables::readOptionalPositive
(
    const dictionary& dict,
    const word& key,
    const char* meaning
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return -1;
    }
    const scalar v = dict.get<scalar>(key, keyType::LITERAL);
    if (!(v > 0) || !std::isfinite(v))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << v << " in dictionary "
            << dict.name() << " is out of range: " << meaning
            << ", allowed " << key << " > 0" << nl
            << exit(FatalIOError);
    }
    return v;
}


void Foam::functionObjects::drumObservables::readGravity()
{
    IOobject io
    (
        "g",
        time_.constant(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        FatalErrorInFunction
            << "drumObservables " << name() << ": cannot read the lab "
            << "gravity vector constant/g" << nl << exit(FatalError);
    }
    const uniformDimensionedVectorField g(io);
    gLab_ = g.value();

    const vector& a = frame_->axis();
    vector gp = gLab_ - (gLab_ & a)*a;
    if (mag(gp) < SMALL*max(mag(gLab_), VSMALL) || mag(gp) < VSMALL)
    {
        FatalErrorInFunction
            << "drumObservables " << name() << ": the gravity " << gLab_
            << " of constant/g is parallel to the axis " << a
            << " (or zero): no free-surface angle can be measured" << nl
            << exit(FatalError);
    }
    up_ = -gp/mag(gp);
    eh_ = up_ ^ a;
}


void Foam::functionObjects::drumObservables::calcGeometry()
{
    const point& o = frame_->origin();
    const vector& a = frame_->axis();

    // Diameter and axial extent from the points
    const pointField& pts = mesh_.points();
    scalar rMax = 0;
    scalar zMin = GREAT;
    scalar zMax = -GREAT;
    for (const point& p : pts)
    {
        const vector r = p - o;
        const scalar z = r & a;
        rMax = max(rMax, mag(r - z*a));
        zMin = min(zMin, z);
        zMax = max(zMax, z);
    }
    reduce(rMax, maxOp<scalar>());
    reduce(zMin, minOp<scalar>());
    reduce(zMax, maxOp<scalar>());

    D_ = (DUser_ > 0) ? DUser_ : 2*rMax;
    if (WUser_ > 0)
    {
        W_ = WUser_;
    }
    else if (mag(zMin) < 1e-6*2*rMax)
    {
        W_ = 2*zMax;        // half drum: centre plane at z = 0
    }
    else
    {
        W_ = zMax - zMin;
    }

    // Cell layers along the axis
    const vectorField& C = mesh_.C();
    scalarField zc((C - o) & a);
    cellLayer_.setSize(mesh_.nCells());

    if (nLayersBins_ > 0)
    {
        const scalar dz = (zMax - zMin)/nLayersBins_;
        layerZ_.setSize(nLayersBins_);
        forAll(layerZ_, i)
        {
            layerZ_[i] = zMin + (i + 0.5)*dz;
        }
        forAll(zc, celli)
        {
            cellLayer_[celli] =
                min(nLayersBins_ - 1, max(0, label((zc[celli] - zMin)/dz)));
        }
    }
    else
    {
        const scalar tol = 1e-6*max(2*rMax, VSMALL);

        auto cluster = [tol](List<scalar>& z)
        {
            std::sort(z.begin(), z.end());
            DynamicList<scalar> reps(z.size());
            forAll(z, i)
            {
                if (i == 0 || z[i] - z[i-1] > tol)
                {
                    reps.append(z[i]);
                }
            }
            z.transfer(reps);
        };

        List<scalar> zs(zc);
        cluster(zs);
        DynamicList<scalar> all(zs);
        allGatherAppend(all);
        zs.transfer(all);
        cluster(zs);
        layerZ_ = zs;

        forAll(zc, celli)
        {
            const scalar* it = std::upper_bound
            (
                layerZ_.cdata(),
                layerZ_.cdata() + layerZ_.size(),
                zc[celli] + 0.5*tol
            );
            cellLayer_[celli] = max(label(0), label(it - layerZ_.cdata()) - 1);
        }
    }

    const label nCellsTotal = returnReduce(mesh_.nCells(), sumOp<label>());
    if (nLayersBins_ == 0 && layerZ_.size() > 1 && nCellsTotal < 20*layerZ_.size())
    {
        WarningInFunction
            << "drumObservables " << name() << ": " << layerZ_.size()
            << " distinct cell-centre z for " << nCellsTotal << " cells: the "
            << "mesh is not made of cell layers along the axis; set nLayers "
            << "(a number of z bins)" << endl;
    }

    centreLayer_ = 0;
    wallLayer_ = 0;
    forAll(layerZ_, i)
    {
        if (mag(layerZ_[i]) < mag(layerZ_[centreLayer_]))
        {
            centreLayer_ = i;
        }
        if (layerZ_[i] > layerZ_[wallLayer_])
        {
            wallLayer_ = i;
        }
    }

    Log << type() << ' ' << name() << ": D = " << D_ << ", W = " << W_
        << ", " << layerZ_.size() << " layers (centre z = "
        << (layerZ_.size() ? layerZ_[centreLayer_] : 0) << ", wall z = "
        << (layerZ_.size() ? layerZ_[wallLayer_] : 0) << ")" << endl;
}


Foam::scalar Foam::functionObjects::drumObservables::readDp() const
{
    IOobject io
    (
        "transportProperties",
        time_.constant(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return -1;
    }
    const IOdictionary tp(io);
    wordList phases;
    if (!tp.readIfPresent("phases", phases) || phases.empty())
    {
        return -1;
    }
    if (!tp.isDict(phases[0]))
    {
        return -1;
    }
    const dictionary& ph = tp.subDict(phases[0]);
    for (const entry& e : ph)
    {
        if (e.isDict() && e.dict().found("d", keyType::LITERAL))
        {
            return e.dict().get<scalar>("d", keyType::LITERAL);
        }
    }
    return -1;
}


Foam::scalar Foam::functionObjects::drumObservables::readBeta
(
    const volVectorField& U
)
{
    scalar sum = 0;
    scalar area = 0;
    forAll(U.boundaryField(), patchi)
    {
        const fvPatchVectorField& pf = U.boundaryField()[patchi];
        // Not coulombFriction (a partialSlip whose valueFraction is its
        // stick-slip state, not a slip coefficient)
        if
        (
            isA<partialSlipFvPatchVectorField>(pf)
         && pf.type() != "coulombFriction"
        )
        {
            const partialSlipFvPatchVectorField& ps =
                refCast<const partialSlipFvPatchVectorField>(pf);
            const scalarField& magSf = pf.patch().magSf();
            sum += Foam::sum(ps.valueFraction()*magSf);
            area += Foam::sum(magSf);
        }
    }
    reduce(sum, sumOp<scalar>());
    reduce(area, sumOp<scalar>());
    return (area > 0) ? sum/area : -1;
}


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


void Foam::functionObjects::drumObservables::calcLayers(const scalar t)
{
    const point& o = frame_->origin();
    const vector& a = frame_->axis();
    const label nL = layerZ_.size();
    const scalar sgn = (frame_->Omega(t) < 0) ? -1 : 1;
    const tensor RT = frame_->R(frame_->theta(t)).T();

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

    // Fit the central part of the chord
    forAll(results_, l)
    {
        layerResult& res = results_[l];
        const DynamicList<scalar>& s = sL[l];
        const DynamicList<scalar>& y = yL[l];
        if (s.size() < 2)
        {
            continue;
        }
        res.uzMean = uzSum[l]/s.size();
        const scalar sMin = min(s);
        const scalar sMax = max(s);
        const scalar sc = 0.5*(sMin + sMax);
        const scalar half = 0.5*fitFraction_*(sMax - sMin);

        // Least-squares line of the central points (without the rejected
        // ones); false if degenerate
        // The free surface bounds the bed from above: a crossing with
        // another one above it (within dOut along the chord, more than dOut
        // higher) belongs to air under the surface (air dragged along a
        // moving wall in the laboratory frame, bubbles), not to the surface
        const scalar dOut = (outlierDistance_ > 0) ? outlierDistance_ : 0.05*D_;
        boolList use(s.size(), false);
        forAll(s, i)
        {
            use[i] = (mag(s[i] - sc) <= half);
            for (label j = 0; use[i] && j < s.size(); ++j)
            {
                if (mag(s[j] - s[i]) < dOut && y[j] > y[i] + dOut)
                {
                    use[i] = false;
                }
            }
        }
        scalar b = 0, c = 0;
        auto fit = [&]()
        {
            scalar n = 0, Ss = 0, Sy = 0, Sss = 0, Ssy = 0;
            forAll(s, i)
            {
                if (use[i])
                {
                    n += 1;
                    Ss += s[i];
                    Sy += y[i];
                    Sss += sqr(s[i]);
                    Ssy += s[i]*y[i];
                }
            }
            const scalar den = n*Sss - sqr(Ss);
            if (n < 2 || den <= SMALL*max(n*Sss, VSMALL))
            {
                return false;
            }
            b = (n*Ssy - Ss*Sy)/den;
            c = (Sy - b*Ss)/n;
            return true;
        };
        if (!fit())
        {
            continue;
        }

        // Reject points farther than outlierDistance from the line (drops,
        // bubbles) and fit again, until none is rejected (at most 5 times)
        bool fitted = true;
        for (label pass = 0; pass < 5 && fitted; ++pass)
        {
            label nRejected = 0;
            const scalar N = ::sqrt(1 + sqr(b));
            forAll(s, i)
            {
                if (use[i] && mag(y[i] - c - b*s[i])/N > dOut)
                {
                    use[i] = false;
                    ++nRejected;
                }
            }
            if (!nRejected)
            {
                break;
            }
            fitted = fit();
        }
        if (!fitted)
        {
            continue;
        }
        res.valid = true;
        res.b = b;
        res.c = c;
        res.theta = sgn*::atan(res.b)*180/constant::mathematical::pi;
        const scalar N = ::sqrt(1 + sqr(res.b));
        res.n = (up_ - res.b*eh_)/N;
        res.t = (eh_ + res.b*up_)/N;
        res.Ps = o + (res.c/N)*res.n + layerZ_[l]*a;
    }

    // Sample along the normal lines
    autoPtr<volVectorField> UHold;
    autoPtr<volScalarField> alphaHold, IHold;
    const volVectorField& U = *lookupOrRead(mesh_, UName_, UHold);
    const volScalarField& alpha = *lookupOrRead(mesh_, alphaName_, alphaHold);
    const volScalarField* IPtr = lookupOrRead(mesh_, IName_, IHold);

    const lineInterpolator<vector> interpU(interpolationScheme_, U);
    const lineInterpolator<scalar> interpAlpha(interpolationScheme_, alpha);
    autoPtr<lineInterpolator<scalar>> interpI;
    if (IPtr)
    {
        interpI.reset
        (
            new lineInterpolator<scalar>(interpolationScheme_, *IPtr)
        );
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
            const vector u = interpU(pFrame, celli);
            uS[k] = frame_->labVelocity(pFrame, u, t);
            aS[k] = interpAlpha(pFrame, celli);
            if (interpI.valid())
            {
                iS[k] = interpI()(pFrame, celli);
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


void Foam::functionObjects::drumObservables::readOldHistory()
{
    const scalar t0 = time_.startTime().value();
    const fileName dir(baseFileDir()/prefix_);
    if (!Pstream::master() || !isDir(dir))
    {
        return;
    }

    // Start-time directories before this run's start, in time order
    DynamicList<scalar> starts;
    for (const fileName& d : readDir(dir, fileName::DIRECTORY))
    {
        scalar ts;
        if (readScalar(d, ts) && ts < t0)
        {
            starts.append(ts);
        }
    }
    std::sort(starts.begin(), starts.end());

    DynamicList<scalar> times;
    DynamicList<historyRow> rows;
    for (const scalar ts : starts)
    {
        // The directory of this start time (its name as written)
        fileName sub;
        for (const fileName& d : readDir(dir, fileName::DIRECTORY))
        {
            scalar v;
            if (readScalar(d, v) && v == ts)
            {
                sub = dir/d;
            }
        }
        fileNameList files(readDir(sub, fileName::FILE));
        Foam::sort(files);
        for (const fileName& f : files)
        {
            if (!f.startsWith("drumObservables") || f.ext() != "dat")
            {
                continue;
            }
            IFstream is(sub/f);
            string line;
            while (is.good() && is.getLine(line).good())
            {
                if (line.empty() || line[0] == '#')
                {
                    continue;
                }
                // The time and the columns; files of earlier versions have
                // the first six columns only (the others are then nan)
                const char* p = line.c_str();
                char* end = nullptr;
                FixedList<scalar, nColumns + 1> v(NaN);
                label nRead = 0;
                for (label j = 0; j <= nColumns; ++j)
                {
                    const scalar vj = std::strtod(p, &end);
                    if (end == p)
                    {
                        break;
                    }
                    v[j] = vj;
                    nRead = j + 1;
                    p = end;
                }
                if (nRead < 7 || v[0] >= t0)
                {
                    continue;
                }
                // A later file replaces the rows from its own start on
                while (times.size() && times.last() >= v[0])
                {
                    times.remove();
                    rows.remove();
                }
                historyRow r;
                for (label j = 0; j < nColumns; ++j)
                {
                    r[j] = v[j + 1];
                }
                times.append(v[0]);
                rows.append(r);
            }
        }
    }

    if (times.size())
    {
        Log << type() << ' ' << name() << ": " << times.size()
            << " history rows of earlier runs (t = " << times.first()
            << " .. " << times.last() << ") join the averages" << endl;
    }
    times_.transfer(times);
    history_.transfer(rows);
}


void Foam::functionObjects::drumObservables::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Drum observables (lab frame)");
    writeHeaderValue(os, "D [m]", D_);
    writeHeaderValue(os, "W [m]", W_);
    writeHeaderValue(os, "centre layer z [m]", layerZ_[centreLayer_]);
    writeHeaderValue(os, "wall layer z [m]", layerZ_[wallLayer_]);
    writeHeaderValue(os, "theta [deg], h [m], u [m/s]", word("nan: none"));
    writeHeaderValue
    (
        os,
        "u_mid, u_abs, u_axial",
        word("surface_velocity:_tangential_down_the_slope,_|u|,_axial")
    );
    writeCommented(os, "Time");
    for (label j = 0; j < nColumns; ++j)
    {
        writeTabbed(os, columnNames[j]);
    }
    os  << endl;
    writtenHeader_ = true;
}


void Foam::functionObjects::drumObservables::writeProfiles()
{
    if (!Pstream::master())
    {
        return;
    }
    const point& o = frame_->origin();
    const vector& a = frame_->axis();
    const fileName dir(baseTimeDir());
    mkDir(dir);

    // All surface points
    {
        OFstream os(dir/"surface.xy");
        os.precision(writePrecision_);
        os  << "# Free surface alpha = " << isoValue_ << " (lab frame)" << nl
            << "# layer x y z u_x u_y u_z" << nl;
        forAll(surfPoint_, i)
        {
            const point& p = surfPoint_[i];
            const vector& u = surfU_[i];
            os  << surfLayer_[i] << ' ' << p.x() << ' ' << p.y() << ' '
                << p.z() << ' ' << u.x() << ' ' << u.y() << ' ' << u.z()
                << nl;
        }
    }

    const labelPair layers(centreLayer_, wallLayer_);
    const FixedList<word, 2> names({"centre", "wall"});
    for (label j = 0; j < 2; ++j)
    {
        const label l = layers[j];

        // Profile s y, sorted by s
        {
            DynamicList<scalar> s, y;
            forAll(surfPoint_, i)
            {
                if (surfLayer_[i] == l)
                {
                    s.append((surfPoint_[i] - o) & eh_);
                    y.append((surfPoint_[i] - o) & up_);
                }
            }
            labelList order;
            sortedOrder(s, order);
            OFstream os(dir/("surface_" + names[j] + ".xy"));
            os.precision(writePrecision_);
            os  << "# Free surface of the " << names[j] << " layer z = "
                << layerZ_[l] << ": s (horizontal) y (up), from the axis"
                << nl << "# s y" << nl;
            for (const label i : order)
            {
                os  << s[i] << ' ' << y[i] << nl;
            }
        }

        // Radial profile along the normal line
        {
            const layerResult& res = results_[l];
            OFstream os(dir/("profile_" + names[j] + ".xy"));
            os.precision(writePrecision_);
            os  << "# Profile along the normal through the axis, "
                << names[j] << " layer z = " << layerZ_[l] << nl
                << "# theta " ;
            writeValue(os, res.valid, res.theta);
            os  << " h ";
            writeValue(os, res.hValid, res.h);
            os  << " u_mid ";
            writeValue(os, res.uValid, res.uMid);
            os  << " u_abs ";
            writeValue(os, res.uValid, res.uAbs);
            os  << " u_axial ";
            writeValue(os, res.uValid, res.uAxial);
            os  << " d_surface ";
            writeValue(os, res.surfaceValid, res.dSurface);
            os  << nl << "# d x y z u_x u_y u_z u_t u_n mag(u) alpha";
            if (res.I.size())
            {
                os  << " I";
            }
            os  << nl;
            forAll(res.depth, k)
            {
                const point& p = res.pts[k];
                const vector& u = res.uLab[k];
                os  << res.depth[k] << ' ' << p.x() << ' ' << p.y() << ' '
                    << p.z() << ' ' << u.x() << ' ' << u.y() << ' '
                    << u.z() << ' ' << (u & res.t) << ' ' << (u & res.n)
                    << ' ' << mag(u) << ' ' << res.alpha[k];
                if (res.I.size())
                {
                    os  << ' ' << res.I[k];
                }
                os  << nl;
            }
        }
    }

    // Axial profiles
    {
        OFstream os(dir/"zProfile.dat");
        os.precision(writePrecision_);
        os  << "# Per cell layer along the axis (lab frame)" << nl
            << "# z theta[deg] h[m] u_mid[m/s] mean_surface_u_z[m/s]" << nl;
        forAll(results_, l)
        {
            const layerResult& res = results_[l];
            os  << layerZ_[l] << ' ';
            writeValue(os, res.valid, res.theta);
            os  << ' ';
            writeValue(os, res.hValid, res.h);
            os  << ' ';
            writeValue(os, res.uValid, res.uMid);
            os  << ' ';
            writeValue(os, res.valid, res.uzMean);
            os  << nl;
        }
    }
    (void)a;
}


void Foam::functionObjects::drumObservables::writeSummary(const bool final)
{
    if (!Pstream::master() || times_.empty())
    {
        return;
    }

    const scalar tEnd = times_.last();
    const scalar revEnd = frame_->revolutions(tEnd);
    const bool rotating = !frame_->isStatic();
    scalar tStart = times_.first();

    // The window: the samples of the last averageWindow revolutions (all
    // of them in a static frame)
    label nWindow = 0;
    forAll(times_, i)
    {
        const scalar ti = times_[i];
        if
        (
            !rotating
         || mag(revEnd - frame_->revolutions(ti)) <= averageWindow_*(1 + 1e-9)
        )
        {
            if (nWindow == 0)
            {
                tStart = ti;
            }
            ++nWindow;
        }
    }

    List<windowStatistics::result> stats(nColumns);
    {
        scalarList x(times_.size());
        for (label j = 0; j < nColumns; ++j)
        {
            forAll(times_, i)
            {
                x[i] = history_[i][j];
            }
            stats[j] = windowStatistics::compute(times_, x, tStart, nBatches_);
        }
    }

    // Steady: theta, h and u_mid at the centre and the wall (the measured
    // ones) are
    bool steady = true;
    label nMeasured = 0;
    for (label j = 0; j < 6; ++j)
    {
        if (stats[j].n > 0)
        {
            ++nMeasured;
            steady = steady && stats[j].steady;
        }
    }
    steady = steady && nMeasured > 0;

    const scalar Omega = frame_->Omega(tEnd);
    const scalar dp = (dpUser_ > 0) ? dpUser_ : dpCase_;
    const scalar beta = (betaUser_ >= 0) ? betaUser_ : betaCase_;
    const scalar Fr = sqr(Omega)*0.5*D_/mag(gLab_);

    const fileName dir(baseFileDir()/prefix_);
    mkDir(dir);
    OFstream os(dir/"summary");
    os.precision(max(label(10), writePrecision_));

    os  << "{" << nl
        << "  \"name\": \"" << name().c_str() << "\"," << nl
        << "  \"D\": "; writeJson(os, D_);
    os  << "," << nl << "  \"W\": "; writeJson(os, W_);
    os  << "," << nl << "  \"AR\": "; writeJson(os, W_/D_);
    os  << "," << nl << "  \"dp\": "; writeJson(os, dp > 0 ? dp : NaN);
    os  << "," << nl << "  \"D_dp\": "; writeJson(os, dp > 0 ? D_/dp : NaN);
    os  << "," << nl << "  \"Omega\": "; writeJson(os, Omega);
    os  << "," << nl << "  \"rpm\": ";
    writeJson(os, Omega*60/constant::mathematical::twoPi);
    os  << "," << nl << "  \"g\": "; writeJson(os, mag(gLab_));
    os  << "," << nl << "  \"Fr\": "; writeJson(os, Fr);
    os  << "," << nl << "  \"beta\": "; writeJson(os, beta >= 0 ? beta : NaN);
    os  << "," << nl << "  \"averageWindow\": "; writeJson(os, averageWindow_);
    os  << "," << nl << "  \"windowStart\": "; writeJson(os, tStart);
    os  << "," << nl << "  \"windowEnd\": "; writeJson(os, tEnd);
    os  << "," << nl << "  \"windowSamples\": " << nWindow;
    os  << "," << nl << "  \"revolutions\": "; writeJson(os, revEnd);
    os  << "," << nl << "  \"nBatches\": " << nBatches_;
    os  << "," << nl << "  \"steady\": " << (steady ? "true" : "false");
    for (label j = 0; j < nColumns; ++j)
    {
        const windowStatistics::result& r = stats[j];
        os  << "," << nl << "  \"" << columnNames[j] << "\": {\"mean\": ";
        writeJson(os, r.mean);
        os  << ", \"std\": ";
        writeJson(os, r.stdDev);
        os  << ", \"n\": " << r.n << ", \"stdErr\": ";
        writeJson(os, r.stdErr);
        os  << ", \"drift\": ";
        writeJson(os, r.drift);
        os  << ", \"driftStdErr\": ";
        writeJson(os, r.driftStdErr);
        os  << ", \"steady\": " << (r.steady ? "true" : "false") << "}";
    }
    os  << nl << "}" << nl;

    if (log && final)
    {
        Info<< type() << ' ' << name() << ": window t = " << tStart << " .. "
            << tEnd << " (" << nWindow << " samples, " << nBatches_
            << " batches): " << (steady ? "steady" : "NOT steady") << nl;
        for (label j = 0; j < 6; ++j)
        {
            const windowStatistics::result& r = stats[j];
            Info<< "    " << columnNames[j] << " = " << r.mean << " +- "
                << r.stdErr << " (std " << r.stdDev << ", drift " << r.drift
                << " +- " << r.driftStdErr << ")" << nl;
        }
        Info<< endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::drumObservables::drumObservables
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    alphaName_("alpha.grains"),
    UName_("U"),
    IName_("I"),
    isoValue_(0.5),
    alphaBed_(0.9),
    fitFraction_(0.6),
    nSamples_(200),
    interpolationScheme_("cellGradient"),
    averageWindow_(0.5),
    nLayersBins_(0),
    readHistory_(true),
    outlierDistance_(-1),
    DUser_(-1),
    WUser_(-1),
    dpUser_(-1),
    betaUser_(-1),
    betaCase_(-1),
    dpCase_(-1),
    frame_(new rotatingFrame(mesh_)),
    gLab_(Zero),
    up_(Zero),
    eh_(Zero),
    D_(0),
    W_(0),
    centreLayer_(0),
    wallLayer_(0),
    lastTime_(-GREAT),
    executed_(false)
{
    read(dict);
    readGravity();
    calcGeometry();
    dpCase_ = readDp();
    if (readHistory_)
    {
        readOldHistory();
    }
    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::drumObservables::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    alphaName_ = dict.lookupOrDefault<word>("alpha", "alpha.grains");
    UName_ = dict.lookupOrDefault<word>("U", "U");
    IName_ = dict.lookupOrDefault<word>("inertialNumber", "I");

    isoValue_ = readRanged
    (
        dict, "isoValue", 0.5, 0, true, 1, true,
        "alpha of the free surface"
    );
    alphaBed_ = readRanged
    (
        dict, "alphaBed", 0.9, isoValue_, true, 1, false,
        "alpha of the top of the bed (surface velocity), isoValue < . <= 1"
    );
    fitFraction_ = readRanged
    (
        dict, "fitFraction", 0.6, 0, true, 1, false,
        "central fraction of the surface chord used in the line fit"
    );
    nSamples_ = readLabelRanged
    (
        dict, "nSamples", 200, 10, 100000,
        "number of samples along the normal line"
    );
    averageWindow_ = readRanged
    (
        dict, "averageWindow", 0.5, 0, true, 1000, false,
        "averaging window at the end of the run, in revolutions"
    );
    nBatches_ = readLabelRanged
    (
        dict, "nBatches", 8, windowStatistics::minBatches, 1000,
        "batches of the standard error of the window means"
    );
    nLayersBins_ = readLabelRanged
    (
        dict, "nLayers", 0, 0, 10000,
        "0: layers of cells along the axis, > 0: number of z bins"
    );

    readHistory_ = true;
    if (dict.found("readHistory", keyType::LITERAL))
    {
        ITstream& is = dict.lookup("readHistory", keyType::LITERAL);
        const token tok(is);
        bool ok = false;
        if (tok.isWord())
        {
            const Switch sw(tok.wordToken(), true);
            ok = sw.valid();
            readHistory_ = sw;
        }
        else if (tok.isLabel() && (tok.labelToken() == 0 || tok.labelToken() == 1))
        {
            ok = true;
            readHistory_ = tok.labelToken();
        }
        if (!ok)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'readHistory' " << tok << " in dictionary "
                << dict.name() << " is not a switch: allowed yes/no, "
                << "true/false, on/off" << Foam::nl << exit(FatalIOError);
        }
    }

    interpolationScheme_ =
        dict.lookupOrDefault<word>("interpolationScheme", "cellGradient");
    if
    (
        interpolationScheme_ != "cellGradient"
     && (
            !interpolation<vector>::dictionaryConstructorTablePtr_
         || !interpolation<vector>::dictionaryConstructorTablePtr_->found
            (
                interpolationScheme_
            )
        )
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'interpolationScheme' " << interpolationScheme_
            << " in dictionary " << dict.name() << " is not an "
            << "interpolation scheme; allowed: cellGradient or one of "
            << interpolation<vector>::dictionaryConstructorTablePtr_->sortedToc()
            << Foam::nl << exit(FatalIOError);
    }

    outlierDistance_ = readOptionalPositive
    (
        dict, "outlierDistance",
        "distance from the fitted line beyond which surface points are "
        "rejected [m]"
    );
    DUser_ = readOptionalPositive(dict, "D", "drum diameter [m]");
    WUser_ = readOptionalPositive(dict, "W", "drum width [m]");
    dpUser_ = readOptionalPositive(dict, "dp", "particle diameter [m]");
    betaUser_ = -1;
    if (dict.found("beta", keyType::LITERAL))
    {
        betaUser_ = readRanged
        (
            dict, "beta", 0, 0, false, 1, false, "wall slip coefficient"
        );
    }

    return true;
}


bool Foam::functionObjects::drumObservables::execute()
{
    const scalar t = time_.value();
    if (!calcSurface(t))
    {
        return true;
    }
    calcLayers(t);
    lastTime_ = t;
    executed_ = true;

    const layerResult& rc = results_[centreLayer_];
    const layerResult& rw = results_[wallLayer_];
    historyRow v;
    v[0] = rc.valid ? rc.theta : NaN;
    v[1] = rw.valid ? rw.theta : NaN;
    v[2] = rc.hValid ? rc.h : NaN;
    v[3] = rw.hValid ? rw.h : NaN;
    v[4] = rc.uValid ? rc.uMid : NaN;
    v[5] = rw.uValid ? rw.uMid : NaN;
    v[6] = rc.uValid ? rc.uAbs : NaN;
    v[7] = rw.uValid ? rw.uAbs : NaN;
    v[8] = rc.uValid ? rc.uAxial : NaN;
    v[9] = rw.uValid ? rw.uAxial : NaN;

    // Replace a sample of the same time (postProcess, repeated calls)
    if (times_.size() && times_.last() == t)
    {
        history_.last() = v;
    }
    else
    {
        times_.append(t);
        history_.append(v);

        if (Pstream::master() && writeToFile())
        {
            // The time at the file's precision (timeName() rounds to the
            // time precision: small steps would repeat a time)
            OFstream& os = file();
            os  << setw(charWidth())
                << (useUserTime_ ? time_.timeOutputValue() : t);
            for (label j = 0; j < nColumns; ++j)
            {
                os  << tab;
                writeValue(os, true, v[j]);
            }
            os  << endl;
        }
    }

    Log << type() << ' ' << name() << " (lab frame): theta centre/wall = "
        << v[0] << '/' << v[1] << " deg, h = " << v[2] << '/' << v[3]
        << " m, u_mid = " << v[4] << '/' << v[5] << " m/s" << endl;

    return true;
}


bool Foam::functionObjects::drumObservables::write()
{
    if (!executed_ || lastTime_ != time_.value())
    {
        if (!calcSurface(time_.value()))
        {
            return true;
        }
        calcLayers(time_.value());
        lastTime_ = time_.value();
        executed_ = true;
    }
    writeProfiles();
    writeSummary(false);
    return true;
}


bool Foam::functionObjects::drumObservables::end()
{
    writeSummary(true);
    return true;
}


// ************************************************************************* //
