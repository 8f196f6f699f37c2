"""A restart of the dam-break twins (run_dam_break.py): interFoam names its time directories with
as many digits as a write interval needs, and reads a restart's fields from the name its
controlDict's timePrecision gives; set_control raises timePrecision to the restart directory's."""
import os

import dam_break_case as dbc  # the twins' scripts, on the path by conftest.py
import run_dam_break as rdb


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


def _dat(path, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("# Time\tvalue\n")
        for t, v in rows:
            f.write("%.10g\t%.6e\n" % (t, v))


def test_function_object_rows_of_a_second_restart_from_the_same_time(tmp_path):
    """interFoam killed early in a segment and resumed from the same time directory writes
    <name>_<start>.dat beside <name>.dat: the resumed run's rows replace the killed run's."""
    import dam_break_post as post
    fo = tmp_path / "postProcessing" / "heatWaterIntegrals"
    _dat(str(fo / "0" / "volFieldValue.dat"), [(0.1, 1.0), (0.2, 2.0), (0.6, 6.0)])
    # the killed run: two steps past 0.6, then a kill
    _dat(str(fo / "0.6" / "volFieldValue.dat"), [(0.61, 6.1), (0.62, 99.0)])
    # the resumed run from 0.6 again
    _dat(str(fo / "0.6" / "volFieldValue_0.6.dat"), [(0.61, 6.1), (0.62, 6.2), (1.0, 10.0)])
    _dat(str(fo / "1" / "volFieldValue.dat"), [(1.1, 11.0)])
    rows = post.read_fo_dat(str(tmp_path), "heatWaterIntegrals")
    assert [r[0] for r in rows] == [0.1, 0.2, 0.6, 0.61, 0.62, 1.0, 1.1]
    assert [r[1][0] for r in rows] == [1.0, 2.0, 6.0, 6.1, 6.2, 10.0, 11.0]


def test_forces_moment_files_are_not_read_as_forces(tmp_path):
    import dam_break_post as post
    fo = tmp_path / "postProcessing" / "forces0" / "0"
    _dat(str(fo / "force.dat"), [(0.1, 1.0)])
    _dat(str(fo / "moment.dat"), [(0.1, -5.0)])
    _dat(str(tmp_path / "postProcessing" / "forces0" / "0.5" / "force.dat"), [(0.6, 2.0)])
    _dat(str(tmp_path / "postProcessing" / "forces0" / "0.5" / "moment_0.5.dat"), [(0.6, -7.0)])
    rows = post.read_fo_dat(str(tmp_path), "forces0")
    assert [(r[0], r[1][0]) for r in rows] == [(0.1, 1.0), (0.6, 2.0)]
