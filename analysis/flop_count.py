#!/usr/bin/env python3
"""Floating-point operations executed by a program, from callgrind's per-instruction counts and
the disassembly of the objects that ran.

    python analysis/flop_count.py count CALLGRIND_OUT --binary BIN [--binary LIB ...]
        [--with-libraries] [--summary RUN/summary.json] [--out counts.json]
    python analysis/flop_count.py per-step SHORT.json LONG.json [--out per_step.json] [--csv rows.csv]

`count`: CALLGRIND_OUT from `valgrind --tool=callgrind --dump-instr=yes`; each executed
instruction address of an object given by `--binary` (matched to callgrind's `ob=` by file name;
`--with-libraries` adds every other object of the profile that exists on this machine) is looked
up in `objdump -d --no-show-raw-insn` of it and classified. FLOPs are counted per lane:
add, sub, mul, div, sqrt, min, max (and addsub, hadd, hsub, rcp, rsqrt) = 1, fused multiply-add
= 2; div and sqrt count 1 FLOP. Lanes: scalar sd/ss = 1, packed pd = register bits / 64, ps =
bits / 32 (xmm 128, ymm 256, zmm 512). x87 arithmetic counts 1 per instruction. Moves,
shuffles, conversions, compares, bitwise and rounding of FP registers are counted as
instructions, not FLOPs. The FLOPs of a `--binary` object are also put to source functions and
lines (`addr2line -i`: the innermost inlined frame outside the Rust standard library and the
registry crates); `--no-source` skips that. `--summary` records the run's steps and particle
counts.

`per-step`: the difference of two counts of the same case that differ only in their step count,
divided by the difference in particle-steps (fluid particles at the start × steps, and fluid +
wall); set-up and output cancel.
"""
from __future__ import annotations

import argparse
import csv
import json
import os
import re
import subprocess
import sys
from collections import defaultdict
from typing import Dict, Iterable, List, Optional, Tuple

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402

CONVENTION = ("FLOPs per lane: add/sub/mul/div/sqrt/min/max (and addsub, hadd, hsub, rcp, rsqrt) "
              "= 1, FMA = 2; div and sqrt = 1 FLOP; lanes: sd/ss = 1, pd = bits/64, ps = bits/32 "
              "(xmm 128, ymm 256, zmm 512); x87 arithmetic = 1 per instruction; moves, shuffles, "
              "conversions, compares, bitwise and rounding are not FLOPs")

PREFIXES = {"lock", "rep", "repz", "repe", "repnz", "repne", "bnd", "notrack", "data16",
            "addr32", "cs", "ds", "es", "ss", "fs", "gs", "xacquire", "xrelease"}

_FMA = re.compile(r"^vf(?:n?m(?:add|sub)|maddsub|msubadd)(?:132|213|231)?(sd|ss|pd|ps|sh|ph)$")
_ARITH = re.compile(r"^(add|sub|mul|div|sqrt|min|max|addsub|hadd|hsub|rcp|rsqrt)(sd|ss|pd|ps|sh|ph)$")
_X87_ARITH = re.compile(r"^fi?(add|subr?|mul|divr?)[psl]?$|^f(sqrt|prem1?|scale|2xm1|yl2x|yl2xp1"
                        r"|sin|cos|sincos|ptan|patan)$")
_COMPARE = re.compile(r"^(u?comis[sd]|cmp[a-z_]*(sd|ss|pd|ps))$")
_LOGIC = re.compile(r"^(and|andn|or|xor)(pd|ps)$")
_ROUND = re.compile(r"^(round(sd|ss|pd|ps)|rndscale(sd|ss|pd|ps))$")
_SHUFFLE = re.compile(r"^(unpck[hl](pd|ps)|shuf(pd|ps)|blendv?(pd|ps)|perm|insertf|extractf|inserti"
                      r"|extracti|insertps|extractps|broadcast|movddup|movs[lh]dup|movhlps|movlhps"
                      r"|movmsk(pd|ps)|maskmov|gather)")
