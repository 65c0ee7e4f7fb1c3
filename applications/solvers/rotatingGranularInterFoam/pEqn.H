/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.
    Derived from OpenFOAM v1912 applications/solvers/multiphase/interFoam/
    pEqn.H (Copyright (C) 2011-2017 OpenFOAM Foundation).

Description
    Pressure equation in the balanced face-flux form of interFoam, static
    mesh. phig = rAUf faceForceFlux, the face forces of UEqn.H: surface
    tension (only when on), -ghfB snGrad(rho) (gravity normal to the
    periodic directions and the centrifugal potential) and the periodic
    body force rhof (gPar . Sf).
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

    // SIMPLEC (PIMPLE consistent yes): the pressure acts through
    // rAtU = 1/(A - H1), as if the neighbours moved with the cell. In a
    // bed where the viscous coefficients dominate A, rAU sees only the
    // cell and the correctors relax the viscous coupling one sweep at a
    // time. The old forces move from rAU to rAtU so that a converged
    // corrector gives interFoam's solution.
    tmp<volScalarField> trAtU(rAU);
    tmp<surfaceScalarField> trAtUf(rAUf);

    if (pimple.consistent())
    {
        trAtU = 1.0/max(1.0/rAU - UEqn.H1(), 1.0/(coupling.maxRatio()*rAU));
        trAtUf = fvc::interpolate(trAtU());

        const surfaceScalarField oldForceFlux
        (
            faceForceFlux - fvc::snGrad(p_rgh)*mesh.magSf()
        );

        phiHbyA += (rAUf - trAtUf())*oldForceFlux;
        HbyA +=
            (rAU - trAtU())*reconstructFlux(oldForceFlux, pimple.dict());
    }

    const volScalarField& rAtU = trAtU();
    const surfaceScalarField& rAtUf = trAtUf();

    const surfaceScalarField phig(rAtUf*faceForceFlux);

    phiHbyA += phig;

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p_rgh, U, phiHbyA, rAtUf);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAtUf, p_rgh) == fvc::div(phiHbyA)
        );

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA
              + rAtU
               *reconstructFlux
                (
                    (phig - p_rghEqn.flux())/rAtUf,
                    pimple.dict()
                );
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    #include "continuityErrs.H"

    p == p_rgh + rho*gh;

    #include "referencePressure.H"
}
