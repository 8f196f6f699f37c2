"""The ensemble spread (analysis/ensemble.py): statistics of a metric over groups of runs and the
difference of the groups' means against its standard error, on runs with known series."""
import math
import os

import pytest

import ensemble as E


def _run(path, rise):
    """A run whose mean water temperature rises linearly: 300 + rise · t* (t* = 2t)."""
    os.makedirs(path)
    with open(os.path.join(path, "series.csv"), "w") as fh:
        fh.write("t,t_star,t_mean\n")
        for k in range(11):
            t = 0.1 * k
            fh.write(f"{t},{2 * t},{300 + rise * 2 * t}\n")
    return str(path)


def test_group_statistics_and_the_difference_of_means(tmp_path):
    a = [_run(tmp_path / f"a{k}", r) for k, r in enumerate([1.0, 2.0, 3.0])]
    b = [_run(tmp_path / f"b{k}", r) for k, r in enumerate([2.0, 3.0, 4.0])]
    r = E.ensemble("dam_break_cylinder", "t_mean", [1.0, 2.0], [["A"] + a, ["B"] + b])
    sa, sb = r["groups"][0]["stats"]["1.0"], r["groups"][1]["stats"]["1.0"]
    # at t* = 1 the rises are 1, 2, 3 and 2, 3, 4 K; at t* = 2 twice those
    assert (sa["mean"], sa["std"], sa["min"], sa["max"], sa["n"]) == pytest.approx((2.0, 1.0, 1.0, 3.0, 3))
    assert sb["mean"] == pytest.approx(3.0)
    d = r["groups"][1]["against_first"]["1.0"]
    assert d["difference"] == pytest.approx(1.0)
    assert d["relative"] == pytest.approx(0.5)
    assert d["t"] == pytest.approx(1.0 / math.sqrt(2.0 / 3.0))
    assert r["groups"][1]["against_first"]["2.0"]["relative"] == pytest.approx(0.5)
    # a single run against the ensemble: its difference over the first group's spread
    one = E.ensemble("dam_break_cylinder", "t_mean", [1.0], [["A"] + a, ["one", _run(tmp_path / "c", 4.0)]])
    assert one["groups"][1]["against_first"]["1.0"]["t"] == pytest.approx(2.0 / math.sqrt(1.0 / 3.0 + 1.0))
    md = E.markdown(r)
    assert "+50.0% (+1.2)" in md and "100.0%" in md  # spread (3 − 1)/2 of group A


def test_bad_arguments_are_named(tmp_path):
    run = _run(tmp_path / "a", 1.0)
    with pytest.raises(SystemExit, match="no metric 'nu'"):
        E.ensemble("dam_break_cylinder", "nu", [1.0], [["A", run]])
    with pytest.raises(SystemExit, match="unknown scene"):
        E.ensemble("no_such_scene", "t_mean", [1.0], [["A", run]])
    with pytest.raises(SystemExit, match="no run directory"):
        E.ensemble("dam_break_cylinder", "t_mean", [1.0], [["A", str(tmp_path / "missing")]])


def test_health_of_a_run(tmp_path):
    """A series with known energies and densities: the largest elastic energy and density
    deviation, the samples beyond ±5%, the mechanical energy's largest rise over its first
    value; a series without the columns has none."""
    path = tmp_path / "h"
    os.makedirs(path)
    with open(path / "series.csv", "w") as fh:
        fh.write("t,t_star,t_mean,kinetic_energy,potential_energy,elastic_energy,max_density_deviation,max_speed\n")
        for t, k, p, el, d in [(0.0, 0.0, 100.0, 0.0, 0.0), (0.1, 10.0, 95.0, 1.0, 0.06),
                               (0.2, 20.0, 92.0, 0.5, 0.02), (0.3, 5.0, 90.0, 2.0, 0.07)]:
            fh.write(f"{t},{2 * t},300,{k},{p},{el},{d},1\n")
    h = E.health(str(path))
    assert h["max_elastic_energy"] == pytest.approx(2.0)
    assert h["max_density_deviation"] == pytest.approx(0.07)
    assert h["samples_outside_band"] == 2
    assert h["max_energy_rise"] == pytest.approx(0.125)  # 112.5 at t = 0.2 against 100
    assert E.health(_run(tmp_path / "plain", 1.0)) is None
    r = E.ensemble("dam_break_cylinder", "t_mean", [0.2], [["A", str(path)]])
    assert "| A | 2 | 7.0% | 2 | 0.12 |" in E.markdown(r)
