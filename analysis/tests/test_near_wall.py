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


def test_body_of_reads_the_resolved_case():
    import tomllib
    text = "[numerics]\ndx = 0.01\n[output]\nt_star_length = 0.6\n[[body]]\nshape = \"circle\"\ncenter = [1.5, 0.2]\ndiameter = 0.2\n[[body]]\nshape = \"circle\"\ncenter = [1.9, 0.2]\ndiameter = 0.2\n"
    assert nw.body_of(tomllib.loads(text), 1) == ((1.9, 0.2), 0.1, 0.01, 0.6)
