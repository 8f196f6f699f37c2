"""hydrostatic_check.hydrostatic_error on synthetic water columns with known answers."""
import numpy as np

import hydrostatic_check as hc


def column(dx=0.01, width=1.0, depth=0.3):
    xs = np.arange(0.5 * dx, width, dx)
    ys = np.arange(0.5 * dx, depth, dx)
    x, y = np.meshgrid(xs, ys)
    return x.ravel(), y.ravel()


def test_exact_hydrostatic_column_has_no_error():
    x, y = column()
    p = 1000 * 9.81 * (0.3 - y)
    e2, emax, n = hc.hydrostatic_error(x, y, p, 1000.0, 9.81, 0.01, 0.04)
    assert e2 < 1e-12 and emax < 1e-12
    # rows deeper than 0.04 below the surface 0.3 count: y < 0.26
    assert n == 100 * np.count_nonzero(np.arange(0.005, 0.3, 0.01) < 0.26 - 1e-12)


def test_a_uniform_two_percent_excess_is_measured():
    x, y = column()
    p = 1.02 * 1000 * 9.81 * (0.3 - y)
    e2, emax, _ = hc.hydrostatic_error(x, y, p, 1000.0, 9.81, 0.01, 0.04)
    assert abs(e2 - 0.02) < 1e-12 and abs(emax - 0.02) < 1e-12


def test_a_sloping_surface_is_followed_column_by_column():
    dx = 0.01
    x, y = column(depth=0.5)
    eta = 0.3 + 0.1 * x  # the surface rises to the right
    keep = y < eta - 0.5 * dx + 1e-12
    x, y, eta = x[keep], y[keep], eta[keep]
    col = np.floor(x / (2 * dx)).astype(int)
    top = np.array([y[col == c].max() for c in col]) + 0.5 * dx
    p = 1000 * 9.81 * (top - y)
    e2, _, _ = hc.hydrostatic_error(x, y, p, 1000.0, 9.81, dx, 0.04)
    assert e2 < 1e-12


def of_column(h=0.01, width=1.0, height=0.5, depth=0.3):
    """Cell centres of a uniform mesh, alpha (water below `depth`), the alpha = 0.5 points."""
    xs = np.arange(0.5 * h, width, h)
    ys = np.arange(0.5 * h, height, h)
    cx, cy = (a.ravel() for a in np.meshgrid(xs, ys))
    alpha = (cy < depth).astype(float)
    surface = [(x, depth) for x in xs]
    return cx, cy, np.full(cx.size, h * h), alpha, surface


def test_openfoam_hydrostatic_field_under_a_weighty_air_has_no_error():
    cx, cy, vol, alpha, surface = of_column()
    # water below 0.3, air of density 1 above it, p = 0 at the top (y = 0.5)
    p = np.where(cy < 0.3, 1.0 * 9.81 * 0.2 + 1000 * 9.81 * (0.3 - cy), 1.0 * 9.81 * (0.5 - cy))
    e2, emax, n = hc.openfoam_error(cx, cy, vol, p, alpha, surface, 1000.0, 9.81, 0.02, 0.04)
    assert e2 < 1e-12 and emax < 1e-12
    assert n == 100 * np.count_nonzero(np.arange(0.005, 0.3, 0.01) < 0.26 - 1e-12)


def test_openfoam_wave_pressure_is_measured_against_the_local_surface():
    cx, cy, vol, alpha, surface = of_column()
    p = np.where(cy < 0.3, 1000 * 9.81 * (0.3 - cy) * (1.0 + 0.05 * np.sin(2 * np.pi * cx)), 0.0)
    e2, emax, _ = hc.openfoam_error(cx, cy, vol, p, alpha, surface, 1000.0, 9.81, 0.02, 0.04)
    # relative L2 of 0.05 sin(2πx) over whole periods: 0.05/√2
    assert abs(e2 - 0.05 / np.sqrt(2)) < 1e-3 and abs(emax - 0.05) < 1e-3


def test_motion_of_the_water():
    m = hc.motion([3.0, 0.0], [4.0, 0.0], [1.0, 3.0])
    assert m["max_speed"] == 5.0 and abs(m["rms_speed"] - 2.5) < 1e-12 and abs(m["kinetic_energy"] - 12.5) < 1e-12


def test_columns_over_a_body_take_the_pool_surface_from_their_neighbours():
    # pool 0.3 deep; a body spanning x in [0.4, 0.6] with its bottom at 0.1 and its top above
    # the water: under it the highest water is the gap's roof (0.1), not the surface
    dx = 0.01
    x, y = column(depth=0.3)
    under_body = (x > 0.4) & (x < 0.6) & (y > 0.1)
    x, y = x[~under_body], y[~under_body]
    p = 1000 * 9.81 * (0.3 - y)
    e2, _, n_bridged = hc.hydrostatic_error(x, y, p, 1000.0, 9.81, dx, 0.04, spans=[(0.4, 0.6)])
    assert e2 < 1e-12
    e2_raw, _, _ = hc.hydrostatic_error(x, y, p, 1000.0, 9.81, dx, 0.04)
    assert e2_raw > 0.1   # without the bridge the gap's roof is taken as the surface
    assert n_bridged > 0


def test_bridge_interpolates_between_the_free_columns():
    eta = np.array([1.0, 1.0, 5.0, 5.0, 3.0, 3.0])
    out = hc.bridge_bodies(eta, 1.0, [(2.2, 3.5)])
    assert np.allclose(out[[0, 1, 4, 5]], [1.0, 1.0, 3.0, 3.0])
    # columns 2 and 3 overlap the span: linear between column 1 (centre 1.5, η 1) and 4 (4.5, 3)
    assert np.allclose(out[2:4], [1.0 + 2.0 / 3.0, 1.0 + 4.0 / 3.0])
    spans = hc.body_spans({"body": [{"shape": "circle", "center": [1.5, 0.2], "diameter": 0.2},
                                    {"shape": "square", "center": [1.9, 0.2], "side": 0.2}]})
    assert np.allclose(spans, [(1.4, 1.6), (1.8, 2.0)])
