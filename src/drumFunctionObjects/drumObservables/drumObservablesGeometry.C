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
    Geometry and case parameters of class
    Foam::functionObjects::drumObservables: the lab gravity and basis
    (readGravity), the diameter D, the width W and the cell layers along the
    axis with the centre and wall layers (calcGeometry), the particle
    diameter of transportProperties (readDp) and the slip coefficient of the
    partialSlip patches of U (readBeta).

\*---------------------------------------------------------------------------*/

#include "drumObservables.H"
#include "drumObservablesTools.H"
#include "uniformDimensionedFields.H"
#include "partialSlipFvPatchFields.H"
#include <algorithm>

using namespace Foam::functionObjects::drumObservablesTools;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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


// ************************************************************************* //
