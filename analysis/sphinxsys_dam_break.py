"""SPHinXsys's `test_2d_dambreak` outputs beside thermosph's `dam_break_sphinxsys` runs: per
output time the surge front, the water height on the left wall and the mean depth next to it
(the rules of analysis/peer_dam_breaks.py), and the mechanical energy (kinetic plus m g y, the
two codes' common definition) against time.

SPHinXsys writes `output/WaterBody_*.vtp` (ASCII PolyData with the physical time as field data)
every 0.1 and `output/WaterBody_TotalMechanicalEnergy.dat` every 200 advection steps. Its walls
lie outside the tank's inner box, so the wall surfaces are x = 0 and y = 0 as in thermosph's case.

    python analysis/sphinxsys_dam_break.py OUT --scheme sphinxsys --dx 0.025 --h 0.0325 \
        [--times 1 2 3]                      # CSV rows scheme,t,front_x,left_height,left_depth
    python analysis/sphinxsys_dam_break.py OUT --dx 0.025 --h 0.0325 --figure FIG.png \
        --run RUN [--run RUN ...] [--series CSV]   # front and mechanical energy against time

needs only numpy (and matplotlib for the figure).
"""
import argparse
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET
from typing import Dict, List, Tuple

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import read_series  # noqa: E402
from pysph_dam_break import observables as pysph_observables  # noqa: E402

BODY = "WaterBody"


def read_vtp(path: str) -> Tuple[float, Dict[str, np.ndarray]]:
    """(physical time, {"position": (n, 3), point-data name: array}) of one SPHinXsys VTP."""
    root = ET.parse(path).getroot()
    t = math.nan
    for a in root.iter("DataArray"):
        if a.get("Name") == "TimeValue":
            t = float(a.text.split()[0])
    piece = root.find("PolyData/Piece")
    if piece is None:
        raise ValueError(f"{path}: no PolyData piece")
    n = int(piece.get("NumberOfPoints"))
    fields: Dict[str, np.ndarray] = {}
    pts = piece.find("Points/DataArray")
    fields["position"] = np.array(pts.text.split(), dtype=float).reshape(n, 3)
    for a in piece.findall("PointData/DataArray"):
        k = int(a.get("NumberOfComponents", "1"))
        v = np.array(a.text.split(), dtype=float)
        fields[a.get("Name")] = v.reshape(n, k) if k > 1 else v
    return t, fields


def load_outputs(out_dir: str) -> List[Tuple[float, Dict[str, np.ndarray]]]:
    """[(t, fields)] of the water body's VTP files in OUT, in time order."""
    files = glob.glob(os.path.join(out_dir, f"{BODY}_*.vtp"))
    if not files:
        raise SystemExit(f"sphinxsys_dam_break: no {BODY}_*.vtp in {out_dir}")
    out = [read_vtp(f) for f in files]
    if any(math.isnan(t) for t, _ in out):
        raise SystemExit(f"sphinxsys_dam_break: a VTP in {out_dir} has no TimeValue")
    return sorted(out, key=lambda o: o[0])


def read_energy(out_dir: str) -> Dict[str, np.ndarray]:
    """{"t", "mechanical_energy"} from WaterBody_TotalMechanicalEnergy.dat (a quoted header
    row, then time and value per row)."""
    path = os.path.join(out_dir, f"{BODY}_TotalMechanicalEnergy.dat")
    rows = []
    with open(path) as fh:
        for line in fh:
            parts = line.split()
            if len(parts) >= 2 and not parts[0].startswith('"'):
                rows.append((float(parts[0]), float(parts[1])))
    if not rows:
        raise SystemExit(f"sphinxsys_dam_break: no rows in {path}")
    a = np.array(rows)
    return {"t": a[:, 0], "mechanical_energy": a[:, 1]}


def observables(fields: Dict[str, np.ndarray], dx: float, h: float, rho0: float = 1.0,
                band: float = 0.078, depth_band: float = 0.2, gravity: float = 1.0) -> Dict[str, float]:
    """Front (largest x within 2h of the floor, plus Δx/2), left-wall height, mean depth at the
    left wall (peer_dam_breaks.py's rules) of one output, and where the velocity is written the
    mechanical energy Σ m (|v|²/2 + g y); the particle mass is ρ0 Δx² (the peer's lattice), the
    density its `Density` field where written, else ρ0 (SPHinXsys writes none: its summation
    density is within about 1% of ρ0, and the depth with it)."""
    p = fields["position"]
    n = len(p)
    m = np.full(n, rho0 * dx * dx)
    rho = fields.get("Density", np.full(n, rho0))
    o = pysph_observables(p[:, 0], p[:, 1], m, rho, (0.0, 0.0), dx, h, band, depth_band)
    if "Velocity" in fields:
        v = fields["Velocity"]
        o["mechanical_energy"] = float(np.sum(m * (0.5 * np.sum(v * v, axis=1) + gravity * p[:, 1])))
    return o