_OP = {"add": "add/sub", "sub": "add/sub", "addsub": "add/sub", "hadd": "add/sub", "hsub": "add/sub",
       "mul": "mul",
       "div": "div", "sqrt": "sqrt", "min": "minmax", "max": "minmax", "rcp": "rcp",
       "rsqrt": "rcp"}
_PRECISION = {"sd": ("f64", 64), "pd": ("f64", 64), "ss": ("f32", 32), "ps": ("f32", 32),
              "sh": ("f16", 16), "ph": ("f16", 16)}


def register_bits(operands: str) -> int:
    """The widest vector register named in the operands: 512, 256 or 128 (also for none)."""
    if "%zmm" in operands:
        return 512
    if "%ymm" in operands:
        return 256
    return 128


def classify(mnemonic: str, operands: str) -> dict:
    """The class of one instruction (AT&T syntax, as objdump prints it).

    Returns {"class": "fp_arith", "op", "precision", "lanes", "flops"} for FP arithmetic,
    {"class": "fp_move" | "fp_shuffle" | "fp_convert" | "fp_compare" | "fp_logic" |
    "fp_round" | "x87_other" | "simd_integer" | "other"} otherwise."""
    vec = "%xmm" in operands or "%ymm" in operands or "%zmm" in operands
    m = mnemonic
    f = _FMA.match(m)
    if f:
        return _arith("fma", f.group(1), operands, 2)
    base = m[1:] if m.startswith("v") and len(m) > 1 else m
    a = _ARITH.match(base)
    if a and vec:
        return _arith(_OP[a.group(1)], a.group(2), operands, 1)
    if _X87_ARITH.match(m):
        return {"class": "fp_arith", "op": "x87", "precision": "x87", "lanes": 1, "flops": 1}
    if m.startswith("f") and not m.startswith(("fxsave", "fxrstor")) and not vec:
        return {"class": "x87_other"}
    if not vec:
        return {"class": "other"}
    if base.startswith("cvt"):
        return {"class": "fp_convert"}
    if _COMPARE.match(base):
        return {"class": "fp_compare"}
    if _LOGIC.match(base):
        return {"class": "fp_logic"}
    if _ROUND.match(base):
        return {"class": "fp_round"}
    if _SHUFFLE.match(base):
        return {"class": "fp_shuffle"}
    if base.startswith("mov"):
        return {"class": "fp_move"}
    if base.startswith("p"):
        return {"class": "simd_integer"}
    return {"class": "other"}


def _arith(op: str, suffix: str, operands: str, per_lane: int) -> dict:
    precision, bits = _PRECISION[suffix]
    lanes = 1 if suffix[0] == "s" else register_bits(operands) // bits
    return {"class": "fp_arith", "op": op, "precision": precision, "lanes": lanes,
            "flops": per_lane * lanes}


_INSN = re.compile(r"^\s*([0-9a-f]+):\t(.*)$")


def parse_objdump(lines: Iterable[str], wanted: Optional[set] = None) -> Dict[int, Tuple[str, str]]:
    """address -> (mnemonic, operands) from `objdump -d --no-show-raw-insn` text; only the
    addresses in `wanted` when given. Prefixes (lock, rep, bnd, notrack, ...) are dropped."""
    out: Dict[int, Tuple[str, str]] = {}
    for line in lines:
        mt = _INSN.match(line)
        if not mt:
            continue
        addr = int(mt.group(1), 16)
        if wanted is not None and addr not in wanted:
            continue
        text = mt.group(2).split("#")[0].strip()
        parts = text.split(None, 1)
        while parts and parts[0] in PREFIXES:
            parts = parts[1].split(None, 1) if len(parts) > 1 else []
        if not parts:
            out[addr] = ("", "")
            continue
        out[addr] = (parts[0], parts[1].strip() if len(parts) > 1 else "")
    return out


def _name(table: dict, value: str) -> str:
    """Callgrind name compression: "(id) name" defines, "(id)" refers."""
    m = re.match(r"^\((\d+)\)\s*(.*)$", value)
    if not m:
        return value.strip()
    if m.group(2):
        table[m.group(1)] = m.group(2)
        return m.group(2)
    return table[m.group(1)]


