/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Description
    End of a time step (hydrostaticReference freeSurface): ghRef, the
    gravity-plus-centrifugal potential on the free surface, from the final
    alpha; gh, ghf referenced to it and p_rgh = p - rho gh (p unchanged).
    Done before the fields are written, so that a run restarted from this
    time rebuilds the same gh and p (createFields.H does the same).
\*---------------------------------------------------------------------------*/

if (surfaceRef.potentialAtSurface())
{
    frame.calcGh(runTime.value(), gPerp, gh, ghf);
    surfaceRef.updateGhRef(gh);
    surfaceRef.referenceGh(gh, ghf);
    p_rgh = p - rho*gh;
    Info<< "Free surface potential ghRef = " << surfaceRef.ghRef()
        << " m2/s2" << endl;
}
