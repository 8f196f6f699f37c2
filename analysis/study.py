#!/usr/bin/env python3
"""Convergence and speed-against-error studies (`studies/<name>.toml`, run by `studies/Snakefile`).

    python3 analysis/study.py check STUDY                 # validate; errors name the key
    python3 analysis/study.py run-sph STUDY LEVEL [--threads N]      # one SPH run (a job)
    python3 analysis/study.py run-openfoam STUDY MESH [--threads N]  # one OpenFOAM run (a job)
    python3 analysis/study.py import STUDY SOLVER LEVEL   # a committed run as a finished job
    python3 analysis/study.py collect STUDY               # results.csv, results.md, pareto.png

STUDY is a study name (`studies/<name>.toml`) or a path. A study names a scene, an SPH ladder
of resolutions (`[sph]`), the meshes of the scene's OpenFOAM twin (`[openfoam]`), and the
metrics with their references (`[[metric]]`). Every run is a job that leaves
`studies/<name>/runs/<solver>_<level>/run.json`: what was run, its steps, wall seconds and CPU
seconds (user + system of the solver's process, from os.wait4, summed over the segments a
killed and resumed run took; a segment ended by SIGKILL, which the job cannot see, is missing
from the sum), and the threads. `collect` reads the records and the runs'
outputs, takes each metric and its error against the reference, the observed order of each
solver (least squares over its ladder) and Roache's GCI over its three finest levels
(`convergence.py`), and draws error against CPU seconds.
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import tomllib
from typing import Dict, List, Optional

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
if HERE not in sys.path:
    sys.path.insert(0, HERE)
from common import read_csv, read_json, read_series  # noqa: E402
from convergence import cost_to_reach, gci, observed_order  # noqa: E402
import heat_problems  # noqa: E402

REPO = os.path.dirname(HERE)
STUDIES = os.path.join(REPO, "studies")
OPENFOAM = os.path.join(REPO, "openfoam_ref")


class StudyError(ValueError):
    """A study file that cannot run; the message names the file and the key."""


# --------------------------------------------------------------------------------------------
# scenes: the metrics each produces, how to read them, and the exact values where they exist


def _series_at(run_dir: str, column: str, t: float, time: str = "t") -> float:
    """series.csv's `column` interpolated at `time` = t (`time`: "t", or "t_star")."""
    s = read_series(run_dir)
    if column not in s or time not in s:
        raise ValueError(f"{run_dir}: series.csv has no column '{column}' or '{time}'")
    ok = np.isfinite(s[column]) & np.isfinite(s[time])
    tt, v = s[time][ok], s[column][ok]
    if not len(tt) or t < tt[0] - 1e-9 or t > tt[-1] + 1e-9:
        raise ValueError(f"{run_dir}: series.csv does not reach {time} = {t} in '{column}'")
    return float(np.interp(t, tt, v))


def _case_of(run_dir: str) -> dict:
    with open(os.path.join(run_dir, "case.toml"), "rb") as fh:
        return tomllib.load(fh)


def _energy_ratio(run_dir: str, at: float) -> float:
    """E(at)/E(0) of series.csv."""
    s = read_series(run_dir)
    return _series_at(run_dir, "kinetic_energy", at) / float(s["kinetic_energy"][0])


def _energy_ratio_exact(run_dir: str, at: float) -> float:
    """Taylor–Green: E(t)/E(0) = exp(−16π²νt) on the unit box (cases/taylor_green.toml)."""
    c = _case_of(run_dir)
    return math.exp(-16.0 * math.pi ** 2 * float(c["material"]["nu"]) * at)


def _summary_metric(name):
    def read(run_dir: str, at=None) -> float:
        for f in ("summary.json", "metrics.json"):
            p = os.path.join(run_dir, f)
            if os.path.exists(p):
                d = read_json(p)
                d = d.get("metrics", d) if f == "summary.json" else d
                v = d.get(name)
                return math.nan if v is None else float(v)
        raise ValueError(f"{run_dir}: neither summary.json nor metrics.json")
    return read


def _slab_exact(x, t: float, l: float, kappa: float):
    """θ = (T − T0)/(T1 − T0) of conduction between a wall at T1 (x = 0) and one at T0 (x = L)
    from T0 (cases/heat_slab.toml): (1 − x/L) − (2/π) Σ sin(nπx/L) exp(−n²π²κt/L²)/n."""
    n = np.arange(1, 400)[:, None]
    x = np.asarray(x, float)[None, :]
    s = (np.sin(n * np.pi * x / l) * np.exp(-(n * np.pi) ** 2 * kappa * t / l ** 2) / n).sum(axis=0)
    return (1.0 - x[0] / l) - 2.0 / np.pi * s


def _slab_theta_l2(run_dir: str, at: float) -> float:
    """Relative L2 error of θ over the fluid particles of the frame at t = at against the
    series solution (as tests/heat.rs: sqrt(Σ(θ − θ_exact)²/Σ θ_exact²))."""
    from common import read_frame, read_pvd
    frames = [f for t, f in read_pvd(run_dir) if abs(t - at) < 1e-9]
    if not frames:
        raise ValueError(f"{run_dir}: no frame at t = {at}")
    c = _case_of(run_dir)
    fr = read_frame(frames[0])
    t1, t0 = (float(c["domain"]["wall_temperature"][k]) for k in ("left", "right"))
    m = c["material"]
    kappa = float(m["conductivity"]) / (float(m["rho0"]) * float(m["cp"]))
    f = fr["fluid"]
    theta = (fr["temperature"][f] - t0) / (t1 - t0)
    exact = _slab_exact(fr["x"][f], at, float(c["domain"]["width"]), kappa)
    return float(np.sqrt(((theta - exact) ** 2).sum() / (exact ** 2).sum()))


