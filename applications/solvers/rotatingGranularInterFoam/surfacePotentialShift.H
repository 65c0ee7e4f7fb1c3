/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Description
    ghShift: the change of the free surface's potential since gh was last
    referenced (hydrostaticReference freeSurface; 0 otherwise). With
    buoyancyPotential cutLevel it is the interface cells' mean cut level,
    so that a level surface has the potential 0 exactly and the buoyancy
    flux vanishes at rest; otherwise the crossings' mean
    (freeSurfaceReference).
\*---------------------------------------------------------------------------*/

scalar ghShift = 0;
{
    scalar level = 0;
    if
    (
        surfaceRef.potentialAtSurface()
     && buoyancy.needsPointPotential()
     && buoyancy.meanCutLevel
        (
            gh,
            frame.potential(mesh.points(), runTime.value(), gPerp)
          - surfaceRef.ghRef(),
            level
        )
    )
    {
        ghShift = surfaceRef.shiftGhRef(level);
    }
    else
    {
        ghShift = surfaceRef.updateGhRef(gh);
    }
}
