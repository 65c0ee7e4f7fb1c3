"""The validation of our drum against the thesis' chapter 4 (bin/drumValidation):
the plan and its sweeps (plan), the verdicts (verdicts), the flow structure
of one case (flow), the findings of the parts (findings) and the report
(report).

This file is part of rotatingGranularInterFoam, an add-on to OpenFOAM;
GPL-3.0-or-later.
"""
