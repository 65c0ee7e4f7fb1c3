/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Description
    The frame at the new time: g(t), its split, gh and ghf (with the
    free-surface potential ghRef of the end of the previous step), and
    p_rgh = p - rho gh, so that the pressure carries over unchanged while
    gravity turns. Nothing to do in a static frame (gh changes only with
    ghRef, at the end of a step: rebaseGh.H).
\*---------------------------------------------------------------------------*/

if (!frame.isStatic())
{
    #include "splitGravity.H"
    frame.calcGh(runTime.value(), gPerp, gh, ghf);
    surfaceRef.referenceGh(gh, ghf);
    p_rgh = p - rho*gh;
    frame.report(Info, runTime.value(), g.value());
}
