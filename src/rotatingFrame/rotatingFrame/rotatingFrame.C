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
#include "Constant.H"
#include "ZeroConstant.H"
#include "OneConstant.H"
#include "TableBase.H"
#include "mathematicalConstants.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(rotatingFrame, 0);
}

const Foam::word Foam::rotatingFrame::dictName("rotatingFrameProperties");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::rotatingFrame::readVector
(
    const dictionary& dict,
    const word& key,
    const char* meaning
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry '" << key << "' in " << dict.name() << ": "
            << meaning << ", a vector (x y z)" << nl
            << exit(FatalIOError);
    }

    return dict.get<vector>(key, keyType::LITERAL);
}


void Foam::rotatingFrame::read(const dictionary& dict)
{
    dictName_ = dict.name();

    origin_ = readVector
    (
        dict,
        "origin",
        "a point on the rotation axis [m], also the pressure reference"
    );

    axis_ = readVector
    (
        dict,
        "axis",
        "the direction of the rotation axis, any non-zero vector"
    );

    if (mag(axis_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'axis' in " << dict.name() << " is " << axis_
            << ": the axis must be a non-zero vector (|axis| > " << SMALL
            << "; it is normalised)" << nl
            << exit(FatalIOError);
    }
    axis_ /= mag(axis_);

    const bool hasOmega = dict.found("omega", keyType::LITERAL);
    const bool hasRpm = dict.found("rpm", keyType::LITERAL);

    if (hasOmega && hasRpm)
    {
        FatalIOErrorInFunction(dict)
            << "Both 'omega' and 'rpm' are given in " << dict.name()
            << ": give exactly one rotation rate, 'omega' (rad/s) or 'rpm'"
            << " (rev/min), a number or a Function1 of time (any real value;"
            << " 0 for a frame at rest)" << nl
            << exit(FatalIOError);
    }
    if (!hasOmega && !hasRpm)
    {
        FatalIOErrorInFunction(dict)
            << "Missing rotation rate in " << dict.name()
            << ": give exactly one of 'omega' (rad/s) or 'rpm' (rev/min),"
            << " a number or a Function1 of time (any real value; 0 for a"
            << " frame at rest)" << nl
            << exit(FatalIOError);
    }

    rateName_ = (hasOmega ? "omega" : "rpm");

    // A constant rate is a single number: the keyword sets the unit, so
    // anything after the number (e.g. 'omega 5 rpm;', 'rpm 5 rad/s;') is a
    // unit the reader would otherwise ignore silently
    {
        const entry* eptr = dict.findEntry(rateName_, keyType::LITERAL);
        if (eptr->isStream())
        {
            const ITstream& is = eptr->stream();
            if (is.size() > 1 && is[0].isNumber())
            {
                OStringStream extra;
                for (label i = 1; i < is.size(); ++i)
                {
                    extra<< (i > 1 ? " " : "") << is[i];
                }
                FatalIOErrorInFunction(dict)
                    << "Entry '" << rateName_ << "' in " << dict.name()
                    << " has '" << extra.str().c_str() << "' after the number "
                    << is[0].number() << ": the keyword gives the unit ('omega'"
                    << " rad/s, 'rpm' rev/min); give one number (any real"
                    << " value) or a Function1 of time" << nl
                    << exit(FatalIOError);
            }
        }
    }

    rateFactor_ =
        (hasOmega ? scalar(1) : constant::mathematical::twoPi/scalar(60));

    rate_ = Function1<scalar>::New(rateName_, dict);

    const Function1Types::TableBase<scalar>* tablePtr =
        dynamic_cast<const Function1Types::TableBase<scalar>*>(rate_.get());

    table_ = (tablePtr != nullptr);

    if (table_)
    {
        const scalarField x(tablePtr->x());
        tableStart_ = x.first();
        tableEnd_ = x.last();

        // Beyond its range the table is clamped (the angle integrates the
        // end values); a repeating table would need another integral
        const entry* eptr = dict.findEntry(rateName_, keyType::LITERAL);
        const dictionary& coeffs =
        (
            eptr->isDict()
          ? eptr->dict()
          : dict.optionalSubDict(rateName_ + "Coeffs")
        );
        const word bounding
        (
            coeffs.lookupOrDefault<word>("outOfBounds", "clamp")
        );
        if (bounding == "repeat")
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << rateName_ << "' in " << dict.name()
                << ": outOfBounds repeat is not supported for the rotation"
                << " rate; allowed: clamp (default), error, warn" << nl
                << exit(FatalIOError);
        }
    }
    else
    {
        // The angle is the exact integral of the rate: the Function1 must
        // have one (Function1's default integrate() is NotImplemented)
        const bool prevThrow = FatalError.throwExceptions();
        bool integrable = true;
        try
        {
            (void)rate_->integrate(0, 1);
        }
        catch (const Foam::error&)
        {
            integrable = false;
        }
        FatalError.throwExceptions(prevThrow);

        if (!integrable)
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << rateName_ << "' in " << dict.name()
                << ": Function1 type '" << rate_->type()
                << "' has no integral, which the rotation angle needs."
                << " Allowed: a number (constant), constant, zero, one,"
                << " polynomial, table, tableFile, csv" << nl
                << exit(FatalIOError);
        }
    }

    constantRate_ =
        isA<Function1Types::Constant<scalar>>(rate_())
     || isA<Function1Types::ZeroConstant<scalar>>(rate_())
     || isA<Function1Types::OneConstant<scalar>>(rate_());

    static_ = constantRate_ && rate_->value(0) == 0;
}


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


