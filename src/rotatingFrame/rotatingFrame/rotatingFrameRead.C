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
#include "granularInput.H"
#include "fatalErrorTrap.H"
#include "Constant.H"
#include "ZeroConstant.H"
#include "OneConstant.H"
#include "TableBase.H"
#include "mathematicalConstants.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rotatingFrame::read(const dictionary& dict)
{
    dictName_ = dict.name();

    using namespace granularInput;

    origin_ = getVector
    (
        dict, "origin",
        "a point on the rotation axis [m], also the pressure reference"
    );

    axis_ = getVector
    (
        dict, "axis", "the direction of the rotation axis, any non-zero vector"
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

    const bool hasOmega = eitherKeyword
    (
        dict, "omega", "rpm",
        "the rotation rate 'omega' (rad/s) or 'rpm' (rev/min), a number or"
        " a Function1 of time (any real value; 0 for a frame at rest)"
    );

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
            getWordOrDefault
            (
                coeffs, "outOfBounds", "clamp",
                "the rate table's bounding: clamp (default), error or warn"
            )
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
        bool integrable = true;
        {
            const fatalErrorTrap trap;
            try
            {
                (void)rate_->integrate(0, 1);
            }
            catch (const Foam::error&)
            {
                integrable = false;
            }
        }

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


// ************************************************************************* //
