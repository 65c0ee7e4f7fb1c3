/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Description
    The frame at the new time: g(t), its split, gh and ghf, referenced to
    the free-surface potential ghRef of the end of the previous step
    (rebaseGh.H). p_rgh carries over: the hydrostatic part of p, rho gh,
    turns with gravity (for a fluid at rest in the frame p_rgh stays the
    exact solution). Nothing to do in a static frame.
\*---------------------------------------------------------------------------*/

if (!frame.isStatic())
{
    #include "splitGravity.H"
    frame.calcGh(runTime.value(), gPerp, gh, ghf);
    surfaceRef.referenceGh(gh, ghf);
    frame.report(Info, runTime.value(), g.value());
}