def _number(s: str) -> int:
    return int(s, 16) if s[:2] in ("0x", "0X") else int(s)


def _subpositions(fields: List[str], last: List[int]) -> List[int]:
    """Absolute subpositions of a cost line: "*" the last one, "+n"/"-n" relative to it."""
    pos = []
    for f, prev in zip(fields, last):
        if f == "*":
            pos.append(prev)
        elif f[0] == "+":
            pos.append(prev + _number(f[1:]))
        elif f[0] == "-":
            pos.append(prev - _number(f[1:]))
        else:
            pos.append(_number(f))
    return pos


def parse_callgrind(lines: Iterable[str], event: str = "Ir") -> dict:
    """Self cost of `event` per (object, function, instruction address) of a callgrind.out file
    written with --dump-instr=yes. Call cost lines (after `calls=`) are inclusive costs of the
    callee and are left out; their positions still count for the relative subpositions.

    Returns {"costs": {(ob, fn): {addr: cost}}, "total": sum, "totals": the file's totals or
    summary line (None if absent)}."""
    names = {"ob": {}, "fl": {}, "fn": {}}
    kind = {"ob": "ob", "cob": "ob", "fl": "fl", "fi": "fl", "fe": "fl", "cfi": "fl", "cfl": "fl",
            "jfi": "fl", "fn": "fn", "cfn": "fn", "jfn": "fn"}
    positions = ["line"]
    ev_index = None
    ob = fn = ""
    last = [0, 0]
    in_call = False
    costs: Dict[Tuple[str, str], Dict[int, int]] = defaultdict(lambda: defaultdict(int))
    total = 0
    totals = None
    for raw in lines:
        line = raw.rstrip("\n")
        if not line or line[0] == "#":
            continue
        c = line[0]
        if c.isdigit() or c in "+-*":
            if ev_index is None:
                raise ValueError("callgrind: cost line before the events: header")
            fields = line.split()
            npos = len(positions)
            pos = _subpositions(fields[:npos], last)
            last = pos
            if in_call:
                in_call = False
                continue
            k = npos + ev_index
            v = int(fields[k]) if k < len(fields) else 0
            if v:
                costs[(ob, fn)][pos[0]] += v
                total += v
            continue
        key, sep, value = line.partition("=")
        if sep and key in kind:
            n = _name(names[kind[key]], value)
            if key == "ob":
                ob = n
            elif key == "fn":
                fn = n
            continue
        if line.startswith("calls="):
            in_call = True
            continue
        if line.startswith(("jump=", "jcnd=")):
            continue
        hkey, hsep, hval = line.partition(":")
        if hsep:
            hkey = hkey.strip()
            if hkey == "positions":
                positions = hval.split()
                if not positions or positions[0] != "instr":
                    raise ValueError("callgrind: positions without instr (run with --dump-instr=yes)")
                last = [0] * len(positions)
            elif hkey == "events":
                evs = hval.split()
                if event not in evs:
                    raise ValueError("callgrind: no %s event" % event)
                ev_index = evs.index(event)
            elif hkey in ("totals", "summary") and ev_index is not None:
                vals = hval.split()
                if hkey == "totals" or totals is None:
                    totals = int(vals[ev_index])
    if positions[0] != "instr":
        raise ValueError("callgrind: positions without instr (run with --dump-instr=yes)")
    return {"costs": {k: dict(v) for k, v in costs.items()}, "total": total, "totals": totals}


