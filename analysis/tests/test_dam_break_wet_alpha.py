"""The wet threshold A of the dam-break twins (dam_break_case.py, run_dam_break.py --wet-alpha,
wet_table.py): the default case is the A = 0.5 one (the interface), another A changes exactly the
heated faces' fraction and the water route's diffusivity scale (rho_w - rho_a) kappa / A."""
import csv
import os
import subprocess
import sys

import pytest

import dam_break_case as dbc  # the twins' scripts, on the path by conftest.py
import wet_table
from conftest import TWINS as CASE_DIR


def _files(d):
    out = {}
    for root, _, names in os.walk(d):
        for n in names:
            p = os.path.join(root, n)
            if n != "case_info.json":
                out[os.path.relpath(p, d)] = open(p).read().splitlines()
    return out


def _case(tmp_path, name, scene="cylinder", **kw):
    d = tmp_path / name
    dbc.write_case(str(d), scene, dbc.mesh_spacing(scene, "coarse"), **kw)
    return _files(str(d))


@pytest.mark.parametrize("scene", ["cylinder", "strip_surge"])
def test_default_is_a_0_5_and_another_a_changes_only_the_wet_lines(tmp_path, scene):
    default = _case(tmp_path, "default", scene)
    assert dbc.WET_ALPHA == 0.5
    assert _case(tmp_path, "a05", scene, wet_alpha=0.5) == default
    other = _case(tmp_path, "a099", scene, wet_alpha=0.99)
    assert sorted(other) == sorted(default)
    changed = {}
    for f in default:
        assert len(other[f]) == len(default[f]), f
        for a, b in zip(default[f], other[f]):
            if a != b:
                changed.setdefault(f, []).append((a.strip(), b.strip()))
    frac = [('fractionExpr "pos(alpha.water - 0.5)";', 'fractionExpr "pos(alpha.water - 0.99)";')]
    # every transported field's heated patch: theta = 1 where alpha > A
    for f in dbc.TRANSPORTED:
        assert changed.pop(os.path.join("0.orig", f)) == frac * len(dbc.heated_patches(scene))
    # D' = (rho_w - rho_a) kappa min(1, alpha/A): the scale of alpha before the limit
    ctl = changed.pop(os.path.join("system", "controlDict"))
    assert changed == {}
    assert [a for a, b in ctl if a.startswith("scale")] == ["scale           %.10g;"
                                                            % ((dbc.RHO_W - dbc.RHO_A) * dbc.KAPPA / 0.5)]
    assert [b for a, b in ctl if b.startswith("scale")] == ["scale           %.10g;"
                                                            % ((dbc.RHO_W - dbc.RHO_A) * dbc.KAPPA / 0.99)]
    assert all(a.startswith(("scale", "//")) for a, _ in ctl), ctl


@pytest.mark.parametrize("a", [0.0, 1.0, -0.1, 1.5])
def test_wet_alpha_outside_0_1_is_refused(tmp_path, a):
    with pytest.raises(ValueError, match="--wet-alpha"):
        dbc.write_case(str(tmp_path / "x"), "cylinder", 0.05, wet_alpha=a)


def test_run_script_refuses_wet_alpha_without_heat_and_out_of_range(tmp_path):
    run = [sys.executable, os.path.join(CASE_DIR, "run_dam_break.py"), "--mesh", "smoke"]
    env = dict(os.environ, OF_WORK_ROOT=str(tmp_path / "w"), OF_RESULTS_ROOT=str(tmp_path / "r"))
    for args, msg in ((["--case", "dam_break", "--wet-alpha", "0.5"], "has no heated patches"),
                      (["--case", "dam_break_cylinder", "--wet-alpha", "1"], "must lie in (0, 1)")):
        p = subprocess.run(run + args, env=env, capture_output=True, text=True)
        assert p.returncode == 2 and msg in p.stderr, p.stderr
    assert not (tmp_path / "w").exists()