def _at(column: str, offset: float = 0.0, time: str = "t"):
    """A series.csv column (SPH and OpenFOAM alike) interpolated at t (or t*), less `offset`."""
    return lambda run_dir, at: _series_at(run_dir, column, at, time) - offset


# heated dam breaks (SPEC §2.2–2.3): the water starts at 300 K; its mean temperature enters as
# the rise above that, so that the error is relative to the heating
HEATED_DAM_BREAK = {"t_mean": {"read": _at("t_mean", 300.0, "t_star"), "at": True},
                    "q_0": {"read": _at("q_0", time="t_star"), "at": True}, "q_1": {"read": _at("q_1", time="t_star"), "at": True}}

DAM_A, DAM_G = 0.146, 9.81


def _front_at(run_dir: str, at: float) -> float:
    """Z = front_x/a at T = t √(2g/a) (the Martin & Moyce scaling, analysis/dam_break_front.py)."""
    return _series_at(run_dir, "front_x", at / math.sqrt(2.0 * DAM_G / DAM_A)) / DAM_A


def _shedding_metric(name):
    """A metric of periodic shedding (strouhal, cl_amplitude): NaN where the run found no
    shedding periods (its strouhal is null; the lift is then noise, README Re = 100)."""
    read, st = _summary_metric(name), _summary_metric("strouhal")

    def value(run_dir: str, at=None) -> float:
        return read(run_dir) if math.isfinite(st(run_dir)) else math.nan
    return value


CYLINDER_METRICS = {m: {"read": _summary_metric(m), "at": False} for m in ("cd_mean", "nu_mean")}
CYLINDER_METRICS.update({m: {"read": _shedding_metric(m), "at": False} for m in ("strouhal", "cl_amplitude")})

# heat problems (analysis/heat_problems.py): the same metric read from an SPH run (summary.json,
# case.toml) or an OpenFOAM result (metrics.json)
def _is_sph(run_dir: str) -> bool:
    return os.path.isfile(os.path.join(run_dir, "summary.json"))


def _heat_per_area(run_dir: str, at: float) -> float:
    """Heat taken up per unit floor area by t = at: heat_content over the floor width."""
    width = float(_case_of(run_dir)["domain"]["width"]) if _is_sph(run_dir) else float(read_json(os.path.join(run_dir, "metrics.json"))["floor_width"])
    return _series_at(run_dir, "heat_content", at) / width


def _strip_heat(run_dir: str, at=None) -> float:
    """The steady heat flow of the heated strip: SPH, q_walls averaged over the last tenth of
    the run; OpenFOAM, metrics.json q_total."""
    if not _is_sph(run_dir):
        return float(read_json(os.path.join(run_dir, "metrics.json"))["q_total"])
    s = read_series(run_dir)
    t, q = s["t"], s["q_walls"]
    w = t >= t[-1] - 0.1 * (t[-1] - t[0])
    return float(np.trapezoid(q[w], t[w]) / (t[w][-1] - t[w][0]))


def _contact(name):
    return {"heat_per_area": {"read": _heat_per_area, "at": True, "exact": lambda d, at: heat_problems.contact_exact(name, at)}}


def _plate(name):
    return {"q_strip": {"read": _strip_heat, "at": False, "exact": lambda d, at: heat_problems.plate_exact(name)}}


# scene -> the OpenFOAM twin (folder of openfoam_ref/ and its run.sh options) and its metrics:
# read(run_dir, at) -> value; `at`: whether the metric is sampled at a time (T for the dam
# break, t for the rest); `exact`: exact(run_dir, at) -> value where one exists.
SCENES = {
    "taylor_green": {"twin": None, "metrics": {"energy_ratio": {"read": _energy_ratio, "at": True, "exact": _energy_ratio_exact}}},
    # theta_l2 is itself the error against the exact solution (its reference is 0)
    "heat_slab": {"twin": None, "metrics": {"theta_l2": {"read": _slab_theta_l2, "at": True, "exact": lambda d, at: 0.0, "is_error": True}}},
    "cylinder_re20": {"twin": ("heated_cylinder", ["--re", "20"]), "metrics": CYLINDER_METRICS},
    "cylinder_re40": {"twin": ("heated_cylinder", ["--re", "40"]), "metrics": CYLINDER_METRICS},
    "cylinder_re100": {"twin": ("heated_cylinder", ["--re", "100"]), "metrics": CYLINDER_METRICS},
    "dam_break": {"twin": ("dam_break", []), "metrics": {"front_x": {"read": _front_at, "at": True}}},
    "heat_pool": {"twin": ("heat_pool", ["--variant", "pool"]), "metrics": _contact("heat_pool")},
    "heat_film": {"twin": ("heat_pool", ["--variant", "film"]), "metrics": _contact("heat_film")},
    "heated_plate": {"twin": ("heated_plate", ["--u", "1", "--wall", "slip"]), "metrics": _plate("heated_plate")},
    "heated_plate_u3": {"twin": ("heated_plate", ["--u", "3", "--wall", "slip"]), "metrics": _plate("heated_plate_u3")},
    "heat_strip_surge": {"twin": ("heat_strip_surge", []),
                         "metrics": {"t_mean_rise": {"read": _at("t_mean", 300.0), "at": True}, "q_walls": {"read": _at("q_walls"), "at": True}}},
    "heated_cylinder_potential": {"twin": ("heated_cylinder_potential", ["--pe", "300"]),
                                  "metrics": {"nu_mean": {"read": _summary_metric("nu_mean"), "at": False, "exact": lambda d, at: heat_problems.cylinder_exact()}}},
    "dam_break_cylinder": {"twin": ("dam_break_cylinder", []), "metrics": HEATED_DAM_BREAK},
    "dam_break_two_cylinders": {"twin": ("dam_break_two_cylinders", []), "metrics": HEATED_DAM_BREAK},
    "dam_break_cylinder_square": {"twin": ("dam_break_cylinder_square", []), "metrics": HEATED_DAM_BREAK},
}

