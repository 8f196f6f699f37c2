"""peer_dam_breaks: the left-wall height rule, the peer CSV reader and the table against a peer."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
import peer_dam_breaks as pdb  # noqa: E402


def test_left_height_is_the_highest_fluid_particle_within_the_band_plus_half_a_spacing():
    frame = {
        "x": np.array([0.01, 0.05, 0.2, 0.01]),
        "y": np.array([0.5, 0.9, 3.0, 2.0]),
        "fluid": np.array([True, True, True, False]),
    }
    # band x < 0.06 holds the first two fluid particles; the third is too far, the fourth is a
    # ghost
    assert pdb.left_height(frame, 0.02, 0.06) == 0.9 + 0.01


def test_left_depth_is_the_fluid_area_within_the_band_over_its_width():
    # a lattice of spacing 0.02 to y = 0.5 over 0 < x < 0.4, m/ρ = 0.02²; a ridge of one column
    # 0.3 higher on the wall; ghosts inside the band do not count; the band's edge at 0.2 lies on
    # a column's edge, and at 0.19 through the middle of one, which then counts by half
    d = 0.02
    x, y = np.meshgrid(np.arange(d / 2, 0.4, d), np.arange(d / 2, 0.5, d))
    x, y = x.ravel(), y.ravel()
    rx, ry = np.meshgrid([d / 2], np.arange(0.5 + d / 2, 0.8, d))
    x, y = np.concatenate([x, rx.ravel(), [-0.01]]), np.concatenate([y, ry.ravel(), [0.3]])
    n = len(x)
    frame = {"x": x, "y": y, "mass": np.full(n, 1000.0 * d * d), "density": np.full(n, 1000.0),
             "fluid": np.arange(n) < n - 1}
    assert pdb.left_depth(frame, d, 0.2) == pytest.approx(0.5 + 0.3 * d / 0.2, rel=1e-12)
    assert pdb.left_depth(frame, d, 0.19) == pytest.approx(0.5 + 0.3 * d / 0.19, rel=1e-12)
    assert pdb.left_height(frame, d, 0.078) == pytest.approx(0.8, abs=1e-12)


def test_peer_csv_and_relative_difference(tmp_path):
    csv = tmp_path / "peer.csv"
    csv.write_text("scheme,t,front_x,left_height,extra\nwcsph,0.4,2.0,1.5,9\nwcsph,0.6,3.0,1.0,9\n")
    peer = pdb.read_peer(str(csv))
    assert peer["wcsph"][1] == {"t": 0.6, "front_x": 3.0, "left_height": 1.0}
    assert pdb.peer_at(peer["wcsph"], 0.4, "left_height") == 1.5
    assert np.isnan(pdb.peer_at(peer["wcsph"], 0.8, "front_x"))
    run = {"run": "results/x", "dx": 0.03, "h_over_dx": 1.3, "status": "ok", "t_end": 1.0, "steps": 10,
           "max_wall_penetration_dx": 0.0, "max_density_deviation": 0.01, "max_density_deviation_t": 0.4,
           "max_mechanical_energy_rise_relative": 0.0, "mass_balance_error_relative": 0.0, "escaped_mass_relative": 0.0,
           "rows": [{"t": 0.4, "front_x": 2.2, "left_height": 1.5}, {"t": 0.6, "front_x": 2.7, "left_height": 1.1}]}
    md = pdb.markdown([run], [("peer wcsph", peer["wcsph"])])
    assert "| 0.4 | 2.2 | 2 | +10.0% |" in md
    assert "| 0.6 | 1.1 | 1 | +10.0% |" in md
    # every table row has the head's number of cells
    for block in md.split("\n\n"):
        lines = [l for l in block.splitlines() if l.startswith("|")]
        assert len({l.count("|") for l in lines}) <= 1, block


def test_vof_series_reader(tmp_path):
    d = tmp_path / "fine"
    d.mkdir()
    (d / "series.csv").write_text("t,t_star,front_x,front_x_any_height,left_height\n0,0,1,1,2\n0.4,1.7,2.37,2.4,1.44\n")
    rows = pdb.read_vof(str(d))
    assert rows[1] == {"t": 0.4, "front_x": 2.37, "left_height": 1.44}
    # a twin extracted with the mean depth
    (d / "series.csv").write_text("t,front_x,left_height,left_depth\n0.4,2.37,1.44,1.41\n")
    assert pdb.read_vof(str(d)) == [{"t": 0.4, "front_x": 2.37, "left_height": 1.44, "left_depth": 1.41}]


def test_band_misses_lists_the_samples_over_the_band_with_the_elastic_energy_against_its_median():
    s = {"t": np.array([0.0, 0.1, 0.2, 0.3, 0.4]),
         "max_density_deviation": np.array([0.0, 0.01, 0.07, 0.05, 0.051]),
         "elastic_energy": np.array([1.0, 2.0, 20.0, 2.0, 3.0]),
         "max_speed": np.array([0.0, 1.0, 4.0, 1.0, 2.0])}
    # 0.05 itself is inside the band; the median of the elastic energy is 2
    assert pdb.band_misses(s) == [
        {"t": 0.2, "deviation": 0.07, "elastic_over_median": 10.0, "max_speed": 4.0},
        {"t": 0.4, "deviation": 0.051, "elastic_over_median": 1.5, "max_speed": 2.0}]
    assert pdb.band_misses(s, band=0.1) == []