def count(costs: Dict[Tuple[str, str], Dict[int, int]],
          disassembly: Dict[str, Dict[int, Tuple[str, str]]],
          frames: Optional[Dict[Tuple[str, int], Tuple[str, str, str]]] = None) -> dict:
    """The FLOPs and instruction classes of the executed instructions. `disassembly`: object
    name (as callgrind's ob=) -> parse_objdump of it; instructions of other objects are
    counted as `not_disassembled`, addresses missing from a disassembly as `not_found`.
    `frames`: (object, address) -> the source (function, file, line) the FLOPs of that
    address are put to (`own_frame`); others go to callgrind's function, line "?"."""
    frames = frames or {}
    source: Dict[Tuple[str, str], List[int]] = defaultdict(lambda: [0, 0])
    lines_src: Dict[Tuple[str, str], int] = defaultdict(int)
    instructions = 0
    by_object: Dict[str, int] = defaultdict(int)
    not_disassembled = not_found = 0
    flops: Dict[str, int] = defaultdict(int)
    flops_by_width: Dict[str, int] = defaultdict(int)
    flops_by_op: Dict[str, int] = defaultdict(int)
    classes: Dict[str, int] = defaultdict(int)
    mnemonics: Dict[str, List[int]] = defaultdict(lambda: [0, 0])
    functions: Dict[Tuple[str, str], List[int]] = defaultdict(lambda: [0, 0, 0])
    memo: Dict[Tuple[str, str], dict] = {}
    for (ob, fn), per_addr in costs.items():
        dis = disassembly.get(ob)
        fsum = functions[(ob, fn)]
        for addr, n in per_addr.items():
            instructions += n
            by_object[ob] += n
            fsum[0] += n
            if dis is None:
                not_disassembled += n
                continue
            insn = dis.get(addr)
            if insn is None:
                not_found += n
                continue
            c = memo.get(insn)
            if c is None:
                c = memo[insn] = classify(*insn)
            classes[c["class"]] += n
            if c["class"] == "fp_arith":
                fl = n * c["flops"]
                flops[c["precision"]] += fl
                flops_by_width["%sx%d" % (c["precision"], c["lanes"])] += fl
                flops_by_op["%s %s" % (c["precision"], c["op"])] += fl
                fsum[1] += fl
                fsum[2] += n
                sfn, sfile, sline = frames.get((ob, addr), (fn, os.path.basename(ob), "?"))
                src = source[(sfn, sfile)]
                src[0] += fl
                src[1] += n
                lines_src[(sfile, sline)] += fl
            if c["class"] != "other":
                mn = mnemonics["%s %s" % (c["class"], insn[0])]
                mn[0] += n
                mn[1] += n * c.get("flops", 0)
    total_flops = sum(flops.values())
    fn_rows = [{"function": fn, "object": os.path.basename(ob), "flops": v[1],
                "fp_arith_instructions": v[2], "instructions": v[0]}
               for (ob, fn), v in functions.items()]
    fn_rows.sort(key=lambda r: (-r["flops"], -r["instructions"], r["function"]))
    src_rows = [{"function": k[0], "file": k[1], "flops": v[0], "fp_arith_instructions": v[1]}
                for k, v in source.items()]
    src_rows.sort(key=lambda r: (-r["flops"], r["function"], r["file"]))
    line_rows = [{"line": "%s:%s" % k, "flops": v} for k, v in lines_src.items()]
    line_rows.sort(key=lambda r: (-r["flops"], r["line"]))
    return {
        "convention": CONVENTION,
        "instructions": instructions,
        "instructions_by_object": dict(sorted(((os.path.basename(k), v) for k, v in by_object.items()),
                                              key=lambda kv: -kv[1])),
        "not_disassembled": not_disassembled,
        "not_found": not_found,
        "flops": total_flops,
        "flops_by_precision": dict(sorted(flops.items())),
        "flops_by_width": dict(sorted(flops_by_width.items())),
        "flops_by_op": dict(sorted(flops_by_op.items(), key=lambda kv: -kv[1])),
        "instructions_by_class": dict(sorted(classes.items(), key=lambda kv: -kv[1])),
        "fp_arith_share": classes.get("fp_arith", 0) / instructions if instructions else 0.0,
        "mnemonics": {k: {"instructions": v[0], "flops": v[1]}
                      for k, v in sorted(mnemonics.items(), key=lambda kv: -kv[1][0])},
        "top_functions": fn_rows[:10],
        "top_source_functions": src_rows[:10],
        "top_source_lines": line_rows[:20],
        "functions": [r for r in fn_rows if r["flops"] > 0],
        "source_functions": src_rows,
        "source_lines": line_rows,
    }