LABELS = {"energy_ratio": "E(t)/E(0)", "cd_mean": "mean Cd", "cl_amplitude": "Cl amplitude", "strouhal": "St",
          "nu_mean": "mean Nu", "front_x": "front Z = x/a", "theta_l2": "θ relative L2 error",
          "t_mean": "mean water temperature − 300 K", "q_0": "heat flow q_0", "q_1": "heat flow q_1",
          "heat_per_area": "heat per floor area (J/m²)", "q_strip": "strip heat flow Q' (W/m)",
          "q_walls": "heat flow of the hot walls (W/m)", "t_mean_rise": "mean water temperature − 300 K"}

# --------------------------------------------------------------------------------------------
# the study file

KEYS = {
    "study": {"scene", "description"},
    "sph": {"case", "resolution", "length", "ladder", "t_end", "threads", "init_from", "import"},
    "openfoam": {"meshes", "threads", "t_end", "import"},
    "metric": {"name", "at", "reference"},
}
REFERENCES = ("exact", "sph:finest", "sph:richardson", "openfoam:finest", "openfoam:richardson")


def twin_meshes(twin: str) -> List[str]:
    """The meshes `openfoam_ref/<twin>/run_case.sh` accepts (its `--mesh a|b|c` usage line)."""
    script = os.path.join(OPENFOAM, twin, "run_case.sh")
    if not os.path.isfile(script):
        return []
    with open(script) as fh:
        m = re.search(r"--mesh ([a-z0-9_]+(?:\|[a-z0-9_]+)*)", fh.read())
    return m.group(1).split("|") if m else []


def study_path(name: str) -> str:
    if os.path.isfile(name):
        return name
    p = os.path.join(STUDIES, name + ".toml")
    if not os.path.isfile(p):
        raise StudyError(f"no study '{name}' ({os.path.relpath(p, REPO)} missing)")
    return p


