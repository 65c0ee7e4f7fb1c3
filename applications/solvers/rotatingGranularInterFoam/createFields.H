/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.
    Derived from OpenFOAM v1912 applications/solvers/multiphase/interFoam/
    createFields.H (Copyright (C) 2011-2017 OpenFOAM Foundation).

Description
    Fields, mixture, rotating frame, gravity split and the pressure.
    No turbulence model, no MRF, no hRef: in a closed domain gh and p are
    referenced to the free surface (freeSurfaceReference; the thesis: to
    the frame's origin and the reference cell), otherwise gh to the
    frame's origin and p by the boundary conditions.
\*---------------------------------------------------------------------------*/

Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject
    (
        "p_rgh",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

#include "createPhi.H"
zeroWallFlux(phi);

// A bad PIMPLE fluxReconstruction stops before the first time step
fluxReconstructionMethod(pimple.dict());


Info<< "Reading transportProperties\n" << endl;
leanTwoPhaseMixture mixture(U, phi);

volScalarField& alpha1(mixture.alpha1());
volScalarField& alpha2(mixture.alpha2());

const dimensionedScalar& rho1 = mixture.rho1();
const dimensionedScalar& rho2 = mixture.rho2();


// Need to store rho for ddt(rho, U)
volScalarField rho
(
    IOobject
    (
        "rho",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT
    ),
    alpha1*rho1 + alpha2*rho2
);
rho.oldTime();


// Mass flux
surfaceScalarField rhoPhi
(
    IOobject
    (
        "rhoPhi",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    fvc::interpolate(rho)*phi
);


// Lab gravity (constant/g), the rotating frame and the periodic split
#include "readGravitationalAcceleration.H"

{
    // interFoam's hRef has no role here: the free surface (or the frame's
    // origin) is the reference of gh
    IOobject hRefIO("hRef", runTime.constant(), mesh, IOobject::NO_READ);
    if (hRefIO.typeHeaderOk<uniformDimensionedScalarField>(false))
    {
        WarningInFunction
            << "constant/hRef is ignored: gh is referenced to the free"
            << " surface or to the origin of " << rotatingFrame::dictName
            << " (PIMPLE hydrostaticReference)"
            << endl;
    }
}

Info<< "\nReading " << rotatingFrame::dictName << endl;
const rotatingFrame frame(mesh);
frame.writeInfo(Info);

const cyclicGravitySplit gSplit(mesh);
gSplit.writeInfo(Info);

if (!frame.isStatic())
{
    for (const vector& e : gSplit.directions())
    {
        if (mag(e ^ frame.axis()) > 1e-6)
        {
            WarningInFunction
                << "The periodic direction " << e << " is not the rotation"
                << " axis " << frame.axis() << ": the centrifugal potential"
                << " is not periodic along it; this is only consistent with"
                << " a density that is uniform along it" << endl;
        }
    }
}

// Gravity in the frame, g(t) = gPar + gPerp: gPerp in gh/ghf (p_rgh), gPar
// (along the periodic directions) an explicit body force
vector gFrame(Zero);
vector gPar(Zero);
vector gPerp(Zero);
bool gParForce = false;

#include "splitGravity.H"

if (gParForce)
{
    Info<< "Periodic body force rho gPar, gPar = " << gPar
        << " (at the start)" << endl;
}

Info<< "Calculating field g.h\n" << endl;
volScalarField gh("gh", frame.gh(mesh, runTime.value(), gPerp));
surfaceScalarField ghf("ghf", frame.ghf(mesh, runTime.value(), gPerp));

if (!frame.isStatic())
{
    frame.report(Info, runTime.value(), g.value());
}


// The buoyancy's face potential (PIMPLE buoyancyPotential)
interfaceBuoyancy buoyancy(alpha1, pimple.dict());
buoyancy.writeInfo(Info);
if (buoyancy.needsPointPotential())
{
    // A moving wall (a laboratory-frame drum) drives a flow: not a drum at
    // rest either
    scalar maxWallU = 0;
    forAll(U.boundaryField(), patchi)
    {
        if (!U.boundaryField()[patchi].coupled())
        {
            maxWallU = max(maxWallU, max(mag(U.boundaryField()[patchi])));
        }
    }
    reduce(maxWallU, maxOp<scalar>());
    if (maxWallU > 1e-6)
    {
        WarningInFunction
            << "PIMPLE buoyancyPotential cutLevel is verified for a drum at"
            << " rest only: a boundary of U moves (max |U| " << maxWallU
            << " m/s); use faceCentre (doc/pressureReference.md)" << endl;
    }
}
if (buoyancy.needsPointPotential() && !frame.isStatic())
{
    WarningInFunction
        << "PIMPLE buoyancyPotential cutLevel is verified for a drum at rest"
        << " only: in a rotating drum (2D, 5 rpm, fills 0.3 and 0.5) it made"
        << " the air faster than faceCentre (max |U| 4.0 and 10.3 m/s"
        << " against 2.7 and 3.6; doc/pressureReference.md)" << endl;
}

// References of gh and p at the free surface (closed domains)
freeSurfaceReference surfaceRef(alpha1, pimple.dict(), p_rgh.needReference());
surfaceRef.writeInfo(Info);
if (buoyancy.needsPointPotential() && !surfaceRef.potentialAtSurface())
{
    WarningInFunction
        << "PIMPLE buoyancyPotential cutLevel balances a surface at rest"
        << " only when gh is referenced to it (hydrostaticReference"
        << " freeSurface, closed domains)" << endl;
}
{
    #include "surfacePotentialShift.H"
    const dimensionedScalar shift("ghShift", gh.dimensions(), ghShift);
    gh -= shift;
    ghf -= shift;
}

volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    p_rgh + rho*gh
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell
(
    p,
    p_rgh,
    pimple.dict(),
    pRefCell,
    pRefValue
);

#include "referencePressure.H"

mesh.setFluxRequired(p_rgh.name());
mesh.setFluxRequired(alpha1.name());


// Optional drag on the air (PIMPLE airDamping)
airDamping damping(alpha1, rho2, pimple.dict());
damping.writeInfo(Info);

#include "createFvOptions.H"
