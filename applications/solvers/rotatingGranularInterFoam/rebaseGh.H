/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Description
    End of a time step (hydrostaticReference freeSurface): ghRef, the
    gravity-plus-centrifugal potential on the free surface, from the final
    alpha; gh, ghf shifted to it and p_rgh = p - rho gh (p unchanged).
    Done before the fields are written, so that a run restarted from this
    time rebuilds the same gh and p (createFields.H does the same).
\*---------------------------------------------------------------------------*/

if (surfaceRef.potentialAtSurface())
{
    // gh and ghf move by a constant: p_rgh = p - rho gh follows without
    // re-evaluating the frame's potential
    #include "surfacePotentialShift.H"
    const dimensionedScalar shift("ghShift", gh.dimensions(), ghShift);
    gh -= shift;
    ghf -= shift;
    p_rgh += rho*shift;
    Info<< "Free surface potential ghRef = " << surfaceRef.ghRef()
        << " m2/s2" << endl;
}