def _num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def parse_study(text: str, source: str = "study", repo: str = REPO) -> dict:
    """The study of a TOML text, validated: every unknown key, unknown scene, metric the scene
    does not produce, mesh its twin does not have, empty ladder or missing import is a
    StudyError naming `source` and the key."""
    def err(msg):
        raise StudyError(f"{source}: {msg}")
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        err(f"not valid TOML ({e})")
    for k in raw:
        if k not in KEYS:
            err(f"unknown key '{k}' (sections: study, sph, openfoam, metric)")
    for sec in ("study", "sph", "openfoam"):
        if sec in raw and not isinstance(raw[sec], dict):
            err(f"'{sec}' must be a table")
        for k in raw.get(sec, {}):
            if k not in KEYS[sec]:
                err(f"unknown key '{sec}.{k}' (known: {', '.join(sorted(KEYS[sec]))})")
    st = raw.get("study") or err("missing [study]")
    scene = st.get("scene") or err("missing study.scene")
    if scene not in SCENES:
        err(f"study.scene: unknown scene '{scene}' (known: {', '.join(sorted(SCENES))})")
    spec = SCENES[scene]
    study = {"name": os.path.splitext(os.path.basename(source))[0], "scene": scene, "description": st.get("description", ""), "solvers": {}}
    if "sph" not in raw and "openfoam" not in raw:
        err("neither [sph] nor [openfoam]: nothing to run")

    if "sph" in raw:
        s = raw["sph"]
        ladder = s.get("ladder")
        if ladder is None:
            err("missing sph.ladder")
        if not isinstance(ladder, list) or not ladder:
            err("sph.ladder is empty (give the resolutions, coarse to fine)")
        if not all(_num(v) and v > 0 for v in ladder):
            err(f"sph.ladder: every level must be a positive number, got {ladder}")
        if sorted(ladder) != list(ladder) or len(set(ladder)) != len(ladder):
            err(f"sph.ladder must rise strictly from coarse to fine, got {ladder}")
        length = s.get("length", 1.0)
        if not (_num(length) and length > 0):
            err(f"sph.length must be a positive number, got {length!r}")
        threads = s.get("threads", 1)
        if not (isinstance(threads, int) and not isinstance(threads, bool) and threads >= 1):
            err(f"sph.threads must be an integer ≥ 1, got {threads!r}")
        t_end = s.get("t_end")
        t_ends = t_end if isinstance(t_end, dict) else {_level_key(v): t_end for v in ladder}
        for k, v in t_ends.items():
            if _level_index(ladder, k) is None:
                err(f"sph.t_end.{k}: not a level of sph.ladder {ladder}")
            if v is not None and not (_num(v) and v > 0):
                err(f"sph.t_end must be a positive number or a table {{level = t}}, got {t_end!r}")
        t_ends = {_level_key(_num_key(k)): (None if v is None else float(v)) for k, v in t_ends.items()}
        init = s.get("init_from", {})
        if not isinstance(init, dict):
            err("sph.init_from must be a table {level = t_end of that level's segment}")
        for k, v in init.items():
            if _level_index(ladder, k) is None:
                err(f"sph.init_from.{k}: not a level of sph.ladder {ladder}")
            if _level_index(ladder, k) == 0:
                err(f"sph.init_from.{k}: the coarsest level has no coarser run to start from")
            if not (_num(v) and v > 0):
                err(f"sph.init_from.{k} must be the segment's end time, got {v!r}")
        imports = _imports(s.get("import", {}), [_level_key(v) for v in ladder], "sph", err, repo, ("summary.json", "case.toml"))
        if len(imports) < len(ladder) and not s.get("case"):
            err("missing sph.case (the case the ladder runs)")
        study["solvers"]["sph"] = {
            "case": s.get("case"), "resolution": s.get("resolution", "L/dx"), "length": float(length),
            "levels": [_level_key(v) for v in ladder], "values": [float(v) for v in ladder], "t_end": t_ends,
            "threads": threads, "init_from": {_level_key(_num_key(k)): float(v) for k, v in init.items()}, "import": imports,
        }

    if "openfoam" in raw:
        o = raw["openfoam"]
        if spec["twin"] is None:
            err(f"[openfoam]: scene '{scene}' has no OpenFOAM twin")
        twin, opts = spec["twin"]
        meshes = o.get("meshes")
        if not isinstance(meshes, list) or not meshes:
            err("openfoam.meshes is empty (give the meshes, coarse to fine)")
        have = twin_meshes(twin)
        for m in meshes:
            if m not in have:
                err(f"openfoam.meshes: '{m}' is not a mesh of openfoam_ref/{twin} (it has: {', '.join(have) or 'none'})")
        threads = o.get("threads", 1)
        if threads != 1:
            err(f"openfoam.threads must be 1 (the references run serially, openfoam_ref/run.sh), got {threads!r}")
        imports = _imports(o.get("import", {}), meshes, "openfoam", err, repo, ("metrics.json",))
        study["solvers"]["openfoam"] = {"twin": twin, "options": list(opts), "levels": list(meshes), "threads": 1,
                                        "t_end": o.get("t_end"), "import": imports}

    metrics = raw.get("metric")
    if not isinstance(metrics, list) or not metrics:
        err("no [[metric]] (name at least one)")
    study["metrics"] = []
    names = set()
    for i, m in enumerate(metrics):
        where = f"metric[{i}]"
        for k in m:
            if k not in KEYS["metric"]:
                err(f"unknown key '{where}.{k}' (known: {', '.join(sorted(KEYS['metric']))})")
        name = m.get("name") or err(f"missing {where}.name")
        if name not in spec["metrics"]:
            err(f"{where}.name: scene '{scene}' does not produce metric '{name}' (it produces: {', '.join(spec['metrics'])})")
        ms = spec["metrics"][name]
        at = m.get("at")
        if ms["at"] and not _num(at):
            err(f"{where}.at: metric '{name}' is sampled at a time; give it as a number")
        if not ms["at"] and at is not None:
            err(f"{where}.at: metric '{name}' is not sampled at a time")
        ref = m.get("reference") or err(f"missing {where}.reference (one of {', '.join(REFERENCES)})")
        if ref not in REFERENCES:
            err(f"{where}.reference: unknown reference '{ref}' (one of {', '.join(REFERENCES)})")
        if ref == "exact" and "exact" not in ms:
            err(f"{where}.reference: metric '{name}' of scene '{scene}' has no exact value")
        if ref != "exact":
            solver, kind = ref.split(":")
            if solver not in study["solvers"]:
                err(f"{where}.reference: '{ref}' needs an [{solver}] section")
            need = 3 if kind == "richardson" else 1
            if len(study["solvers"][solver]["levels"]) < need:
                err(f"{where}.reference: '{ref}' needs {need} {solver} levels")
        key = name if at is None else f"{name}@{at:g}"
        if key in names:
            err(f"{where}: metric '{key}' given twice")
        names.add(key)
        study["metrics"].append({"name": name, "at": at, "key": key, "reference": ref})
    return study


def _num_key(k: str):
    try:
        return float(k)
    except ValueError:
        return k


def _level_key(v) -> str:
    """The name of a ladder level: '25', '33.3'."""
    return f"{float(v):g}" if _num(v) else str(v)


def _level_index(ladder, key) -> Optional[int]:
    keys = [_level_key(v) for v in ladder]
    k = _level_key(_num_key(key)) if isinstance(key, str) else _level_key(key)
    return keys.index(k) if k in keys else None


def _imports(table, levels, sec, err, repo, need):
    if not isinstance(table, dict):
        err(f"{sec}.import must be a table {{level = \"directory\"}}")
    out = {}
    for k, d in table.items():
        key = _level_key(_num_key(k)) if sec == "sph" else k
        if key not in levels:
            err(f"{sec}.import.{k}: not a level of the study ({', '.join(levels)})")
        if not isinstance(d, str) or os.path.isabs(d):
            err(f"{sec}.import.{k}: give a directory relative to the repository")
        for f in need:
            if not os.path.isfile(os.path.join(repo, d, f)):
                err(f"{sec}.import.{k}: {d}/{f} missing (an imported run needs its provenance)")
        out[key] = d
    return out


def load_study(name: str) -> dict:
    path = study_path(name)
    with open(path) as fh:
        return parse_study(fh.read(), os.path.relpath(path, REPO) if path.startswith(REPO) else path)


# --------------------------------------------------------------------------------------------
# jobs


def run_dir(study: dict, solver: str, level: str) -> str:
    return os.path.join("studies", study["name"], "runs", f"{solver}_{level}")


def _thermosph() -> str:
    exe = os.environ.get("THERMOSPH") or os.path.join(REPO, "target", "release", "thermosph")
    if not os.path.isfile(exe):
        raise StudyError(f"no thermosph binary at {exe} (cargo build --release, or set THERMOSPH)")
    return exe