def objdump(path: str, wanted: Optional[set] = None) -> Dict[int, Tuple[str, str]]:
    """parse_objdump of `objdump -d --no-show-raw-insn PATH`."""
    p = subprocess.run(["objdump", "-d", "--no-show-raw-insn", path], check=True,
                       capture_output=True, text=True)
    return parse_objdump(p.stdout.splitlines(), wanted)


_LIBRARY_SOURCE = ("/rustc/", "/.cargo/registry/", "/.cargo/git/")
_FILE_LINE = re.compile(r"^(.*):(\d+|\?)(?: \(discriminator \d+\))?$")


def short_path(path: str, root: Optional[str] = None) -> str:
    """A source path without machine prefixes: relative to `root` (default the repository,
    `common.REPO`) when under it, `rust:library/...` for the standard library,
    `crate-x.y.z/...` for a registry crate."""
    root = os.path.abspath(root or common.REPO)
    if path.startswith(root + os.sep):
        return os.path.relpath(path, root)
    m = re.match(r"^/rustc/[0-9a-f]+/(.*)$", path)
    if m:
        return "rust:" + m.group(1)
    m = re.match(r"^.*/\.cargo/(?:registry/src|git/checkouts)/[^/]+/(.*)$", path)
    if m:
        return m.group(1)
    return path


def parse_addr2line(lines: Iterable[str], addresses: List[int]) -> Dict[int, List[Tuple[str, str, str]]]:
    """address -> inlined frames [(function, file, line)], innermost first, from the output
    of `addr2line -a -f -i -C` given `addresses` in this order."""
    out: Dict[int, List[Tuple[str, str, str]]] = {}
    expect = {"0x%016x" % a: a for a in addresses}
    cur: Optional[int] = None
    fn: Optional[str] = None
    for raw in lines:
        line = raw.rstrip("\n")
        if fn is None and line in expect:
            cur = expect[line]
            out[cur] = []
            continue
        if cur is None:
            continue
        if fn is None:
            fn = line
            continue
        m = _FILE_LINE.match(line)
        out[cur].append((fn, m.group(1) if m else line, m.group(2) if m else "?"))
        fn = None
    return out


def own_frame(frames: List[Tuple[str, str, str]]) -> Optional[Tuple[str, str, str]]:
    """The innermost frame outside the Rust standard library and the registry crates, else the
    outermost (the compiled function); None without frames."""
    for f in frames:
        if f[1] not in ("??", "") and not any(s in f[1] for s in _LIBRARY_SOURCE):
            return f
    return frames[-1] if frames else None


def addr2line(path: str, addresses: List[int]) -> Dict[int, List[Tuple[str, str, str]]]:
    """parse_addr2line of `addr2line -a -f -i -C -e PATH` on the addresses."""
    text = "".join("0x%x\n" % a for a in addresses)
    p = subprocess.run(["addr2line", "-a", "-f", "-i", "-C", "-e", path], input=text, check=True,
                       capture_output=True, text=True)
    return parse_addr2line(p.stdout.splitlines(), addresses)


def summary_counts(path: str) -> dict:
    """steps, fluid particles (at the start) and wall particles of a run's summary.json."""
    s = common.read_summary(path)
    return {"case": s["case"], "steps": s["steps"], "particles": s["particles"],
            "wall_particles": s["wall_particles"], "t_end": s["t_end"], "threads": s["threads"],
            "neighbour_list_builds": s["neighbour_list_builds"]}