def test_sph_row_interpolates_in_t_star_and_closes_the_balance(tmp_path):
    # t_mean = 300 + 10 t*, q constant 2 W/m: heat_supplied = 2 t; rows every 0.1 s
    p = tmp_path / "series.csv"
    ts = [0.1 * i for i in range(24)]
    with open(p, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "t_star", "t_mean", "heat_supplied", "heat_content"])
        for t in ts:
            s = dbc.tstar_of_t(t)
            w.writerow([t, s, 300 + 10 * s, 2 * t, 2 * t * (1 + 1e-3)])
    rise, q, err = wet_table.sph_row(str(p))
    assert rise == pytest.approx([10 * s for s in wet_table.T_STARS], rel=1e-12)
    assert q == pytest.approx(2.0, rel=1e-12)
    assert err == pytest.approx(1e-3, rel=1e-9)


def test_body_wet_fractions_count_the_patch_cells_above_each_alpha(tmp_path):
    # 4 cells; faces 0-3 on `walls`, faces 4, 5 on `body0` with cells 0 and 2
    case = tmp_path / "case"
    (case / "constant" / "polyMesh").mkdir(parents=True)
    (case / "constant" / "polyMesh" / "boundary").write_text(
        "2\n(\n    walls\n    {\n        type wall;\n        nFaces 4;\n        startFace 0;\n    }\n"
        "    body0\n    {\n        type wall;\n        nFaces 2;\n        startFace 4;\n    }\n)\n")
    (case / "constant" / "polyMesh" / "owner").write_text("6\n(\n0\n1\n2\n3\n0\n2\n)\n")
    (case / "0").mkdir()
    (case / "0" / "C").write_text("internalField nonuniform List<vector> 4\n(\n(0 0 0)\n(1 0 0)\n"
                                  "(2 0 0)\n(3 0 0)\n)\n;\n")
    (case / "0" / "alpha.water").write_text("internalField uniform 0;\n")
    (case / "0.5").mkdir()
    (case / "0.5" / "alpha.water").write_text(
        "internalField nonuniform List<scalar> 4\n(\n1\n0.9\n0.3\n0\n)\n;\n")
    out = tmp_path / "body_wet.csv"
    wet_table.body_wet_fractions(str(case), str(out))
    rows = list(csv.DictReader(open(out)))
    assert list(rows[0]) == ["t", "t_star", "wet_0.99", "wet_0.5", "wet_0.1", "wet_0.01", "alpha_mean"]
    assert [float(rows[0][k]) for k in list(rows[0])[2:]] == [0, 0, 0, 0, 0]
    assert float(rows[1]["t_star"]) == pytest.approx(dbc.tstar_of_t(0.5))
    assert [float(rows[1][k]) for k in list(rows[1])[2:]] == [0.5, 0.5, 1.0, 1.0, pytest.approx(0.65)]


def test_window_mean_and_the_uptake_per_wetted_metre(tmp_path, capsys):
    # rows at t* = 0, 0.5, ..., 9: share = t*/10 (time mean over [lo, hi] = (lo + hi)/20),
    # heat_content = 1e8 t (J/m)
    rows = [{"t": dbc.t_of_tstar(0.5 * k), "t_star": 0.5 * k, "share": 0.05 * k,
             "heat_content": 1e8 * dbc.t_of_tstar(0.5 * k)} for k in range(19)]
    assert abs(wet_table.window_mean(rows, "share", 2.43, 4.04) - (2.43 + 4.04) / 20) < 1e-12
    assert wet_table.window_mean(rows, "share", 8.0, 9.5) is None
    assert abs(wet_table._at(rows, "heat_content", 4.04) - 1e8 * dbc.t_of_tstar(4.04)) < 1e-4
    # a repo with one SPH run: q = 100 MW/m over the wetted share of the perimeter
    d = tmp_path / "results" / "dam_break_cylinder_isothermal_dx0.01"
    d.mkdir(parents=True)
    for name, cols in (("series.csv", ["t", "t_star", "heat_content"]),
                       ("near_wall.csv", ["t", "t_star", "wet_share"])):
        with open(d / name, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(cols)
            for r in rows:
                w.writerow([r["t"], r["t_star"], r["heat_content"] if "heat" in cols[2] else 0.5])
    wet_table.wetted_length_table(str(tmp_path), {})
    line = [x for x in capsys.readouterr().out.splitlines() if x.startswith("| SPH")][0]
    per_metre = 100.0 / (2.0 * 3.141592653589793 * dbc.R_CYL * 0.5)
    assert line.split(" | ")[1] == "0.50, %.0f" % per_metre