def measured(cmd: List[str], env=None, log=None) -> dict:
    """Run cmd; its exit code, wall seconds and CPU seconds (user + system of the process and
    its children, os.wait4). SIGTERM or SIGINT to this process is passed on to it, and the
    segment is still returned (killed = True) so that its cost is counted. The handlers are in
    place before the child starts, so that it gets the default dispositions even where this
    process was started with SIGINT ignored (a background job of a shell)."""
    got = []
    proc = None

    def forward(sig, _frame):
        got.append(sig)
        if proc is not None:
            try:
                proc.send_signal(sig)
            except ProcessLookupError:
                pass
    old = {s: signal.signal(s, forward) for s in (signal.SIGTERM, signal.SIGINT)}
    try:
        t0 = time.monotonic()
        proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT if log else None)
        if got:
            proc.send_signal(got[0])
        while True:
            try:
                _, status, ru = os.wait4(proc.pid, 0)
                break
            except InterruptedError:
                continue
    finally:
        for s, h in old.items():
            signal.signal(s, h)
    proc.returncode = os.waitstatus_to_exitcode(status)
    return {"cmd": cmd, "returncode": proc.returncode, "wall_seconds": time.monotonic() - t0,
            "cpu_seconds": ru.ru_utime + ru.ru_stime, "user_seconds": ru.ru_utime, "system_seconds": ru.ru_stime,
            "killed": bool(got), "ended": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}


def _segments(d: str) -> list:
    p = os.path.join(d, "segments.json")
    return read_json(p) if os.path.exists(p) else []


def _write_json(path: str, data) -> None:
    tmp = path + ".tmp"
    with open(tmp, "w") as fh:
        json.dump(data, fh, indent=1, sort_keys=True)
        fh.write("\n")
    os.replace(tmp, path)


def _append_segment(d: str, seg: dict) -> list:
    segs = _segments(d) + [seg]
    _write_json(os.path.join(d, "segments.json"), segs)
    return segs


def _finished(d: str, t_end: Optional[float]) -> bool:
    p = os.path.join(d, "summary.json")
    if not os.path.exists(p):
        return False
    s = read_json(p)
    return s.get("status") == "ok" and (t_end is None or abs(float(s.get("t_end", -1)) - t_end) < 1e-9 * max(1.0, t_end))


def run_sph(study: dict, level: str, threads: Optional[int] = None) -> dict:
    """One SPH level as a job: a fresh run, or `thermosph run --resume` where the run directory
    holds a checkpoint of an interrupted attempt (README: checkpoints at every frame time), or
    nothing where it already finished. Writes run.json last."""
    s = study["solvers"]["sph"]
    i = s["levels"].index(level)
    threads = threads or s["threads"]
    d = run_dir(study, "sph", level)
    dx = s["length"] / s["values"][i]
    t_end = s["init_from"].get(level, s["t_end"].get(level))
    exe = _thermosph()
    base = ["--threads", str(threads), "--quiet"] + (["--t-end", repr(t_end)] if t_end is not None else [])
    os.makedirs(os.path.dirname(d), exist_ok=True)
    if _finished(d, t_end):
        pass
    elif os.path.exists(os.path.join(d, "checkpoint.json")):
        _run_segment(d, [exe, "run", "--resume", d] + base, "resume")
    else:
        segs = _segments(d)  # work lost before the first checkpoint still cost CPU
        if os.path.isdir(d):
            shutil.rmtree(d)
        os.makedirs(d)
        if segs:
            _write_json(os.path.join(d, "segments.json"), segs)
        cmd = [exe, "run", s["case"], "--dx", repr(dx), "--out", d] + base
        if level in s["init_from"]:
            cmd += ["--init-from", run_dir(study, "sph", s["levels"][i - 1])]
        _run_segment(d, cmd, "fresh")
    if not _finished(d, t_end):
        raise StudyError(f"{d}: the run did not finish (see {d}/thermosph.log)")
    summ = read_json(os.path.join(d, "summary.json"))
    segs = _segments(d)
    rec = {"solver": "sph", "level": level, "dir": d, "dx": dx, "size": summ.get("particles"), "steps": summ.get("steps"),
           "wall_seconds": sum(x["wall_seconds"] for x in segs), "cpu_seconds": sum(x["cpu_seconds"] for x in segs),
           "cpu_source": "measured", "threads": threads, "segments": len(segs),
           "init_from": s["levels"][i - 1] if level in s["init_from"] else None}
    _write_json(os.path.join(d, "run.json"), rec)
    return rec


def _run_segment(d: str, cmd: List[str], kind: str) -> None:
    with open(os.path.join(d, "thermosph.log"), "a") as log:
        log.write(" ".join(cmd) + "\n")
        log.flush()
        seg = measured(cmd, log=log)
    seg["kind"] = kind
    _append_segment(d, seg)
    if seg["killed"] and seg["returncode"] != 0:
        sys.exit(128 + signal.SIGTERM)
    if seg["returncode"] != 0:
        raise StudyError(f"{d}: thermosph exited with {seg['returncode']} (see {d}/thermosph.log)")