def per_step(short: dict, long: dict) -> dict:
    """(long − short) per particle-step of two `count` outputs with a `run` (summary_counts)."""
    a, b = short["run"], long["run"]
    for k in ("case", "particles", "wall_particles"):
        if a[k] != b[k]:
            raise ValueError("per-step: the runs differ in %s (%r, %r)" % (k, a[k], b[k]))
    steps = b["steps"] - a["steps"]
    if steps <= 0:
        raise ValueError("per-step: the second run must have more steps")
    fluid = a["particles"] * steps
    both = (a["particles"] + a["wall_particles"]) * steps

    def d(key):
        return long[key] - short[key]

    def dd(key):
        ks = set(short[key]) | set(long[key])
        return {k: long[key].get(k, 0) - short[key].get(k, 0) for k in ks}

    flops = d("flops")
    instr = d("instructions")
    classes = dd("instructions_by_class")
    fa = {(r["object"], r["function"]): r for r in short["functions"]}
    rows = []
    for r in long["functions"]:
        s = fa.get((r["object"], r["function"]), {"flops": 0, "instructions": 0})
        rows.append({"function": r["function"], "object": r["object"],
                     "flops_per_fluid_particle_step": (r["flops"] - s["flops"]) / fluid,
                     "share_of_flops": (r["flops"] - s["flops"]) / flops if flops else 0.0})
    rows.sort(key=lambda r: -r["flops_per_fluid_particle_step"])
    sa = {(r["function"], r["file"]): r["flops"] for r in short.get("source_functions", [])}
    src_rows = [{"function": r["function"], "file": r["file"],
                 "flops_per_fluid_particle_step": (r["flops"] - sa.get((r["function"], r["file"]), 0)) / fluid,
                 "share_of_flops": (r["flops"] - sa.get((r["function"], r["file"]), 0)) / flops if flops else 0.0}
                for r in long.get("source_functions", [])]
    src_rows.sort(key=lambda r: -r["flops_per_fluid_particle_step"])
    la = {r["line"]: r["flops"] for r in short.get("source_lines", [])}
    line_rows = [{"line": r["line"], "flops_per_fluid_particle_step": (r["flops"] - la.get(r["line"], 0)) / fluid}
                 for r in long.get("source_lines", [])]
    line_rows.sort(key=lambda r: -r["flops_per_fluid_particle_step"])

    mnemonics = {}
    for k, v in long["mnemonics"].items():
        s = short["mnemonics"].get(k, {"instructions": 0, "flops": 0})
        mnemonics[k] = {"instructions": (v["instructions"] - s["instructions"]) / fluid,
                        "flops": (v["flops"] - s["flops"]) / fluid}
    mnemonics = dict(sorted(mnemonics.items(), key=lambda kv: -kv[1]["instructions"]))

    def per(v, n):
        return {k: x / n for k, x in sorted(v.items(), key=lambda kv: -kv[1])}

    return {
        "convention": CONVENTION,
        "runs": {"short": a, "long": b},
        "steps": steps,
        "fluid_particle_steps": fluid,
        "fluid_and_wall_particle_steps": both,
        "instructions": instr,
        "flops": flops,
        "per_fluid_particle_step": {
            "flops": flops / fluid, "instructions": instr / fluid,
            "flops_by_precision": per(dd("flops_by_precision"), fluid),
            "flops_by_width": per(dd("flops_by_width"), fluid),
            "flops_by_op": per(dd("flops_by_op"), fluid),
            "instructions_by_class": per(classes, fluid)},
        "per_fluid_and_wall_particle_step": {"flops": flops / both, "instructions": instr / both},
        "fp_arith_share": classes.get("fp_arith", 0) / instr if instr else 0.0,
        "flops_per_instruction": flops / instr if instr else 0.0,
        "not_classified_instructions": d("not_disassembled") + d("not_found"),
        "mnemonics_per_fluid_particle_step": mnemonics,
        "top_functions": rows[:10],
        "top_source_functions": src_rows[:10],
        "top_source_lines": line_rows[:20],
    }


def per_step_rows(r: dict) -> List[Tuple[str, float, float]]:
    """(quantity, per fluid particle-step, per fluid + wall particle-step) rows of a per_step
    result: FLOPs in all and by width and operation, instructions in all and by class."""
    p = r["per_fluid_particle_step"]
    k = r["fluid_particle_steps"] / r["fluid_and_wall_particle_steps"]
    rows = [("flops", p["flops"], p["flops"] * k)]
    rows += [("flops " + w, v, v * k) for w, v in p["flops_by_width"].items()]
    rows += [("flops " + o, v, v * k) for o, v in p["flops_by_op"].items()]
    rows += [("instructions", p["instructions"], p["instructions"] * k)]
    rows += [("instructions " + c, v, v * k) for c, v in p["instructions_by_class"].items()]
    return rows


