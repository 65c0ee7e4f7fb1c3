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

Application
    Test-rotatingFrame

Description
    Unit tests of librotatingFrame (rotatingFrame, cyclicGravitySplit).

    Frame algebra against values computed here independently (2D rotation
    formulas, exact integrals, literal values):
    - 5 rpm: Omega, the angle after a quarter turn (3 s) and a full turn
      (12 s), g(t) after a quarter and a full turn (exact, 1e-12), g(t) at
      an arbitrary time against the 2D rotation by -Omega t;
    - Rodrigues about (1 1 1): R(2 pi/3) permutes the axes; R orthogonal,
      det R = 1; a non-normalised axis is normalised;
    - spin-up tables and polynomials: theta = exact integral, dOmega/dt,
      rate varies; omega 0 and the Function1 zero: a static frame;
    - on the mesh of -case (a box about the z axis through the origin):
      U_lab of U = 0 equals w x (x_lab - origin) (1e-10), x_lab of the cell
      centres, the Coriolis, centrifugal (away from the axis) and Euler
      forces against their formulas, gh/ghf against
      g.(x - origin) + 0.5 Omega^2 |r_perp|^2, and rho grad(gh) =
      rho g(t) + centrifugal force (Gauss linear is exact for this quadratic
      on the interior cells of a uniform mesh);
    - cyclicGravitySplit of that mesh (no cyclics): inactive.

    Prints one line per check and exits 1 if any check fails.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "rotatingFrame.H"
#include "cyclicGravitySplit.H"
#include "IStringStream.H"
#include "mathematicalConstants.H"
#include "testChecks.H"

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

using namespace testChecks;

dictionary dictOf(const std::string& s)
{
    IStringStream is(s);
    return dictionary(is);
}

// The lab vector v rotated by phi about z (counter-clockwise)
vector rotZ(const vector& v, const scalar phi)
{
    return vector
    (
        v.x()*std::cos(phi) - v.y()*std::sin(phi),
        v.x()*std::sin(phi) + v.y()*std::cos(phi),
        v.z()
    );
}

// Largest |a - b| over the cells
scalar maxDiff(const vectorField& a, const vectorField& b)
{
    return gMax(mag(a - b)());
}

