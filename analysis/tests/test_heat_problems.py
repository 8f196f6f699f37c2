"""The exact answers of the heat problems (analysis/heat_problems.py) against independent
forms of the same solutions."""
import math

import numpy as np
import pytest

import heat_problems as H


def test_layer_series_is_the_half_space_early_and_the_full_layer_late():
    k, rc, dt, depth = 2786.7, 1000 * 4180.0, 700.0, 0.02
    kappa = k / rc
    t_early = 0.01 * depth ** 2 / kappa
    assert H.layer_heat(t_early, depth, k, rc, dt) == pytest.approx(float(H.semi_infinite_heat(t_early, k, rc, dt)), rel=1e-9)
    # late: the first mode alone, 1 − (8/π²) exp(−κ π² t/(4H²))
    t_late = 2.0 * depth ** 2 / kappa
    first = rc * dt * depth * (1 - 8 / math.pi ** 2 * math.exp(-kappa * math.pi ** 2 * t_late / (4 * depth ** 2)))
    assert H.layer_heat(t_late, depth, k, rc, dt) == pytest.approx(first, rel=1e-12)


def test_layer_series_against_a_finite_difference_solution():
    """Crank–Nicolson on 400 cells, Dirichlet floor, adiabatic top: the heat at t."""
    depth, kappa, t_end = 1.0, 1.0, 0.05
    n = 400
    dy = depth / n
    steps = 2000
    dtau = t_end / steps
    r = kappa * dtau / dy ** 2
    # node-centred unknowns y_i = (i + 1) dy, i = 0..n-1, the top node mirrored
    a = np.zeros((n, n))
    for i in range(n):
        a[i, i] = 2.0
        if i > 0:
            a[i, i - 1] = -1.0
        if i < n - 1:
            a[i, i + 1] = -1.0
    a[n - 1, n - 2] = -2.0
    bc = np.zeros(n)
    bc[0] = 1.0  # θ = 1 at the floor
    lhs = np.eye(n) + 0.5 * r * a
    rhs = np.eye(n) - 0.5 * r * a
    step, load = np.linalg.solve(lhs, rhs), np.linalg.solve(lhs, r * bc)
    theta = np.zeros(n)
    for _ in range(steps):
        theta = step @ theta + load
    w = np.full(n, dy)
    w[-1] = 0.5 * dy
    heat_fd = (w * theta).sum() + 0.5 * dy * 1.0  # trapezoid, the floor node at θ = 1
    assert H.layer_heat(t_end, depth, 1.0, 1.0, 1.0) == pytest.approx(heat_fd, rel=2e-3)


def test_plate_heat_is_the_integral_of_the_local_flux():
    length, u, k, kappa, dt = 1.0, 3.0, 2.0, 1e-3, 5.0
    x = np.linspace(0, length, 200001)[1:]
    q = k * dt / np.sqrt(np.pi * kappa * x / u)
    # ∫₀^L x^(−1/2) dx: the first interval exactly, then the trapezoidal rule
    integral = np.trapezoid(q, x) + 2 * k * dt * math.sqrt(x[0] * u / (math.pi * kappa))
    assert H.plate_heat(length, u, k, kappa, dt) == pytest.approx(integral, rel=1e-4)


@pytest.mark.parametrize("pe", [100.0, 300.0, 1000.0])
def test_thin_layer_nu_unbounded_is_8_over_pi_root_pe_over_2pi(pe):
    assert H.thin_layer_nu(pe, 0.5) == pytest.approx(8 / math.pi * math.sqrt(pe / (2 * math.pi)), rel=1e-14)
    assert H.thin_layer_nu(pe, 0.5) == pytest.approx(1.016 * math.sqrt(pe), rel=1e-3)


@pytest.mark.parametrize("height", [6.0, 3.0, 1e6])
def test_channel_closed_form_against_quadrature_on_the_doublet_row_streamline(height):
    """Δφ in closed form against ∫ q'' ds along the computed zero streamline; the streamline is
    the circle (arc length πR) to O((R/H)⁴), and u_e = 2 sin θ unbounded."""
    closed = H.thin_layer_nu(300.0, 0.5, height)
    assert H.thin_layer_nu_by_quadrature(300.0, 0.5, height, 4001) == pytest.approx(closed, rel=1e-8)
    th, s, ue = H.doublet_row_surface(0.5, height, 2001)
    assert s[-1] == pytest.approx(0.5 * math.pi, rel=5 * (0.5 / height) ** 4 + 1e-6)
    if height > 1e5:
        assert np.max(np.abs(ue - 2 * np.sin(th))) < 1e-9


def test_local_nu_unbounded_is_the_closed_form_and_averages_to_the_mean():
    """Unbounded, Φ = 2UR(1 − cos θ): a bin's mean is 4√(2UR/(πκ))(√(1 − cos θ1) − √(1 − cos θ0))
    /(θ1 − θ0) (D = 2R); between the walls the bins (equal arcs to O((R/H)⁴)) average to the
    mean Nu."""
    pe, r = 300.0, 0.5
    kappa = 2 * r / pe
    e = np.radians(np.arange(0.0, 181.0, 10.0))
    closed = 4 * math.sqrt(2 * r / (math.pi * kappa)) * np.diff(np.sqrt(1 - np.cos(e))) / np.diff(e)
    err = []
    for n in (1001, 4001):  # the streamline's quadrature converges at second order in 1/n
        centres, nu = H.thin_layer_local_nu(pe, r, 1e6, bins=18, n=n)
        assert np.allclose(centres, np.arange(5.0, 180.0, 10.0))
        err.append(np.max(np.abs(nu / closed - 1)))
    assert err[1] < 1e-5 and err[1] < err[0] / 10, err
    for height in (6.0, 3.0):
        _, nu = H.thin_layer_local_nu(pe, r, height, bins=18)
        assert np.mean(nu) == pytest.approx(H.thin_layer_nu(pe, r, height), rel=5 * (r / height) ** 4 + 1e-6)


def test_local_table_reads_a_run(tmp_path):
    """A run whose nu_local.csv holds the thin layer's bins (both sides) reads +0.0% in every bin."""
    pe, r, h = H.cylinder_setup()
    centres, nu = H.thin_layer_local_nu(pe, r, h, bins=18)
    theta = np.concatenate([centres, 360.0 - centres[::-1]])
    np.savetxt(tmp_path / "nu_local.csv", np.column_stack([theta, np.concatenate([nu, nu[::-1]])]), delimiter=",", header="theta_deg,nu", comments="")
    table = H.local_table([str(tmp_path)])
    assert table.count("(+0.0%)") == 18 and "(-" not in table


def test_shipped_cases_give_the_documented_problems():
    depth, width, k, rc, dt = H.contact_setup("heat_pool")
    assert (depth, dt) == (0.2, 700.0) and k / rc == pytest.approx(6.667e-4, rel=1e-3)
    assert H.contact_setup("heat_film")[0] == 0.02
    assert H.plate_setup("heated_plate")[:2] == (1.0, 1.0) and H.plate_setup("heated_plate_u3")[1] == 3.0
    pe, r, h = H.cylinder_setup()
    assert pe == pytest.approx(300.0) and (r, h) == (0.5, 6.0)
