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

#include "coulombFrictionFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "mathematicalConstants.H"
#include "granularInput.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::coulombFrictionFvPatchVectorField::readFriction
(
    const dictionary& dict
)
{
    using namespace granularInput;

    asAngle_ =
        !eitherKeyword
        (
            dict, "mu_w", "wallFrictionAngle",
            "mu_w (wall friction coefficient, a number >= 0) or"
            " wallFrictionAngle (degrees, 0 <= angle < 90)"
        );

    if (asAngle_)
    {
        angle_ = getScalarInRange
        (
            dict, "wallFrictionAngle", dimless, interval::geLt(0, 90),
            "the coulombFriction wall friction angle [deg], mu_w ="
            " tan(angle)"
        );
        muW_ = ::tan(angle_*constant::mathematical::pi/180);
    }
    else
    {
        muW_ = getScalarInRange
        (
            dict, "mu_w", dimless, interval::ge(0),
            "the coulombFriction wall friction coefficient, mu_w >= 0"
        );
        angle_ = 0;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    muW_(0),
    asAngle_(false),
    angle_(0),
    pName_("p"),
    rhoName_("rho"),
    nuName_("nu"),
    slipDeficit_(p.size(), Zero)
{
    refValue() = Zero;
    valueFraction() = 1;
}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    muW_(0),
    asAngle_(false),
    angle_(0),
    pName_(dict.lookupOrDefault<word>("p", "p")),
    rhoName_(dict.lookupOrDefault<word>("rho", "rho")),
    nuName_(dict.lookupOrDefault<word>("nu", "nu")),
    slipDeficit_(p.size(), Zero)
{
    patchType() = dict.lookupOrDefault<word>("patchType", word::null);

    readFriction(dict);

    // The wall is at rest: refValue is zero. The state (stick or slide) is
    // decided again from the cells at the first evaluation in a time step;
    // until then the written wall value stands (a restart continues the
    // run), or, without one, the wall sticks
    refValue() = Zero;
    valueFraction() = 1;
    if (dict.found("value"))
    {
        // The state of the written time, from the wall value: zero is a
        // sticking face, anything else slides (or slips freely) with the
        // deficit from the cell's tangential velocity
        const vectorField Uw("value", dict, p.size());
        const vectorField nf(patch().nf());
        const vectorField Uc(patchInternalField());
        forAll(Uw, facei)
        {
            if (mag(Uw[facei]) > 0)
            {
                valueFraction()[facei] = 0;
                slipDeficit_[facei] =
                    Uw[facei] - (Uc[facei] - nf[facei]*(nf[facei] & Uc[facei]));
            }
        }
        vectorField::operator=(Uw);
    }
    else
    {
        partialSlipFvPatchVectorField::evaluate();
    }
}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    muW_(ptf.muW_),
    asAngle_(ptf.asAngle_),
    angle_(ptf.angle_),
    pName_(ptf.pName_),
    rhoName_(ptf.rhoName_),
    nuName_(ptf.nuName_),
    slipDeficit_(ptf.slipDeficit_, mapper)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    muW_(ptf.muW_),
    asAngle_(ptf.asAngle_),
    angle_(ptf.angle_),
    pName_(ptf.pName_),
    rhoName_(ptf.rhoName_),
    nuName_(ptf.nuName_),
    slipDeficit_(ptf.slipDeficit_)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    muW_(ptf.muW_),
    asAngle_(ptf.asAngle_),
    angle_(ptf.angle_),
    pName_(ptf.pName_),
    rhoName_(ptf.rhoName_),
    nuName_(ptf.nuName_),
    slipDeficit_(ptf.slipDeficit_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coulombFrictionFvPatchVectorField::autoMap
(
    const fvPatchFieldMapper& m
)
{
    partialSlipFvPatchVectorField::autoMap(m);
    slipDeficit_.autoMap(m);
}


void Foam::coulombFrictionFvPatchVectorField::rmap
(
    const fvPatchVectorField& ptf,
    const labelList& addr
)
{
    partialSlipFvPatchVectorField::rmap(ptf, addr);
    slipDeficit_.rmap
    (
        refCast<const coulombFrictionFvPatchVectorField>(ptf).slipDeficit_,
        addr
    );
}


void Foam::coulombFrictionFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    scalarField& f = valueFraction();
    slipDeficit_.setSize(patch().size());
    slipDeficit_ = Zero;

    const objectRegistry& db = this->db();
    if
    (
        !db.foundObject<volScalarField>(pName_)
     || !db.foundObject<volScalarField>(nuName_)
    )
    {
        // Before the solver has created p and the viscosity (U is read
        // first, at the start time): stick. Later they must exist
        if (db.time().timeIndex() != db.time().startTimeIndex())
        {
            FatalErrorInFunction
                << "coulombFriction on patch " << patch().name()
                << " of field " << internalField().name() << " needs the "
                << "pressure field '" << pName_ << "' and the kinematic "
                << "viscosity field '" << nuName_ << "' (entries p and nu;"
                << " interFoam-family solvers register p and nu), found "
                << (db.foundObject<volScalarField>(pName_) ? "" : "no ")
                << pName_ << " and "
                << (db.foundObject<volScalarField>(nuName_) ? "" : "no ")
                << nuName_ << exit(FatalError);
        }
        f = 1;
        partialSlipFvPatchVectorField::updateCoeffs();
        return;
    }

    const fvPatchScalarField& pw =
        patch().lookupPatchField<volScalarField, scalar>(pName_);
    scalarField muf
    (
        patch().lookupPatchField<volScalarField, scalar>(nuName_)
    );
    if (db.foundObject<volScalarField>(rhoName_))
    {
        muf *= patch().lookupPatchField<volScalarField, scalar>(rhoName_);
    }

    const scalarField& dC = patch().deltaCoeffs();
    const vectorField nf(patch().nf());
    const vectorField Uc(patchInternalField());

    forAll(f, facei)
    {
        const vector ut = Uc[facei] - nf[facei]*(nf[facei] & Uc[facei]);
        const scalar magUt = mag(ut);
        const scalar tauMax = muW_*pw[facei];
        const scalar tau0 = muf[facei]*dC[facei]*magUt;

        if (pw[facei] <= 0)
        {
            f[facei] = 0;
        }
        else if (tau0 <= tauMax)
        {
            f[facei] = 1;
        }
        else
        {
            f[facei] = 0;
            slipDeficit_[facei] = -(tauMax/(muf[facei]*dC[facei]))*ut/magUt;
        }
    }

    partialSlipFvPatchVectorField::updateCoeffs();
}


Foam::tmp<Foam::vectorField>
Foam::coulombFrictionFvPatchVectorField::snGrad() const
{
    return
        partialSlipFvPatchVectorField::snGrad()
      + slipDeficit_*patch().deltaCoeffs();
}


void Foam::coulombFrictionFvPatchVectorField::evaluate
(
    const Pstream::commsTypes commsType
)
{
    if (!updated())
    {
        updateCoeffs();
    }

    // The partialSlip value, plus the sliding faces' deficit (the
    // arithmetic operators of partialSlip are no-ops: the Field's)
    const vectorField deficit(slipDeficit_);
    partialSlipFvPatchVectorField::evaluate(commsType);
    vectorField::operator+=(deficit);
}


void Foam::coulombFrictionFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    if (asAngle_)
    {
        os.writeEntry("wallFrictionAngle", angle_);
    }
    else
    {
        os.writeEntry("mu_w", muW_);
    }
    os.writeEntryIfDifferent<word>("p", "p", pName_);
    os.writeEntryIfDifferent<word>("rho", "rho", rhoName_);
    os.writeEntryIfDifferent<word>("nu", "nu", nuName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        coulombFrictionFvPatchVectorField
    );
}

// ************************************************************************* //