def run_openfoam(study: dict, mesh: str) -> dict:
    """One OpenFOAM mesh as a job (openfoam_ref/run.sh, results and work folders inside the
    study's run directory)."""
    o = study["solvers"]["openfoam"]
    d = run_dir(study, "openfoam", mesh)
    os.makedirs(d, exist_ok=True)
    env = dict(os.environ, OF_RESULTS_ROOT=os.path.abspath(os.path.join(d, "results")), OF_WORK_ROOT=os.path.abspath(os.path.join(d, "work")))
    cmd = ["bash", os.path.join(OPENFOAM, "run.sh"), o["twin"], "--mesh", mesh] + o["options"] + (["--t-end", repr(o["t_end"])] if o["t_end"] else [])
    with open(os.path.join(d, "openfoam.log"), "a") as log:
        seg = measured(cmd, env=env, log=log)
    segs = _append_segment(d, seg)
    if seg["returncode"] != 0:
        raise StudyError(f"{d}: openfoam_ref/run.sh exited with {seg['returncode']} (see {d}/openfoam.log)")
    found = [r for r, _, fs in os.walk(os.path.join(d, "results")) if "metrics.json" in fs and os.path.basename(r) == mesh]
    if len(found) != 1:
        raise StudyError(f"{d}: no results/.../{mesh}/metrics.json after the run")
    m = read_json(os.path.join(found[0], "metrics.json"))
    res = os.path.abspath(found[0])
    res = os.path.relpath(res, REPO) if res.startswith(REPO + os.sep) else res
    rec = {"solver": "openfoam", "level": mesh, "dir": res, "size": m.get("cells"), "steps": m.get("time_steps"),
           "wall_seconds": sum(x["wall_seconds"] for x in segs), "cpu_seconds": sum(x["cpu_seconds"] for x in segs),
           "cpu_source": "measured", "threads": 1, "segments": len(segs), "init_from": None}
    _write_json(os.path.join(d, "run.json"), rec)
    return rec


_MAPPED = re.compile(r"mapFields from \S*?-(\w+)$")


def import_run(study: dict, solver: str, level: str) -> dict:
    """A committed run as a finished job. SPH: CPU seconds are wall × threads of its
    summary.json (not measured); OpenFOAM: ExecutionTime (the CPU time of its serial process,
    measured). `init_from` names the level a run started from (its cost is counted in the
    cumulative CPU of collect)."""
    sv = study["solvers"][solver]
    src = sv["import"][level]
    d = run_dir(study, solver, level)
    os.makedirs(d, exist_ok=True)
    if solver == "sph":
        s = read_json(os.path.join(REPO, src, "summary.json"))
        src_dx = (s.get("initialised_from") or {}).get("dx")
        init = None
        if src_dx is not None:
            dxs = {lv: sv["length"] / v for lv, v in zip(sv["levels"], sv["values"])}
            init = min(dxs, key=lambda k: abs(dxs[k] - src_dx))
            if abs(dxs[init] - src_dx) > 0.01 * src_dx:
                raise StudyError(f"{src}: started from dx = {src_dx}, which is no level of the study")
        rec = {"solver": "sph", "level": level, "dir": src, "dx": s.get("dx"), "size": s.get("particles"), "steps": s.get("steps"),
               "wall_seconds": s.get("wall_seconds"), "cpu_seconds": float(s["wall_seconds"]) * int(s["threads"]),
               "cpu_source": "wall×threads", "threads": s.get("threads"), "segments": None, "init_from": init}
    else:
        m = read_json(os.path.join(REPO, src, "metrics.json"))
        mm = _MAPPED.search(str(m.get("initial_condition", "")))
        rec = {"solver": "openfoam", "level": level, "dir": src, "size": m.get("cells"), "steps": m.get("time_steps"),
               "wall_seconds": m.get("clock_time_s"), "cpu_seconds": m.get("execution_time_s"),
               "cpu_source": "measured (ExecutionTime)", "threads": 1, "segments": None,
               "init_from": mm.group(1) if mm and mm.group(1) in sv["levels"] else None}
    rec["imported"] = True
    _write_json(os.path.join(d, "run.json"), rec)
    return rec


# --------------------------------------------------------------------------------------------
# the table


def _h(study: dict, rec: dict) -> float:
    """The solver's length scale of a level: Δx (SPH), cells^(−1/2) (OpenFOAM, 2D)."""
    if rec["solver"] == "sph":
        sv = study["solvers"]["sph"]
        return sv["length"] / sv["values"][sv["levels"].index(rec["level"])]
    return float(rec["size"]) ** -0.5


def _resolution(study: dict, rec: dict) -> str:
    if rec["solver"] == "sph":
        return f"{study['solvers']['sph']['resolution']} = {rec['level']}"
    return rec["level"]


