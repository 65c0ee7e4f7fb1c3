/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Description
    The level of p and p_rgh in a closed domain: p = 0 on the free surface
    (PIMPLE pressureReference atmosphere, the default), or, as in interFoam
    and the thesis (referenceCell, or no surface in the domain),
    p = pRefValue in the reference cell.
\*---------------------------------------------------------------------------*/

if
(
    !surfaceRef.referencePressure(p, p_rgh)
 && p_rgh.needReference()
)
{
    p += dimensionedScalar
    (
        "p",
        p.dimensions(),
        pRefValue - getRefCellValue(p, pRefCell)
    );
    p_rgh = p - rho*gh;
}
