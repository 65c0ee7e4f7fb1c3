/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Description
    The switch LTS of interFoam's VoF files (alphaEqn.H,
    alphaEqnSubCycle.H), always false: local time stepping is refused.

    The frame's angle theta(t), g(t) and the Euler force are functions of
    the one global time, and the momentum and pressure equations are built
    for a global time step, so a localEuler scheme is stopped here, before
    the first time step, naming the entry. Every entry of ddtSchemes is
    checked, not only the default that fv::localEulerDdt::enabled (the
    stock createRDeltaT.H) looks at: alphaEqn.H accepts localEuler for
    ddt(alpha) alone and would run it as Euler.
\*---------------------------------------------------------------------------*/

const bool LTS = false;
{
    const dictionary& ddtDict = mesh.schemesDict().subDict("ddtSchemes");

    for (const entry& e : ddtDict)
    {
        if
        (
            e.isStream()
         && word(e.stream()) == fv::localEulerDdtScheme<scalar>::typeName
        )
        {
            FatalIOErrorInFunction(ddtDict)
                << "ddt scheme '" << e.keyword() << ' '
                << fv::localEulerDdtScheme<scalar>::typeName << "' in "
                << ddtDict.name() << ": local time stepping is not"
                << " supported (the rotating frame needs one global time"
                << " step); use a global scheme, e.g. Euler (ddt(alpha):"
                << " Euler or CrankNicolson)" << nl
                << exit(FatalIOError);
        }
    }
}
