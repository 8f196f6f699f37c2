import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ANALYSIS = os.path.dirname(HERE)
# the analysis scripts and the dam-break twins' scripts (openfoam_ref/dam_break_cylinder), imported
# by name in the tests
TWINS = os.path.join(os.path.dirname(ANALYSIS), "openfoam_ref", "dam_break_cylinder")
for p in (ANALYSIS, TWINS):
    if p not in sys.path:
        sys.path.insert(0, p)
