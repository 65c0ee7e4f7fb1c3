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

#include "rotatingFrame.H"
#include "IOdictionary.H"
#include "Time.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(rotatingFrame, 0);
}

const Foam::word Foam::rotatingFrame::dictName("rotatingFrameProperties");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::rotatingFrame::integrateRate
(
    scalar t1,
    scalar t2
) const
{
    if (!table_)
    {
        return rate_->integrate(t1, t2);
    }

    scalar sum = 0;

    if (t1 < tableStart_)
    {
        const scalar t = min(t2, tableStart_);
        sum += (t - t1)*rate_->value(tableStart_);
        t1 = t;
    }
    if (t2 > tableEnd_)
    {
        const scalar t = max(t1, tableEnd_);
        sum += (t2 - t)*rate_->value(tableEnd_);
        t2 = t;
    }
    if (t2 > t1)
    {
        sum += rate_->integrate(t1, t2);
    }

    return sum;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rotatingFrame::rotatingFrame(const dictionary& dict)
:
    dictName_(dict.name()),
    origin_(Zero),
    axis_(0, 0, 1),
    rateName_(),
    rateFactor_(1),
    rate_(),
    constantRate_(true),
    static_(true),
    table_(false),
    tableStart_(0),
    tableEnd_(0)
{
    read(dict);
}


Foam::rotatingFrame::rotatingFrame(const fvMesh& mesh)
:
    rotatingFrame
    (
        IOdictionary
        (
            IOobject
            (
                dictName,
                mesh.time().constant(),
                mesh,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::rotatingFrame::Omega(const scalar t) const
{
    if (static_)
    {
        return 0;
    }
    return rateFactor_*rate_->value(t);
}


Foam::vector Foam::rotatingFrame::omega(const scalar t) const
{
    return Omega(t)*axis_;
}


Foam::scalar Foam::rotatingFrame::dOmegadt(const scalar t) const
{
    if (constantRate_)
    {
        return 0;
    }

    const scalar h = 1e-6*max(mag(t), scalar(1));

    return (Omega(t + h) - Omega(t - h))/(2*h);
}


Foam::scalar Foam::rotatingFrame::theta(const scalar t) const
{
    if (static_)
    {
        return 0;
    }
    return
        rateFactor_
       *(t >= 0 ? integrateRate(0, t) : -integrateRate(t, 0));
}


Foam::scalar Foam::rotatingFrame::revolutions(const scalar t) const
{
    return theta(t)/constant::mathematical::twoPi;
}


Foam::tensor Foam::rotatingFrame::R(const scalar phi) const
{
    const scalar c = cos(phi);
    const scalar s = sin(phi);
    const vector& a = axis_;

    // Cross-product matrix: [a]x & v = a ^ v
    const tensor ax
    (
        0,      -a.z(),  a.y(),
        a.z(),   0,     -a.x(),
       -a.y(),   a.x(),  0
    );

    return c*tensor::I + s*ax + (1 - c)*(a*a);
}


Foam::vector Foam::rotatingFrame::g(const scalar t, const vector& gLab) const
{
    if (static_)
    {
        return gLab;
    }
    return R(-theta(t)) & gLab;
}


Foam::point Foam::rotatingFrame::labPosition
(
    const point& x,
    const scalar t
) const
{
    return origin_ + (R(theta(t)) & (x - origin_));
}


Foam::vector Foam::rotatingFrame::labVelocity
(
    const point& x,
    const vector& U,
    const scalar t
) const
{
    return R(theta(t)) & (U + (omega(t) ^ (x - origin_)));
}


Foam::tmp<Foam::volVectorField> Foam::rotatingFrame::labVelocity
(
    const volVectorField& U,
    const scalar t
) const
{
    const fvMesh& mesh = U.mesh();

    const dimensionedTensor Rt("R", dimless, R(theta(t)));
    const dimensionedVector w("omega", dimless/dimTime, omega(t));
    const dimensionedVector o("origin", dimLength, origin_);

    return tmp<volVectorField>::New
    (
        IOobject
        (
            "U_lab",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        Rt & (U + (w ^ (mesh.C() - o)))
    );
}


void Foam::rotatingFrame::writeInfo(Ostream& os) const
{
    os  << "Rotating frame (" << dictName_ << "):" << nl
        << "    origin " << origin_ << ", axis " << axis_ << nl
        << "    rate   '" << rateName_ << "' (" << rate_->type() << ")";
    if (static_)
    {
        os  << ": zero, the frame is at rest (no fictitious forces)";
    }
    else if (constantRate_)
    {
        os  << ": constant, Omega = " << Omega(0) << " rad/s";
    }
    else
    {
        os  << ": varies in time (Coriolis, centrifugal and Euler forces)";
    }
    os  << endl;
}


void Foam::rotatingFrame::report
(
    Ostream& os,
    const scalar t,
    const vector& gLab
) const
{
    os  << "Rotating frame: Omega = " << Omega(t) << " rad/s, angle = "
        << theta(t) << " rad (" << revolutions(t) << " rev), g = "
        << g(t, gLab) << endl;
}


// ************************************************************************* //