def run_count(path: str, binaries: List[str], with_libraries: bool = False,
              summary: Optional[str] = None, source: bool = True) -> dict:
    with open(path) as f:
        prof = parse_callgrind(f)
    costs = prof["costs"]
    objects = {ob for ob, _ in costs}
    chosen: Dict[str, str] = {}
    for b in binaries:
        match = [ob for ob in objects if os.path.basename(ob) == os.path.basename(b)]
        if not match:
            raise SystemExit("flop_count: %s ran no instruction in %s" % (b, path))
        for ob in match:
            chosen[ob] = b
    given = set(chosen)
    if with_libraries:
        for ob in objects:
            if ob not in chosen and os.path.isfile(ob):
                chosen[ob] = ob
    disassembly = {}
    for ob, b in chosen.items():
        wanted = {a for (o, _), per_addr in costs.items() if o == ob for a in per_addr}
        disassembly[ob] = objdump(b, wanted)
    frames: Dict[Tuple[str, int], Tuple[str, str, str]] = {}
    if source:
        for ob, b in chosen.items():
            if ob not in given:
                continue
            dis = disassembly[ob]
            addrs = sorted({a for (o, _), per_addr in costs.items() if o == ob for a in per_addr
                            if a in dis and classify(*dis[a])["class"] == "fp_arith"})
            for a, fr in addr2line(b, addrs).items():
                f = own_frame(fr)
                if f is not None:
                    frames[(ob, a)] = (f[0], short_path(f[1]), f[2])
    out = count(costs, disassembly, frames)
    out["callgrind_total"] = prof["total"]
    out["callgrind_totals_line"] = prof["totals"]
    out["disassembled"] = sorted(os.path.basename(ob) for ob in chosen)
    if summary:
        out["run"] = summary_counts(summary)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("count", help="FLOPs of one callgrind.out")
    c.add_argument("callgrind")
    c.add_argument("--binary", action="append", required=True)
    c.add_argument("--with-libraries", action="store_true")
    c.add_argument("--summary")
    c.add_argument("--no-source", action="store_true",
                   help="no addr2line attribution of the FLOPs to source functions and lines")
    c.add_argument("--out")
    p = sub.add_parser("per-step", help="FLOPs per particle-step from two counts")
    p.add_argument("short")
    p.add_argument("long")
    p.add_argument("--out")
    p.add_argument("--csv", help="the per_step_rows as CSV")
    args = ap.parse_args(argv)
    if args.cmd == "count":
        out = run_count(args.callgrind, args.binary, args.with_libraries, args.summary,
                        not args.no_source)
        if out["callgrind_totals_line"] is not None and out["callgrind_total"] != out["callgrind_totals_line"]:
            print("flop_count: self costs %d != totals %d" % (out["callgrind_total"],
                                                              out["callgrind_totals_line"]), file=sys.stderr)
            return 1
        short = {k: out[k] for k in ("instructions", "flops", "flops_by_precision", "flops_by_width",
                                     "fp_arith_share", "not_disassembled", "not_found")}
    else:
        out = per_step(common.read_json(args.short), common.read_json(args.long))
        if args.csv:
            with open(args.csv, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["quantity", "per_fluid_particle_step", "per_fluid_and_wall_particle_step"])
                for q, x, y in per_step_rows(out):
                    w.writerow([q, "%.1f" % x, "%.1f" % y])
        short = {k: out[k] for k in ("steps", "fluid_particle_steps", "per_fluid_particle_step",
                                     "per_fluid_and_wall_particle_step", "fp_arith_share")}
    text = json.dumps(out, indent=1)
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + "\n")
        print(json.dumps(short, indent=1))
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