def build_table(study: dict, records: List[dict], values: Dict[tuple, Dict[str, float]]) -> dict:
    """The study's table from the run records and each run's metric values
    (values[(solver, level)][metric key]); exact references from `exact[(solver, level)]` are
    already in `values` under key + '#exact'. Returns {'rows', 'references', 'convergence'}:
    rows per run (coarse to fine per solver) with cumulative CPU (the run and the runs it
    started from), each metric and its relative error; references per metric; convergence per
    solver and metric: observed order (least squares over the ladder, of |error|) and GCI over
    the three finest levels."""
    order = {sv: study["solvers"][sv]["levels"] for sv in study["solvers"]}
    recs = sorted(records, key=lambda r: (list(study["solvers"]).index(r["solver"]), order[r["solver"]].index(r["level"])))
    by = {(r["solver"], r["level"]): r for r in recs}
    refs = {}
    conv = {}
    for m in study["metrics"]:
        k = m["key"]
        if m["reference"] == "exact":
            refs[k] = {"kind": "exact", "value": None}
            continue
        solver, kind = m["reference"].split(":")
        lv = order[solver]
        if kind == "finest":
            refs[k] = {"kind": f"{solver} {lv[-1]}", "value": values[(solver, lv[-1])][k]}
        else:
            g = gci([_h(study, by[(solver, x)]) for x in lv[-3:]], [values[(solver, x)][k] for x in lv[-3:]])
            refs[k] = {"kind": f"{solver} Richardson ({', '.join(lv[-3:])})", "value": g["phi_ext"]}
    rows = []
    for r in recs:
        cum, seen, cur = 0.0, set(), r
        while cur is not None and (cur["solver"], cur["level"]) not in seen:
            seen.add((cur["solver"], cur["level"]))
            cum += float(cur["cpu_seconds"]) if cur.get("cpu_seconds") is not None else math.nan
            cur = by.get((cur["solver"], cur["init_from"])) if cur.get("init_from") else None
        row = {"solver": r["solver"], "level": r["level"], "resolution": _resolution(study, r), "h": _h(study, r),
               "size": r["size"], "steps": r["steps"], "wall_seconds": r["wall_seconds"], "cpu_seconds": r["cpu_seconds"],
               "cpu_seconds_cumulative": cum, "cpu_source": r["cpu_source"], "threads": r["threads"], "init_from": r.get("init_from")}
        for m in study["metrics"]:
            k = m["key"]
            v = values[(r["solver"], r["level"])][k]
            ref = values[(r["solver"], r["level"])].get(k + "#exact") if m["reference"] == "exact" else refs[k]["value"]
            row[k] = v
            row[k + "_reference"] = ref
            if SCENES[study["scene"]]["metrics"][m["name"]].get("is_error"):
                row[k + "_error"] = v
            else:
                row[k + "_error"] = (v - ref) / abs(ref) if ref not in (None, 0.0) and math.isfinite(v) and math.isfinite(ref) else math.nan
        rows.append(row)
    for sv in study["solvers"]:
        srows = [x for x in rows if x["solver"] == sv]
        for m in study["metrics"]:
            k = m["key"]
            errs = [x[k + "_error"] for x in srows]
            if m["reference"] == f"{sv}:finest":  # the reference itself: no error of its own
                errs[-1] = math.nan
            c = {"order": observed_order([x["h"] for x in srows], errs), "levels": len(srows)}
            if len(srows) >= 3 and not SCENES[study["scene"]]["metrics"][m["name"]].get("is_error"):  # no GCI of an error norm
                g = gci([x["h"] for x in srows[-3:]], [x[k] for x in srows[-3:]])
                c.update({"gci_fine": g["gci_fine"], "gci_p": g["p"], "phi_ext": g["phi_ext"], "oscillatory": g["oscillatory"]})
            for target in (0.01, 0.03):
                c[f"cpu_to_{target:g}"] = cost_to_reach([x["cpu_seconds_cumulative"] for x in srows], errs, target)
            conv[(sv, k)] = c
    return {"rows": rows, "references": refs, "convergence": conv}


def metric_values(study: dict, rec: dict) -> Dict[str, float]:
    """Each metric of the study read from a run's directory (and its exact value, key '#exact')."""
    spec = SCENES[study["scene"]]["metrics"]
    d = rec["dir"] if os.path.isabs(rec["dir"]) else os.path.join(REPO, rec["dir"])
    out = {}
    for m in study["metrics"]:
        ms = spec[m["name"]]
        out[m["key"]] = ms["read"](d, m["at"])
        if m["reference"] == "exact":
            out[m["key"] + "#exact"] = ms["exact"](d, m["at"])
    return out


def _g(v, fmt="{:.4g}"):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return fmt.format(v) if isinstance(v, float) else str(v)


def write_csv(study: dict, table: dict, path: str) -> None:
    cols = ["solver", "resolution", "size", "steps", "wall_seconds", "cpu_seconds", "cpu_seconds_cumulative", "cpu_source", "threads", "init_from"]
    for m in study["metrics"]:
        cols += [m["key"], m["key"] + "_reference", m["key"] + "_error"]
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh, lineterminator="\n")
        w.writerow(["particles_or_cells" if c == "size" else c for c in cols])
        for r in table["rows"]:
            w.writerow([_g(r[c], "{:.10g}") for c in cols])


def _cost(c: dict, rows: List[dict]) -> str:
    if c["how"] == "not_reached":
        return "not reached"
    if c["how"] == "upper_bound":
        return f"≤ {c['cost']:.3g} s (already at {rows[c['level']]['resolution']})"
    return f"{c['cost']:.3g} s"


