#!/usr/bin/env python3
"""How far a metric moves between runs that differ only by a perturbation far below the
solution's error: the run-to-run spread a single run's number carries.

    python3 analysis/ensemble.py --scene dam_break_cylinder --metric t_mean --at 2.43 4.04 \\
        --group "cfl 0.25" RUN RUN ... --group "cfl 0.75" RUN RUN ... --out DIR

Each group is a set of runs of one scheme (members made different by, e.g., `numerics.cfl` in
its fourth digit). Per group and sample: the mean, the sample standard deviation s, min and
max. Each later group against the first: the difference of the means, relative to the first
group's mean, and that difference over its standard error √(s₁²/n₁ + s₂²/n₂) (Welch's t: a
difference of a few standard errors or less is not resolved by the ensembles; a group of one
run, e.g. a committed single run, is given the first group's s). The metric is
read as the studies read it (`study.SCENES`). Each run's health over its whole series, where
its `series.csv` has the columns (min–max over a group's runs): the largest elastic energy,
the largest max |ρ/ρ0 − 1|, the samples outside ρ0 ± 5%, and the largest rise of the
mechanical energy (kinetic + potential + elastic) above its first value, relative to it.
Writes `ensemble.json` and `ensemble.md`.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
from typing import Dict, List

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)
import study  # noqa: E402
from common import read_series, relative_error  # noqa: E402
from peer_dam_breaks import band_misses  # noqa: E402

HEALTH_COLUMNS = ("kinetic_energy", "potential_energy", "elastic_energy", "max_density_deviation", "max_speed")


def group_stats(values: List[float]) -> Dict[str, float]:
    """mean, sample standard deviation (NaN for one member), min, max, n."""
    v = np.asarray(values, dtype=float)
    return {"n": int(v.size), "mean": float(v.mean()), "std": float(v.std(ddof=1)) if v.size > 1 else math.nan,
            "min": float(v.min()), "max": float(v.max())}


def against(first: Dict[str, float], other: Dict[str, float]) -> Dict[str, float]:
    """The difference of two groups' means, relative to the first's, and over its standard error."""
    diff = other["mean"] - first["mean"]
    # a single run has no spread of its own: it is taken to have the first group's
    s2 = other["std"] if other["n"] > 1 else first["std"]
    se = math.sqrt(first["std"] ** 2 / first["n"] + s2 ** 2 / other["n"])
    return {"difference": diff, "relative": relative_error(other["mean"], first["mean"]),
            "t": diff / se if se > 0 else math.nan}


def health(run: str):
    """A run's largest elastic energy, largest density deviation, samples outside the ±5% band
    and largest relative rise of the mechanical energy; None without the columns."""
    s = read_series(run)
    if any(c not in s for c in HEALTH_COLUMNS):
        return None
    e = s["kinetic_energy"] + s["potential_energy"] + s["elastic_energy"]
    return {"max_elastic_energy": float(s["elastic_energy"].max()),
            "max_density_deviation": float(s["max_density_deviation"].max()),
            "samples_outside_band": len(band_misses(s)),
            "max_energy_rise": float((e.max() - e[0]) / abs(e[0]))}


def ensemble(scene: str, metric: str, at: List[float], groups: List[List[str]]) -> dict:
    """groups: [[name, run, run, ...], ...] -> the table as a dict."""
    if scene not in study.SCENES:
        raise SystemExit(f"ensemble: unknown scene '{scene}' (known: {', '.join(sorted(study.SCENES))})")
    metrics = study.SCENES[scene]["metrics"]
    if metric not in metrics:
        raise SystemExit(f"ensemble: scene '{scene}' has no metric '{metric}' (it has: {', '.join(sorted(metrics))})")
    read = metrics[metric]["read"]
    out = {"scene": scene, "metric": metric, "label": study.LABELS.get(metric, metric), "at": list(at), "groups": []}
    for g in groups:
        if len(g) < 2:
            raise SystemExit(f"ensemble: group '{g[0] if g else ''}' names no run")
        name, runs = g[0], g[1:]
        for r in runs:
            if not os.path.isdir(r):
                raise SystemExit(f"ensemble: group '{name}': no run directory {r}")
        values = {str(a): [read(r, a) for r in runs] for a in at}
        out["groups"].append({"name": name, "runs": [os.path.relpath(r) for r in runs], "values": values,
                              "stats": {k: group_stats(v) for k, v in values.items()},
                              "health": [health(r) for r in runs]})
    first = out["groups"][0]
    for g in out["groups"][1:]:
        g["against_first"] = {k: against(first["stats"][k], g["stats"][k]) for k in g["stats"]}
    return out


def markdown(r: dict) -> str:
    lines = [f"{r['label']} ({r['scene']}): mean ± sample standard deviation (min–max) over each group's runs", ""]
    head = "| group | runs | " + " | ".join(f"{a}" for a in r["at"]) + " |"
    lines += [head, "|" + "---|" * (2 + len(r["at"]))]
    for g in r["groups"]:
        cells = []
        for a in r["at"]:
            s = g["stats"][str(a)]
            cells.append(f"{s['mean']:.4g}" if s["n"] == 1 else f"{s['mean']:.4g} ± {s['std']:.2g} ({s['min']:.4g}–{s['max']:.4g})")
        lines.append(f"| {g['name']} | {len(g['runs'])} | " + " | ".join(cells) + " |")
    if len(r["groups"]) > 1:
        first = r["groups"][0]["name"]
        lines += ["", f"Difference of the means against `{first}`, relative to its mean (difference over its standard error):", ""]
        lines += [head.replace("| runs ", ""), "|" + "---|" * (1 + len(r["at"]))]
        for g in r["groups"][1:]:
            cells = [f"{100 * g['against_first'][str(a)]['relative']:+.1f}% ({g['against_first'][str(a)]['t']:+.1f})"
                     for a in r["at"]]
            lines.append(f"| {g['name']} | " + " | ".join(cells) + " |")
    lines += ["", "Spread of each group, (max − min)/mean:", ""]
    lines += [head.replace("| runs ", ""), "|" + "---|" * (1 + len(r["at"]))]
    for g in (g for g in r["groups"] if len(g["runs"]) > 1):
        cells = [f"{100 * (g['stats'][str(a)]['max'] - g['stats'][str(a)]['min']) / g['stats'][str(a)]['mean']:.1f}%"
                 for a in r["at"]]
        lines.append(f"| {g['name']} | " + " | ".join(cells) + " |")
    rows = [(g["name"], g["health"]) for g in r["groups"] if g.get("health") and all(g["health"])]
    if rows:
        lines += ["", "Health of each group's runs over the whole series (min–max over the runs):", "",
                  "| group | max elastic energy | max abs(ρ/ρ0 − 1) | samples outside ±5% | mechanical energy rise |",
                  "|---|---|---|---|---|"]
        for name, hs in rows:
            def span(key, fmt):
                v = [h[key] for h in hs]
                lo, hi = fmt(min(v)), fmt(max(v))
                return lo if lo == hi else f"{lo}–{hi}"
            lines.append(f"| {name} | {span('max_elastic_energy', lambda x: f'{x:.3g}')} | "
                         f"{span('max_density_deviation', lambda x: f'{100 * x:.1f}%')} | "
                         f"{span('samples_outside_band', str)} | {span('max_energy_rise', lambda x: f'{x:.2g}')} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scene", required=True, help="a scene of analysis/study.py (SCENES)")
    ap.add_argument("--metric", required=True, help="one of the scene's metrics, e.g. t_mean")
    ap.add_argument("--at", type=float, nargs="+", required=True, help="sample times (in the metric's own time: t* for t_mean)")
    ap.add_argument("--group", nargs="+", action="append", required=True, metavar="NAME_THEN_RUNS",
                    help="a group's name, then its run directories; repeat for each group")
    ap.add_argument("--out", required=True, help="directory for ensemble.json and ensemble.md")
    a = ap.parse_args(argv)
    r = ensemble(a.scene, a.metric, a.at, a.group)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "ensemble.json"), "w") as fh:
        json.dump(r, fh, indent=1)
    md = markdown(r)
    with open(os.path.join(a.out, "ensemble.md"), "w") as fh:
        fh.write(md)
    print(md, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
