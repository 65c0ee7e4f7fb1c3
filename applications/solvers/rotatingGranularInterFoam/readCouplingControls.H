/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Description
    consistentMaxRatio (PIMPLE, optional, re-read every time step; used by
    pEqn.H with consistent yes): the largest rAtU/rAU, the factor by which
    SIMPLEC may strengthen the pressure's action over interFoam's rAU.
    A number >= 1 (default 1e4). pimpleFoam's fixed 10 undoes only a
    tenth of a granular bed's viscous diagonal, where A/(rho/dt) reaches
    1e3 to 1e5; 1 gives interFoam's coupling.
\*---------------------------------------------------------------------------*/

{
    const dictionary& pimpleDict = pimple.dict();

    consistentMaxRatio =
        pimpleDict.lookupOrDefault<scalar>
        (
            "consistentMaxRatio",
            consistentMaxRatioDefault
        );

    if (!(consistentMaxRatio >= 1) || !std::isfinite(consistentMaxRatio))
    {
        FatalIOErrorInFunction(pimpleDict)
            << "Entry 'consistentMaxRatio' in " << pimpleDict.name()
            << " is " << consistentMaxRatio << ": the largest rAtU/rAU of"
            << " the consistent (SIMPLEC) coupling, allowed range: a number"
            << " >= 1 (default " << consistentMaxRatioDefault << ")" << nl
            << exit(FatalIOError);
    }
}
