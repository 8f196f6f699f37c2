"""plot_frames.py on a tiny synthetic run directory with known answers: a frames.pvd and .vtu
frames written here in the solver's ASCII format (src/output.rs), a minimal case.toml."""
import math
import os
import struct

import numpy as np
import pytest

import plot_frames as pf

G, L = 9.81, 0.6
F = math.sqrt(G / L)            # t* = F t
DX = 0.05
CASE_TOML = """\
[case]
name = "tiny_cylinder"

[domain]
width = 1.0
height = 0.6
walls = ["left", "right", "bottom"]

[[fluid]]
min = [0.0, 0.0]
max = [0.3, 0.2]
temperature = 290.0

[[fluid]]
min = [0.5, 0.0]
max = [0.6, 0.1]
temperature = 310.0

[[body]]
shape = "circle"
center = [0.7, 0.2]
diameter = 0.1
temperature = 900.0

[[body]]
shape = "square"
center = [0.85, 0.2]
side = 0.08
temperature = 600.0

[material]
rho0 = 1000.0
nu = 1.0e-6
gravity = [0.0, -9.81]

[numerics]
dx = 0.05
h_over_dx = 2.0

[physics]
heat = {heat}

[output]
t_end = 1.0
interval = 0.01
t_star_length = 0.6
"""


# ------------------------------------------------------------------------- synthetic run
def _array(name, ty, comps, vals):
    vals = list(vals)
    lines = [" ".join(repr(v) if isinstance(v, float) else str(v) for v in vals[i:i + 12])
             for i in range(0, len(vals), 12)]
    return ('        <DataArray type="%s" Name="%s" NumberOfComponents="%d" format="ascii">\n'
            % (ty, name, comps) + "".join(l + "\n" for l in lines) + "        </DataArray>\n")


def write_vtu(path, x, y, kind, body, temperature=None, free_surface=None, vx=None, vy=None,
              pressure=None):
    """One frame as thermosph writes it: fluid first, then ghosts; one vertex cell each."""
    n = len(x)
    vx = np.zeros(n) if vx is None else vx
    vy = np.zeros(n) if vy is None else vy
    p = np.zeros(n) if pressure is None else pressure
    s = ['<?xml version="1.0"?>\n',
         '<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" '
         'header_type="UInt64">\n', "  <UnstructuredGrid>\n",
         '    <Piece NumberOfPoints="%d" NumberOfCells="%d">\n' % (n, n), "      <PointData>\n",
         _array("velocity", "Float64", 3, [float(c) for i in range(n) for c in (vx[i], vy[i], 0.0)]),
         _array("pressure", "Float64", 1, map(float, p)),
         _array("density", "Float64", 1, [1000.0] * n),
         _array("mass", "Float64", 1, [1000.0 * DX * DX] * n)]
    if temperature is not None:
        s.append(_array("temperature", "Float64", 1, map(float, temperature)))
    s.append(_array("kind", "Int32", 1, map(int, kind)))
    s.append(_array("body", "Int32", 1, map(int, body)))
    if free_surface is not None:
        s.append(_array("free_surface", "Int32", 1, map(int, free_surface)))
    s += ["      </PointData>\n", "      <Points>\n",
          _array("Points", "Float64", 3, [float(c) for i in range(n) for c in (x[i], y[i], 0.0)]),
          "      </Points>\n", "      <Cells>\n",
          _array("connectivity", "Int64", 1, range(n)),
          _array("offsets", "Int64", 1, range(1, n + 1)),
          _array("types", "UInt8", 1, [1] * n),
          "      </Cells>\n", "    </Piece>\n", "  </UnstructuredGrid>\n", "</VTKFile>\n"]
    with open(path, "w") as fh:
        fh.write("".join(s))


def particles(shift=0.0):
    """12 fluid (a 4 x 3 lattice), 5 ghosts of body 0, 3 tank-wall ghosts, 2 buffer."""
    fx, fy = np.meshgrid(DX / 2 + DX * np.arange(4) + shift, DX / 2 + DX * np.arange(3))
    fx, fy = fx.ravel(), fy.ravel()
    gx = 0.7 + 0.02 * np.cos(np.arange(5))
    gy = 0.2 + 0.02 * np.sin(np.arange(5))
    wx, wy = np.array([0.1, 0.2, 0.3]), np.full(3, -DX / 2)
    bx, by = np.array([0.95, 0.95]), np.array([0.05, 0.1])
    x = np.concatenate([fx, gx, wx, bx])
    y = np.concatenate([fy, gy, wy, by])
    kind = [0] * 12 + [1] * 5 + [1] * 3 + [2] * 2
    body = [-1] * 12 + [0] * 5 + [-1] * 3 + [-1] * 2
    temp = np.concatenate([np.linspace(290, 350, 12), np.full(5, 900.0), np.full(3, 300.0),
                           np.full(2, 300.0)])
    fs = [1 if j >= 8 else 0 for j in range(12)] + [0] * 10
    vx = np.concatenate([np.full(12, 3.0), np.zeros(10)])
    vy = np.concatenate([np.full(12, 4.0), np.zeros(10)])
    p = np.concatenate([np.linspace(-2000.0, 6000.0, 12), np.zeros(10)])
    return x, y, kind, body, temp, fs, vx, vy, p


