"""A restart of the dam-break twins (run_dam_break.py): interFoam names its time directories with
as many digits as a write interval needs, and reads a restart's fields from the name its
controlDict's timePrecision gives; set_control raises timePrecision to the restart directory's."""
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASE_DIR = os.path.join(REPO, "openfoam_ref", "dam_break_cylinder")
if CASE_DIR not in sys.path:
    sys.path.insert(0, CASE_DIR)
import dam_break_case as dbc  # noqa: E402
import run_dam_break as rdb  # noqa: E402


def _control(d):
    out = {}
    for line in open(os.path.join(d, "system", "controlDict")):
        parts = line.split()
        if len(parts) == 2 and parts[1].endswith(";"):
            out[parts[0]] = parts[1].rstrip(";")
    return out


def test_significant_digits_of_time_names():
    assert rdb.significant_digits("1.2992751458685") == 14
    assert rdb.significant_digits("0.06009625307") == 10
    assert rdb.significant_digits("0.5") == 1
    assert rdb.significant_digits("1e-05") == 1
    assert rdb.significant_digits("0") == 1


def test_restart_reads_the_directory_interfoam_wrote(tmp_path):
    d = str(tmp_path / "case")
    dbc.write_case(d, "cylinder", dbc.mesh_spacing("cylinder", "coarse"))
    start = int(_control(d)["timePrecision"])
    rdb.set_control(d, 1.0, 0.02)
    assert int(_control(d)["timePrecision"]) == start
    name = "1.2992751458685"
    rdb.set_control(d, 1.44, 0.02, name)
    c = _control(d)
    assert int(c["timePrecision"]) == 14
    # the name interFoam derives from the restart time at that precision is the directory's
    assert "%.*g" % (int(c["timePrecision"]), float(name)) == name
    assert float(c["endTime"]) == 1.44 and float(c["writeInterval"]) == 0.02
    # never lowered: a later restart from a shorter name keeps 14
    rdb.set_control(d, 1.6, 0.02, "1.5")
    assert int(_control(d)["timePrecision"]) == 14