Foam::tmp<Foam::volScalarField> Foam::rotatingFrame::gh
(
    const fvMesh& mesh,
    const scalar t,
    const vector& gPotential
) const
{
    const dimensionedVector gp("g", dimAcceleration, gPotential);
    const dimensionedVector o("origin", dimLength, origin_);

    if (static_)
    {
        return tmp<volScalarField>::New("gh", gp & (mesh.C() - o));
    }

    const dimensionedVector w("omega", dimless/dimTime, omega(t));

    return tmp<volScalarField>::New
    (
        "gh",
        (gp & (mesh.C() - o)) + 0.5*magSqr(w ^ (mesh.C() - o))
    );
}


Foam::tmp<Foam::surfaceScalarField> Foam::rotatingFrame::ghf
(
    const fvMesh& mesh,
    const scalar t,
    const vector& gPotential
) const
{
    const dimensionedVector gp("g", dimAcceleration, gPotential);
    const dimensionedVector o("origin", dimLength, origin_);

    if (static_)
    {
        return tmp<surfaceScalarField>::New("ghf", gp & (mesh.Cf() - o));
    }

    const dimensionedVector w("omega", dimless/dimTime, omega(t));

    return tmp<surfaceScalarField>::New
    (
        "ghf",
        (gp & (mesh.Cf() - o)) + 0.5*magSqr(w ^ (mesh.Cf() - o))
    );
}


Foam::tmp<Foam::scalarField> Foam::rotatingFrame::potential
(
    const pointField& x,
    const scalar t,
    const vector& gPotential
) const
{
    const vectorField r(x - origin_);
    tmp<scalarField> tphi(new scalarField(gPotential & r));
    if (!static_)
    {
        tphi.ref() += 0.5*magSqr(omega(t) ^ r);
    }
    return tphi;
}


void Foam::rotatingFrame::calcGh
(
    const scalar t,
    const vector& gPotential,
    volScalarField& gh,
    surfaceScalarField& ghf
) const
{
    gh = this->gh(gh.mesh(), t, gPotential);
    ghf = this->ghf(ghf.mesh(), t, gPotential);
}


Foam::tmp<Foam::volScalarField> Foam::rotatingFrame::centrifugalPotential
(
    const fvMesh& mesh,
    const scalar t
) const
{
    const dimensionedVector w("omega", dimless/dimTime, omega(t));
    const dimensionedVector o("origin", dimLength, origin_);

    return tmp<volScalarField>::New
    (
        "centrifugalPotential",
        0.5*magSqr(w ^ (mesh.C() - o))
    );
}


Foam::tmp<Foam::volVectorField> Foam::rotatingFrame::CoriolisForce
(
    const volScalarField& rho,
    const volVectorField& U,
    const scalar t
) const
{
    const dimensionedVector w("omega", dimless/dimTime, omega(t));

    return tmp<volVectorField>::New("CoriolisForce", (-2*rho)*(w ^ U));
}


Foam::tmp<Foam::volVectorField> Foam::rotatingFrame::centrifugalForce
(
    const volScalarField& rho,
    const scalar t
) const
{
    const fvMesh& mesh = rho.mesh();
    const dimensionedVector w("omega", dimless/dimTime, omega(t));
    const dimensionedVector o("origin", dimLength, origin_);

    return tmp<volVectorField>::New
    (
        "centrifugalForce",
        -rho*(w ^ (w ^ (mesh.C() - o)))
    );
}


Foam::tmp<Foam::volVectorField> Foam::rotatingFrame::EulerForce
(
    const volScalarField& rho,
    const scalar t
) const
{
    const fvMesh& mesh = rho.mesh();
    const dimensionedVector dw
    (
        "dOmegadt",
        dimless/sqr(dimTime),
        dOmegadt(t)*axis_
    );
    const dimensionedVector o("origin", dimLength, origin_);

    return tmp<volVectorField>::New("EulerForce", -rho*(dw ^ (mesh.C() - o)));
}


Foam::tmp<Foam::volVectorField> Foam::rotatingFrame::fictitiousForce
(
    const volScalarField& rho,
    const volVectorField& U,
    const scalar t
) const
{
    if (constantRate_)
    {
        return CoriolisForce(rho, U, t);
    }

    const fvMesh& mesh = rho.mesh();
    const dimensionedVector w("omega", dimless/dimTime, omega(t));
    const dimensionedVector dw
    (
        "dOmegadt",
        dimless/sqr(dimTime),
        dOmegadt(t)*axis_
    );
    const dimensionedVector o("origin", dimLength, origin_);

    return tmp<volVectorField>::New
    (
        "fictitiousForce",
        -rho*((2*(w ^ U)) + (dw ^ (mesh.C() - o)))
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