# frame times: t* = 0, 2.43 (exact), 4.04 + 5e-4 (inside the tolerance), 5.85 (outside)
T_STARS = [0.0, 2.43, 4.04 + 5e-4, 5.85]


def write_run(d, heat=True):
    os.makedirs(os.path.join(d, "frames"), exist_ok=True)
    with open(os.path.join(d, "case.toml"), "w") as fh:
        fh.write(CASE_TOML.replace("{heat}", "true" if heat else "false"))
    rows = []
    for k, ts in enumerate(T_STARS):
        x, y, kind, body, temp, fs, vx, vy, p = particles(shift=0.01 * k)
        write_vtu(os.path.join(d, "frames", "frame_%05d.vtu" % k), x, y, kind, body,
                  temperature=temp if heat else None, free_surface=fs, vx=vx, vy=vy, pressure=p)
        rows.append('    <DataSet timestep="%r" group="" part="0" file="frames/frame_%05d.vtu"/>'
                    % (ts / F, k))
    with open(os.path.join(d, "frames.pvd"), "w") as fh:
        fh.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1" '
                 'byte_order="LittleEndian">\n  <Collection>\n' + "\n".join(rows)
                 + "\n  </Collection>\n</VTKFile>\n")
    with open(os.path.join(d, "series.csv"), "w") as fh:
        fh.write("t,t_star,mass\n")
        for t in np.linspace(0.0, 2.0, 5).tolist():
            fh.write("%r,%r,1.0\n" % (t, t * F))
    return d


def png_size(path):
    with open(path, "rb") as fh:
        head = fh.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", head[16:24])


@pytest.fixture
def run(tmp_path):
    return write_run(str(tmp_path / "run"))


# ------------------------------------------------------------------------- readers
def test_read_pvd_times_and_files(run):
    frames = pf.read_pvd(run)
    assert [t for t, _ in frames] == pytest.approx([ts / F for ts in T_STARS], rel=1e-15)
    assert [os.path.basename(p) for _, p in frames] == ["frame_%05d.vtu" % k for k in range(4)]
    assert all(os.path.isabs(p) and os.path.isfile(p) for _, p in frames)
    # the file itself works too, and the order is by time whatever the order of the index
    pvd = os.path.join(run, "frames.pvd")
    text = open(pvd).read().splitlines()
    body = [l for l in text if "<DataSet" in l]
    with open(pvd, "w") as fh:
        fh.write("\n".join(text[:3] + body[::-1] + text[3 + len(body):]) + "\n")
    assert pf.read_pvd(pvd) == frames


def test_read_frame_counts_and_fields(run):
    fr = pf.read_frame(os.path.join(run, "frames", "frame_00001.vtu"))
    assert pf.kind_counts(fr) == {0: 12, 1: 8, 2: 2}
    assert int(fr["fluid"].sum()) == 12
    assert int(np.sum(fr["body"] == 0)) == 5
    assert np.all(fr["body"][fr["fluid"]] == -1)
    x, y, kind, body, temp, fs, vx, vy, p = particles(shift=0.01)
    assert np.allclose(fr["x"], x) and np.allclose(fr["y"], y)
    assert np.allclose(fr["temperature"], temp)
    assert np.allclose(fr["pressure"], p)
    assert np.allclose(fr["speed"][fr["fluid"]], 5.0)
    assert fr["free_surface"].dtype == bool and int(fr["free_surface"].sum()) == 4
    assert fr["density"][0] == 1000.0 and fr["mass"][0] == pytest.approx(2.5)


def test_read_frame_without_heat(tmp_path):
    d = write_run(str(tmp_path / "cold"), heat=False)
    fr = pf.read_frame(os.path.join(d, "frames", "frame_00000.vtu"))
    assert "temperature" not in fr and "velocity" not in fr
    assert not pf.heat_on(pf.read_case(d), fr)


