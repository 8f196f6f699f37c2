#!/usr/bin/env python3
"""Run one dam-break reference case (standard library only; called by CASE/run_case.sh).

    run_dam_break.py --case dam_break_cylinder|dam_break|... --mesh coarse|medium|fine|smoke
                     [--t-end T | --t-star-end TS] [--resume] [--max-co C] [--no-vtk]
                     [--extract-only] [--wet-alpha A] [--column W H (dam_break_pysph)]
    run_dam_break.py --case heat_pool --variant pool|film --mesh coarse|medium|fine|smoke|n<N>
                     [--max-dt DT] [the options above]

Scratch: $OF_WORK_ROOT/CASE-MESH/ (heat_pool: CASE-VARIANT-MESH/; default openfoam_ref/work/).
Results: $OF_RESULTS_ROOT/CASE/MESH/ (heat_pool: CASE/VARIANT/MESH/; default
openfoam_ref/results/). --max-dt other than the default 0.01 s appends _dt<DT> to MESH in both,
--column W H appends _column<W>x<H>.
--wet-alpha A (heated scenes; default 0.5, the interface): the heated faces take heat where
their cell holds alpha > A, and the water route's diffusivity is (rho_w - rho_a) kappa
min(1, alpha/A); another A appends _a<A> to MESH in both and puts the results under CASE_wet/
(so that the comparisons that read every mesh folder of CASE/ keep to the default set-up).

The run is split into segments that end exactly at the paper's t* values (and at t_end):
each segment restarts interFoam from the latest time directory with endTime = the next stop
and a write interval (about 0.02 s; 0.005 s for the plain dam break) that divides the segment,
so that a field directory exists at every t*. An interrupted run is continued with --resume (startFrom latestTime).
"""
import argparse
import glob
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import dam_break_case as dbc  # noqa: E402
import dam_break_post as post  # noqa: E402


def log(msg):
    print("[%s] %s" % (time.strftime("%H:%M:%S"), msg), flush=True)


def run(cmd, cwd, logname, append=False):
    logf = os.path.join(cwd, logname)
    with open(logf, "a" if append else "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT,
                           env=dict(os.environ, PWD=os.path.abspath(cwd)))
    if r.returncode != 0:
        sys.stderr.write("run_dam_break: step '%s' failed (exit %d), see %s\n"
                         % (" ".join(cmd), r.returncode, logf))
        sys.exit(1)


def significant_digits(name):
    """Significant digits of a time directory's name ("1.2992751458685": 14)."""
    mantissa = name.lower().split("e")[0].lstrip("+-").replace(".", "")
    return len(mantissa.lstrip("0")) or 1


def set_control(case_dir, end_time, write_interval, restart_dir=None):
    """endTime and writeInterval of the next interFoam call. interFoam lengthens the names of
    its time directories when a write interval needs more digits, but reads a restart with the
    controlDict's timePrecision: it is raised to the restart directory's digits."""
    p = os.path.join(case_dir, "system/controlDict")
    lines = open(p).read().split("\n")
    for i, l in enumerate(lines):
        if l.startswith("endTime "):
            lines[i] = "endTime         %.10g;" % end_time
        elif l.startswith("writeInterval "):
            lines[i] = "writeInterval   %.12g;" % write_interval
        elif l.startswith("timePrecision ") and restart_dir is not None:
            now = int(l.split()[1].rstrip(";"))
            lines[i] = "timePrecision   %d;" % max(now, significant_digits(restart_dir))
    open(p, "w").write("\n".join(lines))


def restore_transported(case_dir, tdir):
    """Before a restart from time directory tdir: the solver wrote the transported fields
    (thetaW, ...) one step before their function object's last transport; <field>End, written
    by the function objects after it, holds the current values. Put its internalField into
    <field> (keeping <field>'s boundary conditions). Returns the fields restored."""
    import re
    pat = re.compile(r"internalField\s+(?:uniform[^;]*;|nonuniform\s+List<scalar>\s*\d+\s*\(.*?\)\s*;)",
                     re.S)
    done = []
    for f in dbc.TRANSPORTED:
        src = os.path.join(case_dir, tdir, f + "End")
        dst = os.path.join(case_dir, tdir, f)
        if not (os.path.isfile(src) and os.path.isfile(dst)):
            continue
        m_src = pat.search(open(src).read())
        text = open(dst).read()
        m_dst = pat.search(text)
        if not (m_src and m_dst):
            continue
        open(dst, "w").write(text[:m_dst.start()] + m_src.group(0) + text[m_dst.end():])
        os.remove(src)
        done.append(f)
    return done


