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

    The normal follows OpenFOAM v1912's interfaceProperties::calculateK
    (Copyright (C) 2011-2017 OpenFOAM Foundation), without the curvature.

\*---------------------------------------------------------------------------*/

#include "leanInterfaceProperties.H"
#include "alphaContactAngleTwoPhaseFvPatchScalarField.H"
#include "surfaceInterpolate.H"
#include "fvcGrad.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::leanInterfaceProperties::needSurfaceTension
(
    const volScalarField& alpha1,
    const dictionary& dict
)
{
    // Contact angles are a surface-tension effect: OpenFOAM's class
    // handles them
    for (const fvPatchScalarField& pf : alpha1.boundaryField())
    {
        if (isA<alphaContactAngleTwoPhaseFvPatchScalarField>(pf))
        {
            return true;
        }
    }

    // A surface tension model (temperature dependent, ...)
    if (dict.isDict("sigma"))
    {
        return true;
    }

    if (!dict.found("sigma"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'sigma' in " << dict.name()
            << ": the surface tension [N/m], a number >= 0 (0: none, the"
            << " granular cases) or a surfaceTensionModel dictionary" << nl
            << exit(FatalIOError);
    }

    const dimensionedScalar sigma("sigma", dimMass/sqr(dimTime), dict);

    if (sigma.value() < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'sigma' in " << dict.name() << " is "
            << sigma.value() << ": allowed range >= 0 N/m" << nl
            << exit(FatalIOError);
    }

    return sigma.value() != 0;
}


void Foam::leanInterfaceProperties::readCAlpha()
{
    const dictionary& alphaControls =
        alpha1_.mesh().solverDict(alpha1_.name());

    if (!alphaControls.found("cAlpha"))
    {
        FatalIOErrorInFunction(alphaControls)
            << "Missing entry 'cAlpha' in the solver controls of "
            << alpha1_.name() << " (" << alphaControls.name()
            << "): the interface compression coefficient, a number >= 0"
            << " (typically 1)" << nl
            << exit(FatalIOError);
    }

    cAlpha_ = alphaControls.get<scalar>("cAlpha");

    if (cAlpha_ < 0)
    {
        FatalIOErrorInFunction(alphaControls)
            << "Entry 'cAlpha' of " << alpha1_.name() << " in "
            << alphaControls.name() << " is " << cAlpha_
            << ": allowed range >= 0" << nl
            << exit(FatalIOError);
    }
}


void Foam::leanInterfaceProperties::calcNHatf() const
{
    const fvMesh& mesh = alpha1_.mesh();

    // Cell gradient of alpha, interpolated to the faces
    const volVectorField gradAlpha(fvc::grad(alpha1_, "nHat"));
    const surfaceVectorField gradAlphaf(fvc::interpolate(gradAlpha));

    // Face unit interface normal flux
    nHatf_ = (gradAlphaf/(mag(gradAlphaf) + deltaN_)) & mesh.Sf();

    nHatfStale_ = false;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::leanInterfaceProperties::leanInterfaceProperties
(
    const volScalarField& alpha1,
    const volVectorField& U,
    const IOdictionary& dict
)
:
    alpha1_(alpha1),
    full_(),
    cAlpha_(0),
    deltaN_
    (
        "deltaN",
        1e-8/cbrt(average(alpha1.mesh().V()))
    ),
    nHatf_
    (
        IOobject
        (
            "nHatf",
            alpha1.time().timeName(),
            alpha1.mesh()
        ),
        alpha1.mesh(),
        dimensionedScalar(dimArea, Zero)
    ),
    nHatfStale_(true)
{
    if (needSurfaceTension(alpha1, dict))
    {
        Info<< "Surface tension: on (interface curvature computed)" << endl;
        full_.reset(new interfaceProperties(alpha1, U, dict));
    }
    else
    {
        Info<< "Surface tension: sigma = 0, no curvature or surface tension"
            << " force (interface normal for the compression only)" << endl;
        readCAlpha();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::leanInterfaceProperties::cAlpha() const
{
    return full_.valid() ? full_->cAlpha() : cAlpha_;
}


const Foam::surfaceScalarField&
Foam::leanInterfaceProperties::nHatf() const
{
    if (full_.valid())
    {
        return full_->nHatf();
    }

    if (nHatfStale_)
    {
        calcNHatf();
    }

    return nHatf_;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::leanInterfaceProperties::surfaceTensionForce() const
{
    if (!full_.valid())
    {
        FatalErrorInFunction
            << "No surface tension (sigma = 0): the force is not assembled"
            << abort(FatalError);
    }
    return full_->surfaceTensionForce();
}


Foam::tmp<Foam::volScalarField>
Foam::leanInterfaceProperties::nearInterface() const
{
    return pos0(alpha1_ - 0.01)*pos0(0.99 - alpha1_);
}


void Foam::leanInterfaceProperties::correct()
{
    if (full_.valid())
    {
        full_->correct();
    }
    else
    {
        // Computed when next asked for: the last correct() of an alpha
        // solve is not followed by a use
        nHatfStale_ = true;
    }
}


bool Foam::leanInterfaceProperties::read()
{
    if (full_.valid())
    {
        return full_->read();
    }

    readCAlpha();
    return true;
}


// ************************************************************************* //