def at_times(outs, times: List[float], dx: float, h: float, band: float, depth_band: float) -> List[Dict[str, float]]:
    """The observables at each of `times`, linear in time between the two outputs around it."""
    ts = [t for t, _ in outs]
    rows = []
    for t in times:
        k = int(np.searchsorted(ts, t))
        if k < len(ts) and abs(ts[k] - t) < 1e-9:
            o = observables(outs[k][1], dx, h, band=band, depth_band=depth_band)
        elif k == 0 or k == len(ts):
            raise SystemExit(f"sphinxsys_dam_break: t = {t} outside the outputs' {ts[0]}–{ts[-1]}")
        else:
            w = (t - ts[k - 1]) / (ts[k] - ts[k - 1])
            o0 = observables(outs[k - 1][1], dx, h, band=band, depth_band=depth_band)
            o1 = observables(outs[k][1], dx, h, band=band, depth_band=depth_band)
            o = {q: (1 - w) * o0[q] + w * o1[q] for q in o0}
        rows.append({"t": t, **o})
    return rows


def figure(path: str, peer: Dict[str, np.ndarray], runs: List[str], labels: List[str]) -> None:
    """Front and mechanical energy (over its initial value) against time: the peer and each run."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 3.8))
    a.plot(peer["t"], peer["front_x"], "k-", lw=2, label="SPHinXsys")
    e0 = peer["mechanical_energy"][0]
    b.plot(peer["t"], peer["mechanical_energy"] / e0, "k-", lw=2, label="SPHinXsys")
    b.plot(peer["te"], peer["mechanical_energy_dat"] / e0, "ko", ms=3, label="SPHinXsys (its .dat)")
    for run, lab in zip(runs, labels):
        s = read_series(run)
        a.plot(s["t"], s["front_x"], lw=1, label=lab)
        e = s["kinetic_energy"] + s["potential_energy"]
        b.plot(s["t"], e / e[0], lw=1, label=lab)
    a.set_xlabel("t √(g/H)")
    a.set_ylabel("front x / H")
    a.set_xlim(0, 3)
    b.set_xlabel("t √(g/H)")
    b.set_ylabel("(kinetic + potential) / initial")
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out_dir", help="SPHinXsys's output folder")
    ap.add_argument("--dx", type=float, required=True)
    ap.add_argument("--h", type=float, required=True, help="smoothing length (SPHinXsys: 1.3 Δx)")
    ap.add_argument("--scheme", default="sphinxsys", help="label of the rows")
    ap.add_argument("--times", type=float, nargs="+", default=[1.0, 2.0, 3.0])
    ap.add_argument("--band", type=float, default=0.065)
    ap.add_argument("--depth-band", type=float, default=0.2)
    ap.add_argument("--series", help="write the peer's t, front_x, left_height, left_depth, mechanical_energy at every output here")
    ap.add_argument("--figure", help="draw front and mechanical energy against time with --run runs")
    ap.add_argument("--run", action="append", default=[], help="a thermosph run folder (repeatable)")
    ap.add_argument("--label", action="append", default=[], help="the label of each --run")
    a = ap.parse_args(argv)
    outs = load_outputs(a.out_dir)
    if a.series or a.figure:
        rows = at_times(outs, [t for t, _ in outs], a.dx, a.h, a.band, a.depth_band)
        if a.series:
            with open(a.series, "w") as fh:
                fh.write("t,front_x,left_height,left_depth,mechanical_energy\n")
                for r in rows:
                    fh.write(f"{r['t']:.9g},{r['front_x']:.6g},{r['left_height']:.6g},{r['left_depth']:.6g},{r.get('mechanical_energy', math.nan):.8g}\n")
        if a.figure:
            e = read_energy(a.out_dir)
            peer = {k: np.array([r[k] for r in rows]) for k in ("t", "front_x", "mechanical_energy")}
            peer.update(te=e["t"], mechanical_energy_dat=e["mechanical_energy"])
            labels = a.label + [os.path.basename(os.path.normpath(r)) for r in a.run[len(a.label):]]
            figure(a.figure, peer, a.run, labels)
        return 0
    print("scheme,t,front_x,left_height,left_depth")
    for r in at_times(outs, a.times, a.dx, a.h, a.band, a.depth_band):
        print(f"{a.scheme},{r['t']:g},{r['front_x']:.6g},{r['left_height']:.6g},{r['left_depth']:.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
