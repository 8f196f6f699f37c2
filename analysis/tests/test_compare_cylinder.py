"""compare_cylinder.py end to end on synthetic SPH runs and references with known answers."""
import json
import os

import numpy as np
import pytest

import common
import compare_cylinder
import synthetic

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
COMMITTED_REF = os.path.join(REPO, "openfoam_ref", "results", "heated_cylinder")


def test_synthetic_run_has_the_sph_layout(tmp_path):
    m = synthetic.write_sph_cylinder_run(str(tmp_path), st=0.2, cl_amp=0.3)
    s = common.read_summary(str(tmp_path))
    for key in ("case", "dx", "particles", "steps", "t_end", "wall_seconds",
                "particle_steps_per_second", "threads", "metrics"):
        assert key in s
    series = common.read_series(str(tmp_path))
    for col in ("t", "cd", "cl", "nu_mean", "fx_0", "fy_0", "q_0", "kinetic_energy", "mass"):
        assert col in series
    # the signals carry the metrics they claim
    t, cl = series["t"], series["cl"]
    assert common.strouhal(t, cl, t_min=30) == pytest.approx(m["strouhal"], rel=2e-3)
    assert common.amplitude(t, cl, t_min=30) == pytest.approx(m["cl_amplitude"], rel=2e-3)
    th, nu = common.read_nu_local(str(tmp_path))
    assert th[0] == 0 and th[-1] == 180 and nu[0] > nu[-1] > nu[len(nu) // 2] * 0.5


def test_compare_end_to_end_known_errors(tmp_path):
    ref_root = tmp_path / "ref"
    for mesh, cd in (("coarse", 1.52), ("medium", 1.49), ("fine", 1.48)):
        synthetic.write_reference_cylinder(str(ref_root / "re100" / mesh), cd=cd, st=0.18,
                                           cl_amp=0.36, nu=5.3, mesh=mesh)
    sph = tmp_path / "sph_dx0.02"
    # SPH: Cd +5 %, St -5 %, Cl amplitude +10 %, Nu -2 % relative to the fine reference
    synthetic.write_sph_cylinder_run(str(sph), cd=1.48 * 1.05, st=0.18 * 0.95, cl_amp=0.36 * 1.1,
                                     nu=5.3 * 0.98)
    out = tmp_path / "out"
    rc = compare_cylinder.main([str(sph), "--ref", str(ref_root), "--re", "100", "--out", str(out)])
    assert rc == 0
    for f in ("comparison.md", "comparison.json", "cd_cl.png", "nu_local.png"):
        assert (out / f).stat().st_size > 0, f
    res = json.loads((out / "comparison.json").read_text())
    assert res["reference"] == "OpenFOAM fine"
    q = res["quantities"]
    label = next(iter(q["cd_mean"]["sph"]))

    def err(name):
        return q[name]["sph"][label]["rel_error_vs_openfoam"]

    assert err("cd_mean") == pytest.approx(0.05, abs=1e-9)
    assert err("strouhal") == pytest.approx(-0.05, abs=1e-9)
    assert err("cl_amplitude") == pytest.approx(0.10, abs=1e-9)
    assert err("nu_mean") == pytest.approx(-0.02, abs=1e-9)
    # the reference's own mesh change, medium -> fine
    assert q["cd_mean"]["reference_mesh_change"] == pytest.approx(1.48 / 1.49 - 1)
    # literature: St 0.171 lies above 0.164-0.167
    assert q["strouhal"]["sph"][label]["rel_error_vs_literature"] == pytest.approx(0.171 / 0.167 - 1)
    # Nu(theta): same shape f, scaled by 0.98 -> rms distance 0.02 rms(f), relative to mean(f):
    # f = 1 + 0.55 cos + 0.25 cos 2 on [0, 180]: mean 1, mean square 1 + 0.55^2/2 + 0.25^2/2
    d = res["nu_local"][label]
    assert d["rel_rms"] == pytest.approx(0.02 * np.sqrt(1 + 0.55 ** 2 / 2 + 0.25 ** 2 / 2), rel=2e-3)
    assert d["mean"] < 0
    md = (out / "comparison.md").read_text()
    assert "+5.0%" in md and "-5.0%" in md and "OpenFOAM fine" in md
    # the cost row of the run, from its summary.json
    s = common.read_summary(str(sph))
    assert f"| {label} | {1 / s['dx']:.0f} | {s['particles']} | rest, t = 0 | {s['steps']} |" in md
    assert f"{s['particle_steps_per_second']:.3g} |" in md
    assert "recirculation" not in md.lower() or "L/D" not in md


def test_compare_fills_missing_metrics_from_the_series(tmp_path):
    ref_root = tmp_path / "ref"
    synthetic.write_reference_cylinder(str(ref_root / "re100" / "fine"), cd=1.45, st=0.17,
                                       cl_amp=0.34, nu=5.2)
    sph = tmp_path / "sph"
    synthetic.write_sph_cylinder_run(str(sph), cd=1.45, st=0.17, cl_amp=0.34, nu=5.2,
                                     write_metrics=False, t_end=80.0)
    out = tmp_path / "out"
    compare_cylinder.main([str(sph), "--ref", str(ref_root), "--out", str(out), "--no-plots"])
    res = json.loads((out / "comparison.json").read_text())
    for name, tol in (("cd_mean", 2e-3), ("strouhal", 5e-3), ("cl_amplitude", 5e-3),
                      ("nu_mean", 2e-3)):
        e = next(iter(res["quantities"][name]["sph"].values()))
        assert e["computed_from_series"], name
        assert abs(e["rel_error_vs_openfoam"]) < tol, (name, e)


def test_compare_steady_case_with_recirculation_length(tmp_path):
    ref_root = tmp_path / "ref"
    synthetic.write_reference_cylinder(str(ref_root / "re40" / "fine"), cd=1.77, nu=3.4,
                                       recirculation_length=2.0, steady=True)
    sph = tmp_path / "sph"
    synthetic.write_sph_cylinder_run(str(sph), cd=1.80, cl_amp=0.0, nu=3.3, st=0.0)
    with open(sph / "summary.json") as fh:
        s = json.load(fh)
    s["metrics"].update(strouhal=None, cl_amplitude=0.0, recirculation_length=2.1)
    with open(sph / "summary.json", "w") as fh:
        json.dump(s, fh)
    out = tmp_path / "out"
    compare_cylinder.main([str(sph), "--ref", str(ref_root), "--re", "40", "--out", str(out)])
    res = json.loads((out / "comparison.json").read_text())
    e = next(iter(res["quantities"]["recirculation_length"]["sph"].values()))
    assert e["rel_error_vs_openfoam"] == pytest.approx(0.05)
    assert (out / "cd_cl.png").exists()


@pytest.mark.skipif(not any(os.path.exists(os.path.join(COMMITTED_REF, "re100", m, "metrics.json"))
                            for m in ("coarse", "medium", "fine")),
                    reason="no committed OpenFOAM reference for Re = 100 yet")
def test_compare_against_the_committed_reference(tmp_path):
    sph = tmp_path / "sph"
    synthetic.write_sph_cylinder_run(str(sph), t_end=60.0)
    out = tmp_path / "out"
    assert compare_cylinder.main([str(sph), "--re", "100", "--out", str(out)]) == 0
    res = json.loads((out / "comparison.json").read_text())
    assert res["reference"].startswith("OpenFOAM ")
    e = next(iter(res["quantities"]["cd_mean"]["sph"].values()))
    assert np.isfinite(e["rel_error_vs_openfoam"])


def test_recirculation_length_from_a_synthetic_frame():
    # u on the centre line: reversed between the rear (x = 0.5) and x = 2.0, positive after
    dx = 0.05
    xs = np.arange(-3.0, 8.0, dx) + 0.5 * dx
    ys = np.arange(-1.0, 1.0, dx) + 0.5 * dx
    x, y = [a.ravel() for a in np.meshgrid(xs, ys)]
    keep = np.hypot(x, y) > 0.5
    x, y = x[keep], y[keep]
    u = np.tanh(x - 2.0)  # zero at x = 2: L/D = 1.5
    frame = {"x": x, "y": y, "vx": u, "fluid": np.ones(len(x), bool)}
    cx, cu = compare_cylinder.centreline_u(frame, dx)
    assert cx[0] > 0.5 and np.all(np.diff(cx) > 0)
    lr = compare_cylinder.recirculation_length(list(cx), list(cu))
    assert abs(lr - 1.5) < 0.01 * 1.5
    # no reversed flow: 0
    frame["vx"] = np.ones(len(x))
    cx, cu = compare_cylinder.centreline_u(frame, dx)
    assert compare_cylinder.recirculation_length(list(cx), list(cu)) == 0.0


def test_body_from_the_case(tmp_path):
    (tmp_path / "case.toml").write_text('[[body]]\nshape = "circle"\ncenter = [6.0, 5.0]\ndiameter = 1.0\n')
    case = compare_cylinder.plot_frames.read_case(str(tmp_path))
    assert compare_cylinder.body_of(case) == (6.0, 5.0, 1.0)
    assert compare_cylinder.body_of(compare_cylinder.plot_frames.read_case(str(tmp_path / "none"))) == (0.0, 0.0, 1.0)


def test_pressure_noise_next_to_the_cylinder():
    # particles on a lattice around a cylinder D = 1 at (0, 0); Cp = p / q with q = 2
    dx = 1.0 / 30
    g = np.arange(-1.5, 1.5, dx) + 0.5 * dx
    x, y = [a.ravel() for a in np.meshgrid(g, g)]
    i, j = np.rint((x + 1.5) / dx - 0.5).astype(int), np.rint((y + 1.5) / dx - 0.5).astype(int)
    keep = np.hypot(x, y) > 0.5
    x, y, i, j = x[keep], y[keep], i[keep], j[keep]
    q = 2.0
    smooth = q * (1.0 - 4.0 * y * y / (x * x + y * y))   # potential-flow-like Cp on the surface
    frame = {"x": x, "y": y, "fluid": np.ones(len(x), bool), "pressure": smooth}
    res = compare_cylinder.pressure_noise(frame, 0.0, 0.0, 1.0, dx, q)
    # the band 0.5 < r < 1.0 holds (pi (1 - 0.25)) / dx^2 particles; the smooth field leaves
    # a residual of order dx^2 (its curvature; the particles next to the surface see it one-sided)
    assert len(res) == pytest.approx(np.pi * 0.75 / dx ** 2, rel=0.05)
    assert np.sqrt(np.mean(res ** 2)) < 0.01
    eps = 0.1
    frame["pressure"] = smooth + q * eps * (-1.0) ** (i + j)
    res = compare_cylinder.pressure_noise(frame, 0.0, 0.0, 1.0, dx, q)
    assert np.sqrt(np.mean(res ** 2)) == pytest.approx(eps, rel=0.05)


def test_open_balance_over_the_window():
    t = np.linspace(0.0, 10.0, 101)
    series = {"t": t, "mass_in": 2.0 * t, "mass_out": 2.0 * t - 0.01 * np.maximum(t - 5.0, 0.0),
              "n_fluid": np.where(t > 7.0, 1010.0, 1000.0), "max_density_deviation": 0.003 + 0.0 * t}
    b = compare_cylinder.open_balance(series, 5.0)
    assert b["t0"] == pytest.approx(5.0)
    assert b["mass_in"] == pytest.approx(10.0) and b["mass_out"] == pytest.approx(9.95)
    # counts 1000 (t = 5..7, 21 rows) and 1010 (30 rows)
    mean = (21 * 1000.0 + 30 * 1010.0) / 51
    assert b["count_deviation"] == pytest.approx((mean - 1000.0) / mean)
    assert b["max_density_deviation"] == pytest.approx(0.003)
    assert compare_cylinder.open_balance(series, 11.0) is None


def test_compare_shows_the_parts_of_cd(tmp_path):
    # the reference's forces function object and the SPH run's summary both split Cd
    ref_root = tmp_path / "ref"
    fine = ref_root / "re100" / "fine"
    synthetic.write_reference_cylinder(str(fine), cd=1.48, st=0.18, cl_amp=0.36, nu=5.3)
    m = json.loads((fine / "metrics.json").read_text())
    m.update(cd_pressure_mean=1.0, cd_viscous_mean=0.48)
    (fine / "metrics.json").write_text(json.dumps(m))
    sph = tmp_path / "sph"
    synthetic.write_sph_cylinder_run(str(sph), cd=1.48, st=0.18, cl_amp=0.36, nu=5.3)
    s = json.loads((sph / "summary.json").read_text())
    s["metrics"].update(cd_pressure_mean=1.05, cd_viscous_mean=0.48 * 0.9)
    (sph / "summary.json").write_text(json.dumps(s))
    out = tmp_path / "out"
    compare_cylinder.main([str(sph), "--ref", str(ref_root), "--out", str(out), "--no-plots"])
    q = json.loads((out / "comparison.json").read_text())["quantities"]
    e = lambda name: next(iter(q[name]["sph"].values()))["rel_error_vs_openfoam"]  # noqa: E731
    assert e("cd_pressure_mean") == pytest.approx(0.05, abs=1e-12)
    assert e("cd_viscous_mean") == pytest.approx(-0.10, abs=1e-12)
    md = (out / "comparison.md").read_text()
    assert "| mean Cd, pressure part |" in md and "| mean Cd, viscous part |" in md
