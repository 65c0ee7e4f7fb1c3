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

// * * * * * * * * * * * * * * * Private Classes  * * * * * * * * * * * * * //

Foam::coulombFrictionFvPatchVectorField::frictionEntry::frictionEntry
(
    const dictionary& dict
)
{
    using namespace granularInput;

    asAngle =
        !eitherKeyword
        (
            dict, "mu_w", "wallFrictionAngle",
            "mu_w (wall friction coefficient, a number >= 0) or"
            " wallFrictionAngle (degrees, 0 <= angle < 90)"
        );

    if (asAngle)
    {
        angle = getScalarInRange
        (
            dict, "wallFrictionAngle", dimless, interval::geLt(0, 90),
            "the coulombFriction wall friction angle [deg], mu_w ="
            " tan(angle)"
        );
        muW = ::tan(angle*constant::mathematical::pi/180);
    }
    else
    {
        muW = getScalarInRange
        (
            dict, "mu_w", dimless, interval::ge(0),
            "the coulombFriction wall friction coefficient, mu_w >= 0"
        );
    }

    pName = getWordOrDefault(dict, "p", "p", "the pressure field's name");
    rhoName = getWordOrDefault(dict, "rho", "rho", "the density field's name");
    nuName = getWordOrDefault
    (
        dict, "nu", "nu", "the kinematic viscosity field's name"
    );
}


void Foam::coulombFrictionFvPatchVectorField::frictionEntry::write
(
    Ostream& os
) const
{
    if (asAngle)
    {
        os.writeEntry("wallFrictionAngle", angle);
    }
    else
    {
        os.writeEntry("mu_w", muW);
    }
    os.writeEntryIfDifferent<word>("p", "p", pName);
    os.writeEntryIfDifferent<word>("rho", "rho", rhoName);
    os.writeEntryIfDifferent<word>("nu", "nu", nuName);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    granularWallFvPatchVectorField(p, iF),
    friction_(),
    slipDeficit_(p.size(), Zero)
{
    valueFraction() = 1;
}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    granularWallFvPatchVectorField(p, iF, dict),
    friction_(dict),
    slipDeficit_(p.size(), Zero)
{
    // The state (stick or slide) is decided again from the cells at the
    // first evaluation in a time step; until then the written wall value
    // stands (a restart continues the run), or, without one, the wall
    // sticks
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
    granularWallFvPatchVectorField(ptf, p, iF, mapper),
    friction_(ptf.friction_),
    slipDeficit_(ptf.slipDeficit_, mapper)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf
)
:
    granularWallFvPatchVectorField(ptf),
    friction_(ptf.friction_),
    slipDeficit_(ptf.slipDeficit_)
{}


Foam::coulombFrictionFvPatchVectorField::coulombFrictionFvPatchVectorField
(
    const coulombFrictionFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    granularWallFvPatchVectorField(ptf, iF),
    friction_(ptf.friction_),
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
        !db.foundObject<volScalarField>(friction_.pName)
     || !db.foundObject<volScalarField>(friction_.nuName)
    )
    {
        // Before the solver has created p and the viscosity (U is read
        // first, at the start time): stick. Later they must exist
        if (db.time().timeIndex() != db.time().startTimeIndex())
        {
            FatalErrorInFunction
                << "coulombFriction on patch " << patch().name()
                << " of field " << internalField().name() << " needs the "
                << "pressure field '" << friction_.pName << "' and the kinematic "
                << "viscosity field '" << friction_.nuName << "' (entries p and nu;"
                << " interFoam-family solvers register p and nu), found "
                << (db.foundObject<volScalarField>(friction_.pName) ? "" : "no ")
                << friction_.pName << " and "
                << (db.foundObject<volScalarField>(friction_.nuName) ? "" : "no ")
                << friction_.nuName << exit(FatalError);
        }
        f = 1;
        partialSlipFvPatchVectorField::updateCoeffs();
        return;
    }

    const fvPatchScalarField& pw =
        patch().lookupPatchField<volScalarField, scalar>(friction_.pName);
    scalarField muf
    (
        patch().lookupPatchField<volScalarField, scalar>(friction_.nuName)
    );
    if (db.foundObject<volScalarField>(friction_.rhoName))
    {
        muf *= patch().lookupPatchField<volScalarField, scalar>(friction_.rhoName);
    }

    const scalarField& dC = patch().deltaCoeffs();
    const vectorField nf(patch().nf());
    const vectorField Uc(patchInternalField());

    forAll(f, facei)
    {
        const vector ut = Uc[facei] - nf[facei]*(nf[facei] & Uc[facei]);
        const scalar magUt = mag(ut);
        const scalar tauMax = friction_.muW*pw[facei];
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
