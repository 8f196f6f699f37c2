"""dam_break_front with OpenFOAM reference folders next to SPH runs, on synthetic inputs."""
import json
import os

import numpy as np
import pytest

import dam_break_front as dbf

A, G = 0.146, 9.81
SCALE = np.sqrt(2 * G / A)
REF_CSV = "# synthetic\nseries,T,Z\ns,1.0,1.5\ns,2.0,2.0\ns,5.0,4.0\n"


def _front(z_of_T, t_end_T=3.0):
    t = np.linspace(0.0, t_end_T / SCALE, 61)
    return t, A * z_of_T(t * SCALE)


def _write(d, t, x, meta_name, meta):
    d.mkdir(parents=True)
    rows = ["t,t_star,front_x"] + [f"{a:.17g},{a * SCALE:.17g},{b:.17g}" for a, b in zip(t, x)]
    (d / "series.csv").write_text("\n".join(rows) + "\n")
    (d / meta_name).write_text(json.dumps(meta))


def _inputs(tmp_path):
    """OpenFOAM meshes Z = 1 + 0.6 T (coarse) and 1 + 0.5 T (medium), SPH Z = 1.1 + 0.5 T."""
    of = tmp_path / "of"
    _write(of / "coarse", *_front(lambda T: 1 + 0.6 * T), "metrics.json", {"a_over_h": 20.0})
    _write(of / "medium", *_front(lambda T: 1 + 0.5 * T), "metrics.json", {"a_over_h": 40.0})
    sph = tmp_path / "sph"
    _write(sph, *_front(lambda T: 1.1 + 0.5 * T), "summary.json", {"dx": A / 40})
    ref = tmp_path / "ref.csv"
    ref.write_text(REF_CSV)
    return of, sph, ref


def test_parent_folder_stands_for_its_meshes_in_order(tmp_path):
    of, _, _ = _inputs(tmp_path)
    assert dbf.openfoam_dirs(str(of)) == [str(of / "coarse"), str(of / "medium")]
    assert dbf.openfoam_dirs(str(of / "medium")) == [str(of / "medium")]
    assert dbf.openfoam_label(str(of / "coarse")) == "OpenFOAM a/h = 20"


def test_table_has_openfoam_columns_errors_and_sph_minus_finest_mesh(tmp_path, capsys):
    of, sph, ref = _inputs(tmp_path)
    assert dbf.main([str(sph), "--openfoam", str(of), "--reference", str(ref)]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[0] == ("| series | T | Z exp. | OpenFOAM a/h = 20 | OpenFOAM a/h = 40 | a/Δx = 40 "
                        "| Δ a/Δx = 40 |")
    # T = 1: Z = 1.6, 1.5, 1.6 against 1.5; SPH − finest OpenFOAM mesh = +0.1
    assert "| s | 1.00 | 1.500 | 1.600 (+6.7%) | 1.500 (+0.0%) | 1.600 (+6.7%) | +0.100 |" in lines
    # T = 5 is after every run's end: left out
    assert not any(l.startswith("| s | 5.00") for l in lines)
    assert "Δ X = Z of X − Z of OpenFOAM a/h = 40." in lines
    assert "OpenFOAM a/h = 40: largest |Z/Z_exp − 1| for 1.0 ≤ T ≤ 3.0: 0.0%" in lines
    assert "a/Δx = 40: largest |Z/Z_exp − 1| for 1.0 ≤ T ≤ 3.0: 6.7%" in lines
    # the mesh change coarse → medium at T = 2: 2.0 − 2.2
    assert "s T = 2.00: changes between OpenFOAM meshes -0.200" in lines
    assert not any("changes between resolutions" in l for l in lines)  # one SPH run only


def test_openfoam_alone_and_missing_folders(tmp_path, capsys):
    of, _, ref = _inputs(tmp_path)
    assert dbf.main(["--openfoam", str(of / "coarse"), "--reference", str(ref)]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0] == "| series | T | Z exp. | OpenFOAM a/h = 20 |"
    assert dbf.main(["--openfoam", str(tmp_path / "nothing"), "--reference", str(ref)]) == 2


def test_resolution_changes_skips_undefined_times():
    tab = {"labels": ["a", "b", "c"],
           "rows": [("s", 1.0, 1.0, [1.0, 1.2, 1.25]), ("s", 2.0, 2.0, [2.0, np.nan, 2.1])]}
    ch = dbf.resolution_changes(tab, [1, 2])
    assert len(ch) == 1 and ch[0][:2] == ("s", 1.0) and np.allclose(ch[0][2], [0.05])
    assert dbf.resolution_changes(tab, [0]) == []


def test_committed_plain_references_are_readable():
    """Whatever plain dam-break references are committed parse and carry the contract's keys."""
    root = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                        "openfoam_ref", "results", "dam_break")
    dirs = dbf.openfoam_dirs(root) if os.path.isdir(root) else []
    if not dirs:
        pytest.skip("no plain dam-break references committed yet")
    for d in dirs:
        t, x = dbf.load_front(d)
        assert len(t) == len(x) > 1 and t[0] == 0.0
        m = dbf.read_metrics(d)
        for k in ("mesh", "cells", "a_over_h", "execution_time_s", "clock_time_s", "solver",
                  "front_band_m"):
            assert k in m, (d, k)