def stops(scene, t_end):
    ts = [dbc.t_of_tstar(s, scene) for s in dbc.T_STARS[scene]]
    out = [t for t in ts if t < t_end - 1e-9]
    out.append(t_end)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", required=True, choices=sorted(dbc.CASE_NAMES) + [dbc.POOL_CASE])
    ap.add_argument("--variant", default=None, help="heat_pool: %s" % "|".join(dbc.POOL_SCENES))
    ap.add_argument("--mesh", required=True,
                    help="coarse, medium, fine, smoke (heat_pool also n<N>: N cells across the depth)")
    ap.add_argument("--t-end", type=float, default=None, help="simulated end time (s)")
    ap.add_argument("--t-star-end", type=float, default=None,
                    help="end time as t* (e.g. 47.63 for the calm state of the single cylinder)")
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--max-co", type=float, default=0.5)
    ap.add_argument("--max-dt", type=float, default=dbc.MAX_DT, help="maxDeltaT (s)")
    ap.add_argument("--wet-alpha", type=float, default=None,
                    help="wet threshold A of the heated faces and the water route's D' "
                         "(heated scenes, 0 < A < 1; default %g)" % dbc.WET_ALPHA)
    ap.add_argument("--column", type=float, nargs=2, metavar=("WIDTH", "HEIGHT"), default=None,
                    help="dam_break_pysph: the water column (m) instead of 1 x 2, e.g. PySPH's "
                         "particles' 1.03 2.03; results in <mesh>_column<W>x<H>")
    ap.add_argument("--no-vtk", action="store_true")
    ap.add_argument("--extract-only", action="store_true")
    a = ap.parse_args(argv)

    try:
        scene = dbc.scene_of(a.case, a.variant)
        h = dbc.mesh_spacing(scene, a.mesh)
    except ValueError as e:
        ap.error(str(e))
    if not a.max_dt > 0:
        ap.error("--max-dt must be positive (got %g)" % a.max_dt)
    if a.wet_alpha is not None and not dbc.heated(scene):
        ap.error("--wet-alpha: case %s has no heated patches" % a.case)
    if a.wet_alpha is None:
        a.wet_alpha = dbc.WET_ALPHA
    wet = a.wet_alpha != dbc.WET_ALPHA
    try:
        dbc.check_wet_alpha(a.wet_alpha)
    except ValueError as e:
        ap.error(str(e))
    if a.column is not None:
        try:
            a.column = dbc.column_of(scene, a.column)
        except ValueError as e:
            ap.error(str(e))
    ref_dir = os.environ.get("OF_REF_DIR", os.path.dirname(HERE))
    work_root = os.environ.get("OF_WORK_ROOT", os.path.join(ref_dir, "work"))
    res_root = os.environ.get("OF_RESULTS_ROOT", os.path.join(ref_dir, "results"))
    mesh = a.mesh + ("" if a.max_dt == dbc.MAX_DT else "_dt%g" % a.max_dt) \
        + ("_a%g" % a.wet_alpha if wet else "") \
        + ("_column%gx%g" % a.column if a.column is not None else "")
    res_case = a.case + ("_wet" if wet else "")
    if a.variant is None:
        wd = os.path.join(work_root, "%s-%s" % (a.case, mesh))
        rd = os.path.join(res_root, res_case, mesh)
    else:
        wd = os.path.join(work_root, "%s-%s-%s" % (a.case, a.variant, mesh))
        rd = os.path.join(res_root, res_case, a.variant, mesh)
    if a.t_end is not None:
        t_end = a.t_end
    elif a.t_star_end is not None:
        t_end = dbc.t_of_tstar(a.t_star_end, scene)
    else:
        t_end = dbc.default_t_end(scene)

    if not a.extract_only:
        fresh = not (a.resume and os.path.isfile(os.path.join(wd, "constant/polyMesh/owner")))
        if fresh:
            if os.path.isdir(wd):
                shutil.rmtree(wd)
            os.makedirs(wd)
            info = dbc.write_case(wd, scene, h, t_end, a.max_co, a.max_dt, a.wet_alpha, a.column)
            info.update(mesh=mesh, case=a.case)
            json.dump(info, open(os.path.join(wd, "case_info.json"), "w"), indent=1)
            log("%s %s: meshing in %s" % (a.case, mesh, wd))
            run(["sh", "./mesh.sh"], wd, "log.mesh")
            run(["setFields"], wd, "log.setFields")
            run(["postProcess", "-func", "writeCellCentres", "-time", "0"], wd, "log.writeCellCentres")
            run(["postProcess", "-func", "writeCellVolumes", "-time", "0"], wd, "log.writeCellVolumes")
        else:
            info = json.load(open(os.path.join(wd, "case_info.json")))
            info["t_end"] = t_end
            json.dump(info, open(os.path.join(wd, "case_info.json"), "w"), indent=1)
            log("%s %s: resuming in %s" % (a.case, mesh, wd))
        for stop in stops(scene, t_end):
            td = post.time_dirs(wd)
            latest = td[-1][0] if td else 0.0
            if latest >= stop - 1e-7:
                continue
            if td and latest > 0:
                restored = restore_transported(wd, td[-1][1])
                if restored:
                    log("restart at %s: %s from the end-of-step copies" % (td[-1][1], " ".join(restored)))
            n = max(1, int(round((stop - latest) / dbc.WRITE_DT[dbc.kind(scene)])))
            set_control(wd, stop, (stop - latest) / n, td[-1][1] if td else None)
            log("interFoam %.6f -> %.6f (t* %.3f), %d writes" % (latest, stop, dbc.tstar_of_t(stop, scene), n))
            run(["interFoam"], wd, "log.interFoam", append=True)
        open(os.path.join(wd, "run_complete"), "w").write("%.10g\n" % t_end)
        if not a.no_vtk:
            # the snapshots at the paper's t*; a scene without them: the final time
            names = ",".join(d for _, _, d in post.snapshot_dirs(wd, scene)) \
                or post.time_dirs(wd)[-1][1]
            if names:
                fields = "alpha.water U p p_rgh" + (" thetaW thetaM" if dbc.heated(scene) else "")
                run(["foamToVTK", "-time", names, "-fields", "(%s)" % fields], wd, "log.foamToVTK")
    log("extracting observables into %s" % rd)
    post.extract(wd, rd, scene, a.case, mesh)
    log("done")


if __name__ == "__main__":
    main()
