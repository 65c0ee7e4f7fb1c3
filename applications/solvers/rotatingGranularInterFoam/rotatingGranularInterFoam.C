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

    Derived from OpenFOAM v1912 interFoam (Copyright (C) 2011-2017 OpenFOAM
    Foundation).

Application
    rotatingGranularInterFoam

Group
    grpMultiphaseSolvers

Description
    Two incompressible, isothermal, immiscible phases (VoF, MULES: grains,
    alpha1 = 1, and air) in the frame of a drum rotating about a fixed axis;
    laminar, with the phases' viscosity models from transportProperties
    (e.g. the mu(I) models of libgranularRheology).

        div(U) = 0
        ddt(rho U) + div(rho U U) = -grad(p) + div(muEff (grad U + grad U^T))
            + rho g(t) - rho [2 w x U + w x (w x r) + (dw/dt) x r]
        ddt(alpha1) + div(alpha1 U) = 0

    - Rotating frame (class rotatingFrame, constant/rotatingFrameProperties):
      g(t) = R(-theta(t)) & g_lab, the centrifugal potential in gh/ghf,
      Coriolis and Euler forces explicit; none of them when the rate is 0.
      gh, ghf are updated every time step before the PIMPLE loop; the angle
      theta(t) and g(t) are logged every step.
    - Pressure: p = p_rgh + rho gh, gh = g(t).(C - origin)
      + 0.5 |w x (C - origin)|^2: the frame's origin (on the axis) replaces
      interFoam's hRef. When p_rgh needs a reference, p = pRefValue at
      pRefPoint/pRefCell (PIMPLE); the drum cases put pRefPoint on the axis
      (origin), so that p = 0 there.
    - Periodic body-force split (class cyclicGravitySplit): the component
      gPar of g(t) along translational cyclic directions is an explicit
      body force rho gPar (face-flux form); the rest stays in p_rgh. An
      incline is then set only through constant/g on a periodic box.
    - Laminar: the stress term is v1912's Stokes divDevRhoReff(rho, U); no
      turbulence model is constructed.
    - sigma = 0: no interface curvature, no surface-tension force.
    - Written at output times: the fields, and U_lab, the lab-frame
      velocity R(theta) & (U + w x r).
    - Progress line every progressInterval steps (controlDict, default 10;
      class progressReport of libsolverControls).

    No mesh motion, no local time stepping, no MRF (the frame does that).

Usage
    constant/rotatingFrameProperties (see rotatingFrame):
    \verbatim
    origin  (0 0 0);
    axis    (0 0 1);
    rpm     5;
    \endverbatim

    system/controlDict, besides interFoam's entries (adjustTimeStep, maxCo,
    maxAlphaCo, maxDeltaT), re-read every time step:
    \verbatim
    progressInterval 50;    // time steps between progress lines, >= 1
    maxCoAbort      100;    // Courant number that stops the run, > 0
    \endverbatim
    system/fvSolution PIMPLE, with consistent yes: consistentMaxRatio
    (default 1e4, >= 1; class couplingControl), re-read every time step;
    viscosityTolerance (optional, 0 < tol < 1; class
    viscosityPimpleControl): the outer loops, up to nOuterCorrectors, end
    once the grains' viscosity of the last loop's U and p differs from the
    one it used by less than tol (alpha1-weighted mean relative change).

    Reliability checks (libsolverControls, doc/dictionaryReference.md):
    the start time directory must be complete (startTimeCheck), 'phases'
    two different names (phaseNamesCheck), partialSlip's beta in [0, 1]
    (wallSlipCheck); after every pressure corrector the run stops on
    non-finite U, p_rgh, alpha or a Courant number above maxCoAbort without
    writing that time (faultGuard).

    The thesis' numerical set-up: presets/fvSolution.thesis and
    presets/controlDict.thesis in the solver's folder.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "leanTwoPhaseMixture.H"
#include "rotatingFrame.H"
#include "cyclicGravitySplit.H"
#include "viscosityPimpleControl.H"
#include "fvOptions.H"
#include "CorrectPhi.H"
#include "freeSurfaceReference.H"
#include "airDamping.H"
#include "interfaceBuoyancy.H"
#include "fluxReconstruction.H"
#include "wallFlux.H"
#include "uniformDimensionedFields.H"
#include "startTimeCheck.H"
#include "phaseNamesCheck.H"
#include "wallSlipCheck.H"
#include "faultGuard.H"
#include "progressReport.H"
#include "couplingControl.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Two incompressible immiscible phases (VoF) in a rotating frame,"
        " laminar, for dense granular flow in rotating drums.\n"
        "interFoam with time-dependent gravity, Coriolis, centrifugal and"
        " Euler forces, and a periodic body-force split."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    // Reliability checks: a complete start time directory, two
    // phase names, wall slip in range; a numerical-fault guard every step
    startTimeCheck(runTime).check();
    #include "createMesh.H"
    #include "createLTS.H"
    #include "initContinuityErrs.H"
    // pimpleControl, whose outer loops can end once the granular
    // viscosity has converged (PIMPLE viscosityTolerance)
    viscosityPimpleControl pimple(mesh);
    #include "createTimeControls.H"
    phaseNamesCheck::check(mesh);
    #include "createFields.H"
    wallSlipCheck(U).check();
    #include "createAlphaFluxes.H"

    // Make the initial flux divergence-free
    CorrectPhi
    (
        U,
        phi,
        p_rgh,
        dimensionedScalar("rAUf", dimTime/rho.dimensions(), 1),
        geometricZeroField(),
        pimple
    );

    #include "continuityErrs.H"

    #include "CourantNo.H"
    #include "setInitialDeltaT.H"

    progressReport progress(runTime, alpha1);
    faultGuard faults(runTime);
    couplingControl coupling(pimple.dict());

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        progress.read();
        faults.read();
        coupling.read(pimple.dict());
        surfaceRef.read(pimple.dict());
        damping.read(pimple.dict());
        buoyancy.read(pimple.dict());

        #include "CourantNo.H"
        #include "alphaCourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "updateGh.H"

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            #include "alphaControls.H"
            #include "alphaEqnSubCycle.H"

            // The viscosities, once per outer corrector where interFoam
            // calls mixture.correct(): in alphaEqn.H correct() is the
            // interface only, the mu(I) viscosity being costly. After the
            // viscosity check of the previous loop the grains' is current
            if (pimple.viscosityCurrent())
            {
                mixture.mixViscosity();
            }
            else
            {
                mixture.correctViscosity();
            }

            if (pimple.frozenFlow())
            {
                continue;
            }

            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
                faults.check(U, p_rgh, alpha1, phi, pimple);
            }

            // viscosityTolerance: the grains' viscosity of this loop's U
            // and p against the one this loop used; converged, it ends
            // the time step, whose last corrector was this loop's
            if (pimple.checkViscosity())
            {
                const volScalarField nuUsed
                (
                    "nuUsed",
                    mixture.nuModel1().nu()
                );
                mixture.correctViscosity1();
                pimple.viscosityChange
                (
                    nuUsed,
                    mixture.nuModel1().nu(),
                    alpha1
                );

                if (pimple.viscosityConverged())
                {
                    faults.check(U, p_rgh, alpha1, phi, true);
                }
            }
        }

        #include "rebaseGh.H"

        if (runTime.writeTime())
        {
            frame.labVelocity(U, runTime.value())().write();
        }

        runTime.write();

        progress.write(frame, CoNum, alphaCoNum);

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
