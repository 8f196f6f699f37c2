"""The peers' standard dam breaks (`dam_break_pysph`, `dam_break_sphinxsys`) side by side: per
SPH run its health over the whole run (deepest particle behind a wall, density excursion and
where it is worst, energy, mass with what left through open sides) and its surge front and
water height on the left wall at given times, against a peer's values (a CSV with columns
`scheme, t, front_x, left_height`) where given.

Front: the largest x of the fluid particles within one kernel support (2h) above the floor,
plus Δx/2 (as `diagnostics::front_x`). Left-wall height: the largest y of the fluid particles
within `--band` of the left wall (default 0.078 m, 2h of PySPH's Δx = 0.03, for every run
alike), plus Δx/2; from the frames, so the times must be frame times. Mean depth at the left
wall: the fluid's area Σ m/ρ within `--depth-band` of the wall (default 0.2 m = H/10; a
particle on its edge counts by the share of its width Δx inside) over the band's width, as
the interFoam twin's `left_depth` (α V over the band). Unlike the height, it does not read the
ridge a few spacings or cells wide that every solver forms on the wall at late times
(docs/validation.md, "Water at the left wall").

    python analysis/peer_dam_breaks.py RUN [RUN ...] [--peer CSV [--peer-scheme S]]
        [--vof openfoam_ref/results/dam_break_pysph/fine] [--times 0.4 0.6 0.8 1.0]
        [--out DIR]   # writes peer_dam_breaks.md and .json into DIR
    python analysis/peer_dam_breaks.py RUN [RUN ...] --health --out DIR   # the health table alone
"""
import argparse
import json
import os
import sys
from typing import Dict, List

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import read_case, read_frame, read_pvd, read_series, read_summary, repo_path  # noqa: E402


def case_numbers(run: str) -> Dict[str, float]:
    """dx and h of a run from its resolved case.toml."""
    n = read_case(run)["numerics"]
    return {"dx": float(n["dx"]), "h": float(n["h_over_dx"]) * float(n["dx"])}


def left_height(frame: Dict[str, np.ndarray], dx: float, band: float) -> float:
    """Largest y of the fluid within `band` of the left wall (x = 0), plus Δx/2."""
    f = frame["fluid"] & (frame["x"] < band)
    return float(frame["y"][f].max() + 0.5 * dx) if f.any() else float("nan")


def left_depth(frame: Dict[str, np.ndarray], dx: float, band: float) -> float:
    """Mean depth of the fluid within `band` of the left wall: Σ w_i m_i/ρ_i over `band`, w_i
    the share of the particle's width Δx, centred on it, that lies inside the band (a lattice
    column on the band's edge counts in part, as a cell of the twin cut there does)."""
    w = np.clip((band - frame["x"]) / dx + 0.5, 0.0, 1.0) * frame["fluid"]
    return float(np.sum(w * frame["mass"] / frame["density"]) / band)


KEYS = ("front_x", "left_height", "left_depth")
DENSITY_BAND = 0.05


def band_misses(s: Dict[str, np.ndarray], band: float = DENSITY_BAND) -> List[Dict[str, float]]:
    """The output samples whose max abs(ρ/ρ0 − 1) exceeds `band`, each with the elastic energy
    against its median over the run (a compression of the whole fluid, as at an impact, raises
    it many times; one stray particle does not) and the largest speed."""
    el = s["elastic_energy"]
    med = float(np.median(el))
    return [{"t": float(s["t"][k]), "deviation": float(s["max_density_deviation"][k]),
             "elastic_over_median": float(el[k] / med) if med > 0 else float("nan"),
             "max_speed": float(s["max_speed"][k])}
            for k in np.flatnonzero(s["max_density_deviation"] > band)]


def observables(run: str, times: List[float], band: float, depth_band: float = 0.2) -> Dict[str, object]:
    """Front, left-wall height and mean depth at `times`, and the run's health metrics."""
    num = case_numbers(run)
    s = read_series(run)
    frames = read_pvd(run) if times else []
    rows = []
    for t in times:
        k = int(np.argmin(np.abs(s["t"] - t)))
        front = float(s["front_x"][k]) if abs(s["t"][k] - t) < 1e-9 * max(1.0, t) else float("nan")
        match = [p for tf, p in frames if abs(tf - t) < 1e-9 * max(1.0, t)]
        frame = read_frame(match[0]) if match else None
        height = left_height(frame, num["dx"], band) if match else float("nan")
        depth = left_depth(frame, num["dx"], depth_band) if match else float("nan")
        rows.append({"t": t, "front_x": front, "left_height": height, "left_depth": depth})
    dev = s["max_density_deviation"]
    worst = int(np.argmax(dev))
    summ = read_summary(run)
    m = summ["metrics"]
    return {
        "run": repo_path(run),
        "dx": num["dx"],
        "h_over_dx": round(num["h"] / num["dx"], 6),
        "status": summ["status"],
        "t_end": summ["t_end"],
        "steps": summ["steps"],
        "max_wall_penetration_dx": m["max_wall_penetration_dx"],
        "max_density_deviation": float(dev[worst]),
        "max_density_deviation_t": float(s["t"][worst]),
        "density_band_misses": band_misses(s),
        # where (t, x, y), from runs whose summary records it
        "max_wall_penetration_at": m.get("max_wall_penetration_at"),
        "max_density_deviation_at": m.get("max_density_deviation_at"),
        "max_mechanical_energy_rise_relative": m["max_mechanical_energy_rise_relative"],
        "mass_balance_error_relative": m.get("mass_balance_error_relative", m["mass_change_relative"]),
        "escaped_mass_relative": m.get("escaped_mass", 0.0) / float(s["mass"][0]),
        "rows": rows,
    }


