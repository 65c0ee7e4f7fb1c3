/*---------------------------------------------------------------------------*\
    rotatingGranularInterFoam, an add-on to OpenFOAM; GPL-3.0-or-later.

Description
    The pressure-velocity coupling's limit (pEqn.H), read and validated
    before the first time step.
\*---------------------------------------------------------------------------*/

const scalar consistentMaxRatioDefault = 1e4;
scalar consistentMaxRatio = consistentMaxRatioDefault;
#include "readCouplingControls.H"