scalar maxDiff(const scalarField& a, const scalarField& b)
{
    return gMax(mag(a - b)());
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::noParallel();
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    using constant::mathematical::pi;
    using constant::mathematical::twoPi;

    const vector gLab(0, -9.81, 0);

    // --- Constant rate: 5 rpm about z (the axis given non-normalised)
    {
        Info<< nl << "Frame: rpm 5, axis (0 0 2)" << endl;
        const rotatingFrame frame
        (
            dictOf("origin (0 0 0); axis (0 0 2); rpm 5;")
        );
        const scalar W = 5*twoPi/60;

        checkVector("axis normalised", frame.axis(), vector(0, 0, 1), 1e-15);
        checkTrue("not static", !frame.isStatic());
        checkTrue("constant rate", !frame.rateVaries());
        checkAbs("Omega (rad/s)", frame.Omega(7.3), W, 1e-15);
        checkAbs("dOmega/dt", frame.dOmegadt(7.3), 0, 0);
        checkAbs("theta(3 s) = pi/2", frame.theta(3), pi/2, 1e-14);
        checkAbs("revolutions(12 s) = 1", frame.revolutions(12), 1, 1e-14);

        // Quarter turn: the drum turned by +90 deg, so lab 'down' is seen
        // turned by -90 deg, along -x
        checkVector
        (
            "g after a quarter turn = (-9.81 0 0)",
            frame.g(3, gLab), vector(-9.81, 0, 0), 1e-12
        );
        checkVector
        (
            "g after a full turn = g_lab",
            frame.g(12, gLab), gLab, 1e-12
        );
        const scalar t = 1.234;
        checkVector
        (
            "g(1.234 s) = 2D rotation of g_lab by -Omega t",
            frame.g(t, gLab), rotZ(gLab, -W*t), 1e-12
        );
        checkVector
        (
            "x_lab of (1 0 0) after a quarter turn = (0 1 0)",
            frame.labPosition(point(1, 0, 0), 3), point(0, 1, 0), 1e-12
        );
        checkVector
        (
            "U_lab of U = 0 at (1 0 0), t = 0: w x r = (0 Omega 0)",
            frame.labVelocity(point(1, 0, 0), Zero, 0),
            vector(0, W, 0), 1e-15
        );
    }

    // --- Rodrigues about (1 1 1): a rotation by 120 deg permutes the axes
    {
        Info<< nl << "Frame: axis (1 1 1), omega 1" << endl;
        const rotatingFrame frame
        (
            dictOf("origin (1 2 3); axis (1 1 1); omega 1;")
        );
        const tensor R = frame.R(twoPi/3);
        checkVector("R(2pi/3) & x = y", R & vector(1, 0, 0), vector(0, 1, 0), 1e-12);
        checkVector("R(2pi/3) & y = z", R & vector(0, 1, 0), vector(0, 0, 1), 1e-12);
        checkVector("R(2pi/3) & z = x", R & vector(0, 0, 1), vector(1, 0, 0), 1e-12);
        checkError("R orthogonal: |R R^T - I|", mag((R & R.T()) - tensor::I), 1e-14);
        checkAbs("det R", det(R), 1, 1e-14);
        checkVector
        (
            "R(theta) & axis = axis",
            frame.R(0.7) & frame.axis(), frame.axis(), 1e-15
        );
        // Relative position and the origin
        checkVector
        (
            "x_lab of the origin = origin",
            frame.labPosition(point(1, 2, 3), 5.1), point(1, 2, 3), 1e-14
        );
    }

    // --- Spin-up: a linear ramp 0 -> 1 rad/s in 2 s, then constant
    {
        Info<< nl << "Frame: omega table ((0 0) (2 1) (100 1))" << endl;
        const rotatingFrame frame
        (
            dictOf
            (
                "origin (0 0 0); axis (0 0 1);"
                " omega table ((0 0) (2 1) (100 1));"
            )
        );
        checkTrue("not static", !frame.isStatic());
        checkTrue("rate varies", frame.rateVaries());
        checkAbs("Omega(1)", frame.Omega(1), 0.5, 1e-15);
        checkAbs("dOmega/dt(1) = 0.5", frame.dOmegadt(1), 0.5, 1e-6);
        checkAbs("dOmega/dt(5) = 0", frame.dOmegadt(5), 0, 1e-9);
        checkAbs("theta(2) = 1 (integral of t/2)", frame.theta(2), 1, 1e-12);
        checkAbs("theta(3) = 2", frame.theta(3), 2, 1e-12);
        checkAbs
        (
            "theta(150) = 99 + 50 (beyond the table, rate clamped)",
            frame.theta(150), 149, 1e-10
        );
        checkVector
        (
            "g(3) = g_lab turned by -2 rad",
            frame.g(3, gLab), rotZ(gLab, -2), 1e-12
        );
    }

    // --- A table starting after t = 0 (rate 0 before it, clamped)
    {
        Info<< nl << "Frame: omega table ((1 0) (3 2))" << endl;
        const rotatingFrame frame
        (
            dictOf
            (
                "origin (0 0 0); axis (0 0 1);"
                " omega table ((1 0) (3 2));"
            )
        );
        checkAbs("theta(0.5) = 0 (before the table)", frame.theta(0.5), 0, 1e-15);
        checkAbs("theta(2) = 0.5", frame.theta(2), 0.5, 1e-12);
        checkAbs("theta(4) = 2 + 2 (after the table)", frame.theta(4), 4, 1e-12);
    }

    // --- Spin-up in rpm: rpm(t) = 60 + 30 t
    {
        Info<< nl << "Frame: rpm polynomial ((60 0) (30 1))" << endl;
        const rotatingFrame frame
        (
            dictOf
            (
                "origin (0 0 0); axis (0 0 1);"
                " rpm polynomial ((60 0) (30 1));"
            )
        );
        const scalar t = 0.8;
        checkAbs("Omega(0.8) = 2 pi + pi t", frame.Omega(t), twoPi + pi*t, 1e-13);
        checkAbs("dOmega/dt = pi", frame.dOmegadt(t), pi, 1e-6);
        checkAbs
        (
            "theta(0.8) = 2 pi t + pi t^2/2",
            frame.theta(t), twoPi*t + pi*t*t/2, 1e-12
        );
    }

    // --- Static frames
    {
        Info<< nl << "Frames at rest: omega 0; rpm zero" << endl;
        const rotatingFrame f0(dictOf("origin (0 0 0); axis (0 1 0); omega 0;"));
        const rotatingFrame fz(dictOf("origin (0 0 0); axis (0 1 0); rpm zero;"));
        checkTrue("omega 0: static", f0.isStatic());
        checkTrue("rpm zero: static", fz.isStatic());
        checkAbs("omega 0: theta", f0.theta(10), 0, 0);
        checkVector("omega 0: g = g_lab", f0.g(10, gLab), gLab, 0);
    }

    // --- Fields on the mesh: 60 rpm about z through the origin, at 0.3 s
    {
        Info<< nl << "Fields on the mesh: rpm 60 and the ramp, t = 0.3 s"
            << endl;
        const rotatingFrame frame
        (
            dictOf("origin (0 0 0); axis (0 0 1); rpm 60;")
        );
        const rotatingFrame ramp
        (
            dictOf
            (
                "origin (0 0 0); axis (0 0 1);"
                " omega table ((0 0) (1 2) (100 2));"
            )
        );
        const scalar t = 0.3;
        const scalar W = twoPi;
        const vector w(0, 0, W);
        const scalar rho0 = 1470;

        const volScalarField rho
        (
            IOobject("rho", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar("rho", dimDensity, rho0)
        );
        volVectorField U
        (
            IOobject("U", runTime.timeName(), mesh),
            mesh,
            dimensionedVector("U", dimVelocity, Zero)
        );

        const vectorField& C = mesh.C().primitiveField();
        const scalar theta = W*t;

        // U_lab of U = 0: the rigid rotation w x (x_lab - origin)
        {
            const tmp<volVectorField> tUlab = frame.labVelocity(U, t);
            vectorField expected(C.size());
            vectorField xLab(C.size());
            forAll(C, i)
            {
                xLab[i] = rotZ(C[i], theta);
                expected[i] = w ^ xLab[i];
            }
            Info<< "    max |U_lab| = " << gMax(mag(tUlab().primitiveField())())
                << endl;
            checkError
            (
                "U_lab of U = 0 equals w x r_lab on every cell",
                maxDiff(tUlab().primitiveField(), expected), 1e-10
            );
            checkTrue("U_lab is named U_lab", tUlab().name() == "U_lab");

            vectorField xFrame(C.size());
            forAll(C, i)
            {
                xFrame[i] = frame.labPosition(C[i], t);
            }
            checkError("x_lab of the cell centres", maxDiff(xFrame, xLab), 1e-14);
        }

        // Coriolis force of a uniform U
        {
            const vector U0(0.3, -0.2, 0.1);
            U == dimensionedVector("U", dimVelocity, U0);
            const tmp<volVectorField> tF = frame.CoriolisForce(rho, U, t);
            const vector expected = -2*rho0*(w ^ U0);
            Info<< "    Coriolis of " << U0 << " = " << tF()[0]
                << ", expected " << expected << endl;
            checkError
            (
                "Coriolis force -2 rho w x U",
                maxDiff(tF().primitiveField(), vectorField(C.size(), expected)),
                1e-10
            );
            // For a constant rate the explicit sources are the Coriolis force
            const tmp<volVectorField> tS = frame.fictitiousForce(rho, U, t);
            checkError
            (
                "fictitious force (constant rate) = Coriolis",
                maxDiff(tS().primitiveField(), tF().primitiveField()), 0
            );
        }

        // Centrifugal force: rho W^2 r_perp, away from the axis
        {
            const tmp<volVectorField> tF = frame.centrifugalForce(rho, t);
            vectorField expected(C.size());
            scalar minOutward = GREAT;
            forAll(C, i)
            {
                const vector rPerp(C[i].x(), C[i].y(), 0);
                expected[i] = rho0*W*W*rPerp;
                if (magSqr(rPerp) > SMALL)
                {
                    minOutward = min(minOutward, tF()[i] & rPerp);
                }
            }
            checkError
            (
                "centrifugal force = rho Omega^2 r_perp",
                maxDiff(tF().primitiveField(), expected)/(rho0*W*W), 1e-12
            );
            Info<< "    min over cells of f_cf . r_perp = " << minOutward
                << endl;
            checkTrue
            (
                "centrifugal force points away from the axis",
                minOutward > 0
            );
        }

        // Euler force of the ramp (dOmega/dt = 2 rad/s2 at t = 0.3)
        {
            checkAbs("ramp dOmega/dt(0.3)", ramp.dOmegadt(t), 2, 1e-6);
            const tmp<volVectorField> tF = ramp.EulerForce(rho, t);
            vectorField expected(C.size());
            forAll(C, i)
            {
                expected[i] = -rho0*(vector(0, 0, 2) ^ C[i]);
            }
            checkError
            (
                "Euler force -rho (dw/dt) x r",
                maxDiff(tF().primitiveField(), expected)/rho0, 1e-6
            );

            U == dimensionedVector("U", dimVelocity, vector(0.3, -0.2, 0.1));
            const tmp<volVectorField> tS = ramp.fictitiousForce(rho, U, t);
            const tmp<volVectorField> tC = ramp.CoriolisForce(rho, U, t);
            checkError
            (
                "fictitious force (ramp) = Coriolis + Euler",
                maxDiff
                (
                    tS().primitiveField(),
                    tC().primitiveField() + tF().primitiveField()
                )/rho0,
                1e-12
            );
        }

        // gh, ghf: gravity and centrifugal potential; rho grad(gh) is the
        // sum of gravity and the centrifugal force
        {
            const vector gt = frame.g(t, gLab);
            volScalarField gh(frame.gh(mesh, t, gt));
            const surfaceScalarField ghf(frame.ghf(mesh, t, gt));

            scalarField expected(C.size());
            forAll(C, i)
            {
                expected[i] =
                    (gt & C[i])
                  + 0.5*W*W*(sqr(C[i].x()) + sqr(C[i].y()));
            }
            checkError("gh on the cells", maxDiff(gh.primitiveField(), expected), 1e-12);

            const vectorField& Cf = mesh.Cf().primitiveField();
            scalarField expectedf(Cf.size());
            forAll(Cf, i)
            {
                expectedf[i] =
                    (gt & Cf[i])
                  + 0.5*W*W*(sqr(Cf[i].x()) + sqr(Cf[i].y()));
            }
            checkError
            (
                "ghf on the internal faces",
                maxDiff(ghf.primitiveField(), expectedf), 1e-12
            );

            // calcGh gives the same
            volScalarField gh2(gh);
            surfaceScalarField ghf2(ghf);
            gh2 *= scalar(0);
            ghf2 *= scalar(0);
            frame.calcGh(t, gt, gh2, ghf2);
            checkError
            (
                "calcGh = gh, ghf",
                maxDiff(gh2.primitiveField(), gh.primitiveField())
              + maxDiff(ghf2.primitiveField(), ghf.primitiveField()),
                0
            );

            // Interior cells (not next to a wall)
            const volVectorField gradGh(fvc::grad(gh));
            const tmp<volVectorField> tFcf = frame.centrifugalForce(rho, t);
            scalar err = 0;
            label nInterior = 0;
            boolList nearWall(mesh.nCells(), false);
            for (const fvPatch& p : mesh.boundary())
            {
                if (!p.coupled() && p.size())
                {
                    for (const label celli : p.faceCells())
                    {
                        nearWall[celli] = true;
                    }
                }
            }
            forAll(C, i)
            {
                if (!nearWall[i])
                {
                    ++nInterior;
                    err = max
                    (
                        err,
                        mag(rho0*gradGh[i] - (rho0*gt + tFcf()[i]))
                    );
                }
            }
            Info<< "    " << nInterior << " interior cells" << endl;
            checkError
            (
                "rho grad(gh) = rho g(t) + centrifugal force (interior)",
                err/(rho0*mag(gLab)), 1e-9
            );
        }

        // No cyclic patches on this mesh
        const cyclicGravitySplit split(mesh);
        split.writeInfo(Info);
        checkTrue("cyclicGravitySplit inactive without cyclics", !split.active());
        checkVector("gPar = 0", split.parallel(gLab), Zero, 0);
    }

    return summary("Test-rotatingFrame");
}


// ************************************************************************* //
