"""analysis.balance on synthetic stress profiles with known gradients."""

import numpy as np

from figures.analysis.balance import gradient, local_balance, wall_share


def test_gradient_of_a_line_is_exact():
    x = np.linspace(0, 10, 11)
    m, e = gradient(x, 3 - 0.2 * x)
    assert abs(m + 0.2) < 1e-12 and e < 1e-12


def test_local_balance_reads_the_shares():
    # rho g = 0.15: shear carries 0.147 (98%), the vertical gradient 0.003 (2%); P_xy
    # antisymmetric about the centre, wall layers (x < 2, x > lx - 2) deliberately wrong
    lx, x, y = 16.0, np.arange(0.25, 16, 0.5), np.arange(1.0, 400, 2.0)
    pxy = -0.147 * (x - lx / 2)
    pxy[(x < 2) | (x > lx - 2)] = 0.0
    pyy = 40 - 0.003 * y
    b = local_balance(x, pxy, lx, y, pyy, 0.15, h=100.0)
    assert abs(b["f_wall"] - 0.98) < 1e-9
    assert abs(b["closure"] - 1.0) < 1e-9
    assert abs(wall_share(-0.147, 0.003) - 0.147 / 0.144) < 1e-12  # P_yy growing upwards: > 1