def markdown(study: dict, table: dict) -> str:
    ms = study["metrics"]
    lines = [f"# Study `{study['name']}`: scene `{study['scene']}`", ""]
    if study["description"]:
        lines += [study["description"], ""]
    lines += ["References: " + "; ".join(f"{_label(m)}: {table['references'][m['key']]['kind']}"
                                         + ("" if table["references"][m["key"]]["value"] is None else f" = {table['references'][m['key']]['value']:.6g}")
                                         for m in ms), ""]
    head = ["solver", "resolution", "particles / cells", "steps", "wall s", "CPU s", "CPU s cumulative", "CPU source", "threads"]
    for m in ms:
        head += [_label(m), "error"]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in table["rows"]:
        cells = [r["solver"], r["resolution"] + (f" (from {r['init_from']})" if r["init_from"] else ""), _g(r["size"]), _g(r["steps"]),
                 _g(r["wall_seconds"], "{:.1f}"), _g(r["cpu_seconds"], "{:.1f}"), _g(r["cpu_seconds_cumulative"], "{:.1f}"), r["cpu_source"], _g(r["threads"])]
        for m in ms:
            cells += [_g(r[m["key"]], "{:.5g}"), _g(r[m["key"] + "_error"], "{:+.2%}")]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "Per solver: observed order (least squares of log |error| on log h over the ladder; h = Δx for SPH, "
              "cells^(−1/2) for OpenFOAM), Roache's GCI of the finest level over the three finest (Celik et al. 2008; "
              "its own order p), and the cumulative CPU seconds at which |error| reaches 3% and 1% (log–log interpolation "
              "on the solver's own curve).", "",
              "| solver | metric | observed order | GCI fine | p (3 finest) | CPU to 3% | CPU to 1% |", "|---|---|---|---|---|---|---|"]
    srows = {sv: [r for r in table["rows"] if r["solver"] == sv] for sv in study["solvers"]}
    for (sv, k), c in table["convergence"].items():
        m = next(x for x in ms if x["key"] == k)
        lines.append(f"| {sv} | {_label(m)} | {_g(c['order'], '{:.2f}')} | {_g(c.get('gci_fine'), '{:.2%}')}{' (oscillatory)' if c.get('oscillatory') else ''} | "
                     f"{_g(c.get('gci_p'), '{:.2f}')} | {_cost(c['cpu_to_0.03'], srows[sv])} | {_cost(c['cpu_to_0.01'], srows[sv])} |")
    notes = sorted({r["cpu_source"] for r in table["rows"]})
    lines += ["", "CPU source: " + "; ".join({
        "measured": "measured = user + system seconds of the solver's process (os.wait4), summed over its segments",
        "wall×threads": "wall×threads = the run's wall seconds times its threads (summary.json; an upper bound of its CPU, not measured)",
        "measured (ExecutionTime)": "measured (ExecutionTime) = OpenFOAM's ExecutionTime, the CPU seconds of its serial process",
    }.get(n, n) for n in notes) + ". Cumulative CPU adds the runs a run started from (`from`).", ""]
    return "\n".join(lines)


def _label(m: dict) -> str:
    base = LABELS.get(m["name"], m["name"])
    if m["at"] is None:
        return base
    var = {"front_x": "T", "t_mean": "t*", "q_0": "t*", "q_1": "t*"}.get(m["name"], "t")
    return f"{base} at {var} = {m['at']:g}"


def pareto(study: dict, table: dict, path: str) -> None:
    """|error| against cumulative CPU seconds, log–log, one panel per metric, each point
    labelled by its resolution."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ms = study["metrics"]
    ncol = min(len(ms), 2)
    nrow = -(-len(ms) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(6.0 * ncol, 4.6 * nrow), squeeze=False)
    for ax in axes.flat[len(ms):]:
        ax.set_visible(False)
    style = {"sph": ("o-", "C0", "SPH"), "openfoam": ("s--", "C3", "OpenFOAM")}
    for ax, m in zip(axes.flat, ms):
        k = m["key"]
        for sv in study["solvers"]:
            rr = [r for r in table["rows"] if r["solver"] == sv and math.isfinite(r[k + "_error"]) and r[k + "_error"] != 0]
            if not rr:
                continue
            x = [r["cpu_seconds_cumulative"] for r in rr]
            y = [abs(r[k + "_error"]) for r in rr]
            mk, col, lab = style[sv]
            src = sorted({r["cpu_source"] for r in rr})
            ax.plot(x, y, mk, color=col, label=f"{lab} (CPU: {', '.join(src)})")
            for r, xi, yi in zip(rr, x, y):
                ax.annotate(r["resolution"], (xi, yi), textcoords="offset points", xytext=(5, 4), fontsize=8, color=col)
        for lvl in (0.01, 0.03):
            ax.axhline(lvl, color="0.5", lw=0.7, ls=":")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("CPU seconds (cumulative)")
        ax.set_ylabel("|relative error|")
        ax.set_title(f"{_label(m)}; reference: {table['references'][k]['kind']}", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"{study['name']}: error against cost")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def collect(study: dict, out_dir: Optional[str] = None) -> dict:
    out_dir = out_dir or os.path.join("studies", study["name"])
    records = []
    for sv, s in study["solvers"].items():
        for lv in s["levels"]:
            records.append(read_json(os.path.join(run_dir(study, sv, lv), "run.json")))
    values = {(r["solver"], r["level"]): metric_values(study, r) for r in records}
    table = build_table(study, records, values)
    os.makedirs(out_dir, exist_ok=True)
    write_csv(study, table, os.path.join(out_dir, "results.csv"))
    with open(os.path.join(out_dir, "results.md"), "w") as fh:
        fh.write(markdown(study, table))
    pareto(study, table, os.path.join(out_dir, "pareto.png"))
    return table


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("check").add_argument("study")
    p = sub.add_parser("run-sph")
    p.add_argument("study")
    p.add_argument("level")
    p.add_argument("--threads", type=int)
    p = sub.add_parser("run-openfoam")
    p.add_argument("study")
    p.add_argument("mesh")
    p = sub.add_parser("import")
    p.add_argument("study")
    p.add_argument("solver", choices=["sph", "openfoam"])
    p.add_argument("level")
    p = sub.add_parser("collect")
    p.add_argument("study")
    a = ap.parse_args(argv)
    os.chdir(REPO)
    try:
        st = load_study(a.study)
        if a.cmd == "check":
            n = sum(len(s["levels"]) for s in st["solvers"].values())
            print(f"{a.study}: valid ({n} runs, metrics {', '.join(m['key'] for m in st['metrics'])})")
        elif a.cmd == "run-sph":
            run_sph(st, a.level, a.threads)
        elif a.cmd == "run-openfoam":
            run_openfoam(st, a.mesh)
        elif a.cmd == "import":
            import_run(st, a.solver, a.level)
        else:
            collect(st)
    except StudyError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
