"""near_wall.py on particle sets with known distances."""
import math

import numpy as np

import near_wall as nw


def test_packing_counts_by_distance_from_the_surface():
    c, r, dx = (1.0, 2.0), 0.5, 0.01
    # one particle each at d = -0.2, 0.1, 0.4, 0.7, 1.5 spacings, at different angles
    d = np.array([-0.2, 0.1, 0.4, 0.7, 1.5])
    th = np.linspace(0.0, 2.0 * math.pi, len(d), endpoint=False)
    x = c[0] + (r + d * dx) * np.cos(th)
    y = c[1] + (r + d * dx) * np.sin(th)
    p = nw.packing(x, y, c, r, dx)
    assert (p["inside"], p["closer_than_half"], p["first_layer"]) == (1, 3, 4)
    assert math.isclose(p["min_d_dx"], -0.2, rel_tol=1e-9)
    assert math.isnan(nw.packing([], [], c, r, dx)["min_d_dx"])


def test_wet_share_is_the_share_of_arcs_holding_a_first_layer_particle():
    c, r, dx = (0.0, 0.0), 0.1, 0.01
    arcs = round(math.pi * r / dx)  # 31 arcs of about 2Δx
    # a full first row at d = Δx/2 on the upper half only, and a particle at 1.5Δx below
    n = 2.0 * math.pi * (r + 0.5 * dx) / dx
    th = (np.arange(int(n)) + 0.5) * 2.0 * math.pi / int(n)
    upper = th < math.pi
    x = np.append((r + 0.5 * dx) * np.cos(th[upper]), 0.0)
    y = np.append((r + 0.5 * dx) * np.sin(th[upper]), -(r + 1.5 * dx))
    p = nw.packing(x, y, c, r, dx)
    assert abs(p["wet_share"] - 0.5) <= 1.0 / arcs
    assert math.isclose(p["first_layer_fill"], upper.sum() / n, rel_tol=1e-12)
    assert abs(p["first_layer_fill"] - 0.5) < 0.02
    full = nw.packing((r + 0.5 * dx) * np.cos(th), (r + 0.5 * dx) * np.sin(th), c, r, dx)
    assert full["wet_share"] == 1.0
    assert math.isclose(full["first_layer_fill"], int(n) / n, rel_tol=1e-12)


def test_body_of_reads_the_resolved_case():
    import tomllib
    text = "[numerics]\ndx = 0.01\n[output]\nt_star_length = 0.6\n[[body]]\nshape = \"circle\"\ncenter = [1.5, 0.2]\ndiameter = 0.2\n[[body]]\nshape = \"circle\"\ncenter = [1.9, 0.2]\ndiameter = 0.2\n"
    assert nw.body_of(tomllib.loads(text), 1) == ((1.9, 0.2), 0.1, 0.01, 0.6)
