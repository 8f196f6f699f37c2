"""The water column of the PySPH dam-break twin (dam_break_case.py, run_dam_break.py --column):
another column changes only the setFields box (and a/h in case_info.json); other scenes and a
column outside the tank are refused."""
import os
import subprocess
import sys

import pytest

import dam_break_case as dbc  # the twins' scripts, on the path by conftest.py
from conftest import TWINS as CASE_DIR
from test_dam_break_wet_alpha import _files


def _case(tmp_path, name, **kw):
    d = str(tmp_path / name)
    info = dbc.write_case(d, "pysph", dbc.mesh_spacing("pysph", "coarse"), **kw)
    return _files(d), info


def test_another_column_changes_only_the_set_fields_box(tmp_path):
    default, info = _case(tmp_path, "default")
    assert info["column"] == [1.0, 2.0] and info["a_over_h"] == pytest.approx(33.0)
    other, info = _case(tmp_path, "peer", column=(1.03, 2.03))
    assert info["column"] == [1.03, 2.03] and info["a_over_h"] == pytest.approx(1.03 * 33)
    assert sorted(other) == sorted(default)
    changed = {f: [(a.strip(), b.strip()) for a, b in zip(default[f], other[f]) if a != b]
               for f in default if default[f] != other[f]}
    assert changed == {os.path.join("system", "setFieldsDict"):
                       [("box (-1 -1 -1) (1 2 2);", "box (-1 -1 -1) (1.03 2.03 2);")]}


@pytest.mark.parametrize("scene,column,msg", [("cylinder", (1.0, 0.6), "only the PySPH"),
                                              ("pysph", (4.5, 2.0), "inside the 4 m x 4 m tank"),
                                              ("pysph", (1.0, 0.0), "inside the 4 m x 4 m tank")])
def test_a_column_elsewhere_or_outside_the_tank_is_refused(tmp_path, scene, column, msg):
    with pytest.raises(ValueError, match=msg):
        dbc.write_case(str(tmp_path / "x"), scene, 0.1, column=column)
    run = [sys.executable, os.path.join(CASE_DIR, "run_dam_break.py"), "--mesh", "smoke",
           "--case", "dam_break_pysph" if scene == "pysph" else "dam_break_cylinder",
           "--column"] + ["%g" % c for c in column]
    env = dict(os.environ, OF_WORK_ROOT=str(tmp_path / "w"), OF_RESULTS_ROOT=str(tmp_path / "r"))
    p = subprocess.run(run, env=env, capture_output=True, text=True)
    assert p.returncode == 2 and msg in p.stderr, p.stderr
    assert not (tmp_path / "w").exists()
