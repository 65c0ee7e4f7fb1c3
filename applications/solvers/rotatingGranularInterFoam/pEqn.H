/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.
    Derived from OpenFOAM v1912 applications/solvers/multiphase/interFoam/
    pEqn.H (Copyright (C) 2011-2017 OpenFOAM Foundation).

Description
    Pressure equation in the balanced face-flux form of interFoam, static
    mesh. phig holds the face forces: surface tension (only when on),
    -ghfB snGrad(rho) (gravity normal to the periodic directions and the
    centrifugal potential; ghfB from UEqn.H) and the periodic body force
    rhof (gPar . Sf).
    p = p_rgh + rho gh, then referenced (referencePressure.H): p = 0 on the
    free surface, or p = pRefValue in the reference cell.
\*---------------------------------------------------------------------------*/

{
    volScalarField rAU(1.0/UEqn.A());
    surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p_rgh));
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + fvc::interpolate(rho*rAU)*fvc::ddtCorr(U, phi)
    );

    zeroWallFlux(phiHbyA);

    if (p_rgh.needReference())
    {
        adjustPhi(phiHbyA, U, p_rgh);
    }

    surfaceScalarField phig
    (
        (
            mixture.surfaceTension()
          ? mixture.surfaceTensionForce() - ghfB*fvc::snGrad(rho)
          : -ghfB*fvc::snGrad(rho)
        )*rAUf*mesh.magSf()
    );

    if (gParForce)
    {
        phig += tgParForce()*rAUf;
    }

    phiHbyA += phig;

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p_rgh, U, phiHbyA, rAUf);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAUf, p_rgh) == fvc::div(phiHbyA)
        );

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA
              + rAU*reconstructFlux((phig - p_rghEqn.flux())/rAUf, pimple.dict());
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    #include "continuityErrs.H"

    p == p_rgh + rho*gh;

    #include "referencePressure.H"
}
