/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.
    Derived from OpenFOAM v1912 applications/solvers/multiphase/interFoam/
    UEqn.H (Copyright (C) 2011-2017 OpenFOAM Foundation).

Description
    Momentum equation in the rotating frame, laminar:

        ddt(rho U) + div(rhoPhi U) - div(muEff dev2(T(grad U)))
      - laplacian(muEff, U) = -2 rho w x U - rho (dw/dt) x r
                              + reconstruct(face forces)

    muEff = rho nu with the mixture's nu: v1912's laminar Stokes
    divDevRhoReff(rho, U), term for term (so the scheme names are
    div(((rho*nuEff)*dev2(T(grad(U))))) and laplacian((rho*nuEff),U)).
    Coriolis and Euler forces are explicit cell sources (not built for a
    static frame); the optional drag on the air (airDamping, PIMPLE) is
    implicit. The face forces: surface tension (only when on), the
    buoyancy -ghfB snGrad(rho) (gravity and centrifugal potential; ghfB
    the potential of the free surface, class interfaceBuoyancy), the
    periodic body force rhof (gPar . Sf) (only with periodic gravity) and
    -snGrad(p_rgh).
\*---------------------------------------------------------------------------*/

    const volScalarField muEff("(rho*nuEff)", rho*mixture.nu());

    // The buoyancy's face potential (interfaceBuoyancy): gh of the free
    // surface near the face, or interFoam's ghf; pEqn uses it too
    // (a reference to ghf for faceCentre, no copy)
    // (cutLevel takes the potential at the mesh points, referenced like gh)
    const tmp<surfaceScalarField> tghfB
    (
        buoyancy.needsPointPotential()
      ? buoyancy.ghfB
        (
            gh,
            ghf,
            frame.potential(mesh.points(), runTime.value(), gPerp)
          - surfaceRef.ghRef()
        )
      : buoyancy.ghfB(gh, ghf)
    );
    const surfaceScalarField& ghfB = tghfB();

    // The face forces without p_rgh, as fluxes per unit rAU: surface
    // tension (only when on), the buoyancy and the periodic body force
    // rhof (gPar . Sf) (only with gravity along translational cyclics).
    // Fixed within an outer loop; the predictor and every corrector of
    // pEqn.H use them.
    surfaceScalarField faceForceFlux
    (
        "faceForceFlux",
        (
            mixture.surfaceTension()
          ? mixture.surfaceTensionForce() - ghfB*fvc::snGrad(rho)
          : -ghfB*fvc::snGrad(rho)
        )*mesh.magSf()
    );

    if (gParForce)
    {
        faceForceFlux +=
            fvc::interpolate(rho)
           *(dimensionedVector("gPar", dimAcceleration, gPar) & mesh.Sf());
    }

    fvVectorMatrix UEqn
    (
        fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
      + (
          - fvc::div(muEff*dev2(T(fvc::grad(U))))
          - fvm::laplacian(muEff, U)
        )
     ==
        fvOptions(rho, U)
    );

    if (!frame.isStatic())
    {
        UEqn -= frame.fictitiousForce(rho, U, runTime.value());
    }

    if (damping.active())
    {
        UEqn += damping.Sp(U);
    }

    UEqn.relax();

    fvOptions.constrain(UEqn);

    if (pimple.momentumPredictor())
    {
        solve
        (
            UEqn
         ==
            reconstructFlux
            (
                faceForceFlux - fvc::snGrad(p_rgh)*mesh.magSf(),
                pimple.dict()
            )
        );

        fvOptions.correct(U);
    }