# ------------------------------------------------------------------------- t* and selection
def test_t_star_factor_from_case_and_from_series(run):
    case = pf.read_case(run)
    assert pf.t_star_factor(case) == pytest.approx(F, rel=1e-12)
    assert pf.t_star_factor({}, run) == pytest.approx(F, rel=1e-12)   # series.csv t_star / t
    assert pf.t_star_factor({}) is None


def test_select_frames_paper_values(run):
    frames = pf.read_pvd(run)
    sel = pf.select_frames(frames, F)
    # 2.43 exact and 4.04 + 5e-4 are within 1e-3; 5.85 is not 5.82; no frame near the rest
    assert [os.path.basename(p) for _, _, p in sel] == ["frame_00001.vtu", "frame_00002.vtu"]
    assert [ts for ts, _, _ in sel] == pytest.approx([2.43, 4.0405], abs=1e-12)
    assert [t for _, t, _ in sel] == pytest.approx([2.43 / F, 4.0405 / F])
    # a tighter tolerance drops 4.0405; a looser one takes 5.85 for 5.82
    assert len(pf.select_frames(frames, F, tol=1e-4)) == 1
    assert len(pf.select_frames(frames, F, tol=0.05)) == 3
    # explicit list; every frame
    assert [ts for ts, _, _ in pf.select_frames(frames, F, [5.85, 0.0])] == pytest.approx([0, 5.85])
    assert len(pf.select_frames(frames, F, all_frames=True)) == 4
    # without t*, the requested values are times
    sel = pf.select_frames(frames, None, [2.43 / F])
    assert len(sel) == 1 and sel[0][0] == pytest.approx(2.43 / F)


# ------------------------------------------------------------------------- case geometry
def test_temperature_range_from_the_case(run):
    case = pf.read_case(run)
    assert pf.temperature_range(case) == (290.0, 900.0)
    assert pf.colour_range(case, [], "temperature") == (290.0, 900.0)
    assert pf.temperature_range({}) is None


def test_colour_ranges_of_pressure_and_speed(run):
    fr = pf.read_frame(os.path.join(run, "frames", "frame_00000.vtu"))
    case = pf.read_case(run)
    assert pf.colour_range(case, [fr], "pressure") == pytest.approx((-2.0, 6.0))   # kPa
    assert pf.colour_range(case, [fr], "pressure", symmetric=True) == pytest.approx((-6.0, 6.0))
    assert pf.colour_range(case, [fr], "pressure", p_range=(-1, 1)) == (-1.0, 1.0)
    assert pf.colour_range(case, [fr], "speed") == pytest.approx((0.0, 5.0))


def test_pressure_of_a_body_in_a_stream_is_drawn_as_cp(run):
    fr = pf.read_frame(os.path.join(run, "frames", "frame_00000.vtu"))
    case = dict(pf.read_case(run))
    case["open_boundary"] = [{"kind": "outflow", "side": "right"},
                             {"kind": "inflow", "side": "left", "velocity": [2.0, 0.0]}]
    case["material"] = dict(case.get("material", {}), rho0=1000.0)
    case["numerics"] = dict(case.get("numerics", {}), p0=1000.0)
    # p from -2 to 6 kPa: Cp = (p - 1000)/(0.5 * 1000 * 4)
    assert pf.stream(case)[:3] == pytest.approx((1000.0, 2000.0, 2.0))
    assert pf.colour_range(case, [fr], "pressure") == pytest.approx((-1.5, 2.5))
    assert pf.unit_label(case, "pressure").startswith("Cp")
    # speed 0..5 drawn as |u|/U = 0..2.5
    assert pf.colour_range(case, [fr], "speed") == pytest.approx((0.0, 2.5))
    assert pf.unit_label(case, "speed") == "|u| / U"
    # no body: lengths and time in the case's units, without "m" and "s"
    case["body"] = []
    assert pf.stream(case).d is None
    assert pf.axis_labels(case) == ("x", "y") and pf.time_label(case, 3.0) == "t = 3"
    case["body"] = [{"shape": "circle", "center": [1.0, 1.0], "diameter": 0.5}]
    assert pf.axis_labels(case) == ("x/D", "y/D")
    assert pf.time_label(case, 3.0) == "t U/D = 12"     # 3 * 2 / 0.5
    plt = pf._mpl()
    fig, ax = plt.subplots()
    ax.set_xlim(0.0, 2.0)
    pf._label_axes(ax, case)
    assert ax.xaxis.get_major_formatter()(1.5, 0) == "3"  # x = 1.5 is x/D = 3
    plt.close(fig)
    case["open_boundary"] = [{"kind": "outflow", "side": "right"}]
    assert pf.stream(case) is None
    assert pf.axis_labels(case) == ("x (m)", "y (m)") and pf.time_label(case, 3.0) == "t = 3 s"