def read_peer(path: str) -> Dict[str, List[Dict[str, float]]]:
    """{scheme: [{t, front_x, left_height[, left_depth]}]} from a peer's CSV."""
    out: Dict[str, List[Dict[str, float]]] = {}
    with open(path) as fh:
        head = fh.readline().strip().split(",")
        for line in fh:
            c = dict(zip(head, line.strip().split(",")))
            out.setdefault(c["scheme"], []).append({k: float(c[k]) for k in ("t",) + KEYS if c.get(k, "") != ""})
    return out


def peer_at(peer_rows: List[Dict[str, float]], t: float, key: str) -> float:
    for r in peer_rows:
        if abs(r["t"] - t) < 1e-6:
            return r.get(key, float("nan"))
    return float("nan")


def read_vof(path: str) -> List[Dict[str, float]]:
    """[{t, front_x, left_height[, left_depth]}] of an interFoam twin's series.csv
    (openfoam_ref/results)."""
    s = read_series(path)
    keys = [k for k in ("t",) + KEYS if k in s]
    return [{k: float(s[k][i]) for k in keys} for i in range(len(s["t"]))]


def markdown(results: List[dict], refs: List[tuple]) -> str:
    """Tables of the runs' health and of front and left-wall height against each reference
    (label, rows) of `refs`."""
    out = ["# Peers' dam breaks", "", "## Health over the whole run", "",
           "| run | Δx | h/Δx | status | t_end | steps | deepest behind a wall (Δx) | max abs(ρ/ρ0 − 1) (at t) | "
           f"samples over {DENSITY_BAND:.0%}: t (deviation, elastic energy / its median) | max energy rise | mass balance | escaped mass |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def where(at):
        return f" at ({at['x']:.3f}, {at['y']:.3f})" if at else ""

    def when(at):
        return f" (t = {at['t']:.4g})" if at else ""

    def misses(r):
        m = r.get("density_band_misses")
        if m is None:
            return "—"
        return "; ".join(f"{x['t']:.3g} ({x['deviation']:.3f}, {x['elastic_over_median']:.1f})" for x in m) or "none"

    for r in results:
        pen, rho = r.get("max_wall_penetration_at"), r.get("max_density_deviation_at")
        out.append(f"| `{r['run']}` | {r['dx']:g} | {r['h_over_dx']:g} | {r['status']} | {r['t_end']:.4g} | {r['steps']} | "
                   f"{r['max_wall_penetration_dx']:.3g}{when(pen)}{where(pen)} | "
                   f"{r['max_density_deviation']:.3g} ({r['max_density_deviation_t']:.3g}){where(rho)} | {misses(r)} | "
                   f"{r['max_mechanical_energy_rise_relative']:.2e} | {r['mass_balance_error_relative']:.1e} | {r['escaped_mass_relative']:.2%} |")
    if not results[0]["rows"]:
        return "\n".join(out) + "\n"
    for key, name in (("front_x", "Surge front x"), ("left_height", "Water height on the left wall"),
                      ("left_depth", "Mean water depth next to the left wall")):
        out += ["", f"## {name}", ""]
        cols = [f"`{os.path.basename(r['run'])}`" for r in results]
        head = ["t"] + cols
        for label, _ in refs:
            head += [label] + [f"{c} − {label}" for c in cols]
        out.append("| " + " | ".join(head) + " |")
        out.append("|" + "---|" * len(head))
        for k, row in enumerate(results[0]["rows"]):
            t = row["t"]
            vals = [r["rows"][k].get(key, float("nan")) for r in results]
            cells = [f"{t:g}"] + [f"{v:.4g}" for v in vals]
            for _, rows in refs:
                p = peer_at(rows, t, key)
                cells += [f"{p:.4g}"] + [f"{(v - p) / p:+.1%}" if p == p else "—" for v in vals]
            out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--peer", help="CSV of the peer's values (scheme, t, front_x, left_height)")
    ap.add_argument("--peer-scheme", help="which scheme of the peer CSV to compare with (default: the first)")
    ap.add_argument("--vof", action="append", default=[], help="an interFoam twin's result folder (its series.csv), repeatable")
    ap.add_argument("--times", type=float, nargs="+", default=[0.4, 0.6, 0.8, 1.0])
    ap.add_argument("--health", action="store_true",
                    help="the health table alone, from series.csv and summary.json (no frames needed)")
    ap.add_argument("--band", type=float, default=0.078, help="width of the band at the left wall (m)")
    ap.add_argument("--depth-band", type=float, default=0.2, help="width of the band of the mean depth (m)")
    ap.add_argument("--out", default=".")
    a = ap.parse_args(argv)
    results = [observables(r, [] if a.health else a.times, a.band, a.depth_band) for r in a.runs]
    refs = []
    peer = read_peer(a.peer) if a.peer else None
    if peer:
        scheme = a.peer_scheme or next(iter(peer))
        refs.append((f"peer {scheme}", peer[scheme]))
    for v in a.vof:
        refs.append((f"interFoam {os.path.basename(os.path.normpath(v))}", read_vof(v)))
    os.makedirs(a.out, exist_ok=True)
    text = markdown(results, refs)
    with open(os.path.join(a.out, "peer_dam_breaks.md"), "w") as fh:
        fh.write(text)
    with open(os.path.join(a.out, "peer_dam_breaks.json"), "w") as fh:
        json.dump({"runs": results, "references": [{"label": l, "rows": r} for l, r in refs]}, fh, indent=1)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