def test_marker_size_tiles_the_axes():
    plt = pf._mpl()
    fig = plt.figure(figsize=(4, 4), dpi=100)
    ax = fig.add_axes([0.0, 0.0, 1.0, 1.0])
    ax.set_xlim(0, 2)
    ax.set_ylim(0, 2)
    # 400 px over 2 m = 200 px/m = 144 pt/m; dx = 0.1 -> 14.4 pt
    assert pf.marker_size(ax, 0.1, scale=1.0) == pytest.approx(14.4 ** 2, rel=1e-6)
    plt.close(fig)


# ------------------------------------------------------------------------- pictures
def test_plot_frame_writes_a_png_of_the_requested_size(run, tmp_path):
    fr = pf.read_frame(os.path.join(run, "frames", "frame_00001.vtu"))
    case = pf.read_case(run)
    out = str(tmp_path / "t.png")
    assert pf.plot_frame(fr, case, out, "temperature", 2.43, figsize=(4, 3), dpi=50) == out
    assert os.path.getsize(out) > 1000
    assert png_size(out) == (200, 150)
    out = str(tmp_path / "p.png")
    pf.plot_frame(fr, case, out, "pressure", 2.43, figsize=(5, 3), dpi=40, symmetric=True)
    assert png_size(out) == (200, 120)


def test_ring_body_is_drawn(run, tmp_path):
    fr = pf.read_frame(os.path.join(run, "frames", "frame_00000.vtu"))
    case = pf.read_case(run)
    case["body"].append({"shape": "ring", "center": [0.5, 0.3], "diameter": 1.0})
    out = str(tmp_path / "ring.png")
    pf.plot_frame(fr, case, out, "speed", 0.0, figsize=(3, 2), dpi=50)
    assert png_size(out) == (150, 100)


def test_make_figures_end_to_end(run, tmp_path, capsys):
    out = str(tmp_path / "figs")
    assert pf.main([run, "--out-dir", out, "--dpi", "40"]) == 0
    names = sorted(os.listdir(out))
    assert names == ["tiny_cylinder_pressure_tstar_2.43.png",
                     "tiny_cylinder_temperature_panels.png",
                     "tiny_cylinder_temperature_tstar_2.43.png",
                     "tiny_cylinder_temperature_tstar_4.04.png"]
    printed = capsys.readouterr().out.split()
    assert sorted(printed) == sorted(os.path.join(out, n) for n in names)
    assert all(os.path.getsize(os.path.join(out, n)) > 1000 for n in names)
    # default out dir, explicit field
    paths = pf.make_figures(run, t_stars=[5.85], field="pressure", dpi=40)
    assert [os.path.relpath(p, run) for p in paths] == [
        os.path.join("figures", "tiny_cylinder_pressure_tstar_5.85.png")]


def test_heat_off_colours_by_speed(tmp_path):
    d = write_run(str(tmp_path / "cold"), heat=False)
    paths = pf.make_figures(d, str(tmp_path / "f"), all_frames=True, dpi=30)
    names = [os.path.basename(p) for p in paths]
    assert names[:4] == ["tiny_cylinder_speed_tstar_%.2f.png" % ts for ts in T_STARS]
    assert "tiny_cylinder_pressure_tstar_2.43.png" in names
    assert names[-1] == "tiny_cylinder_speed_panels.png"


def test_no_matching_frame_writes_nothing(run, tmp_path):
    assert pf.make_figures(run, str(tmp_path / "none"), t_stars=[47.63], dpi=30) == []
    assert pf.main([run, "--out-dir", str(tmp_path / "none"), "--t-star", "47.63"]) == 1


def test_window_draws_a_close_up_and_buffers_are_drawn(tmp_path):
    d = write_run(str(tmp_path / "cold"), heat=False)
    paths = pf.make_figures(d, str(tmp_path / "f"), t_stars=[T_STARS[0]], field="speed", dpi=30,
                            window=(0.0, 0.5, 0.0, 0.25))
    assert [os.path.basename(p) for p in paths] == ["tiny_cylinder_speed_tstar_%.2f_x0-0.5_y0-0.25.png" % T_STARS[0]]
    frame = {"fluid": np.array([True, False, False]), "kind": np.array([0, 1, 2]),
             "speed": np.array([1.0, 2.0, 3.0])}
    assert list(pf.field_values(frame, "speed")) == [1.0, 3.0]  # fluid and buffer, not the wall
