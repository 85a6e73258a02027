"""Momentum balance of a steady column: the share of the weight the side walls carry, read locally
from the stress profiles (the paper's reading, Fig. 1e against Fig. 2).

In steady state without acceleration the y component of the momentum balance is

    d_x P_xy + d_y P_yy = -rho g        (z periodic or absent: d_z P_zy = 0 on average)

The gradient across the chute d_x P_xy is the part carried by shear to the walls; the vertical
pressure gradient d_y P_yy is the part carried down the column. Their comparison:

    f_wall  = d_x P_xy / (d_x P_xy + d_y P_yy)
    closure = (d_x P_xy + d_y P_yy) / (-rho g)      (1 when the measured stresses balance)

f_wall > 1 when P_yy grows upwards (the vertical gradient pushes down on the glass).
"""
import numpy as np


def gradient(x, y):
    """Least-squares slope of y(x) and its standard error from the residuals; NaN with fewer than
    three finite points."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 3:
        return np.nan, np.nan
    (m, _), cov = np.polyfit(x[ok], y[ok], 1, cov=True)
    return float(m), float(np.sqrt(cov[0, 0]))


def wall_share(dpxy_dx, dpyy_dy):
    """f_wall = d_x P_xy / (d_x P_xy + d_y P_yy)."""
    return dpxy_dx / (dpxy_dx + dpyy_dy)


def local_balance(x, pxy, lx, y, pyy, rho_g, h, edge=2.0, half=10.0):
    """The balance at height h: d_x P_xy fitted to the width profile pxy(x) over
    edge <= x <= lx - edge (the wall layers, one diameter thick, are left out), d_y P_yy fitted to
    the slab profile pyy(y) over |y - h| <= half; rho_g the weight density there (rho g > 0).
    Returns {dpxy_dx, dpxy_dx_err, dpyy_dy, dpyy_dy_err, f_wall, f_wall_err, closure} with
    f_wall_err propagated from the two fits' errors."""
    x, y = np.asarray(x), np.asarray(y)
    sx = (x >= edge) & (x <= lx - edge)
    sy = np.abs(y - h) <= half
    gx, ex = gradient(x[sx], np.asarray(pxy)[sx])
    gy, ey = gradient(y[sy], np.asarray(pyy)[sy])
    s = gx + gy
    # df/dgx = gy / s^2, df/dgy = -gx / s^2
    f_err = np.hypot(gy * ex, gx * ey) / s**2
    return dict(
        dpxy_dx=gx,
        dpxy_dx_err=ex,
        dpyy_dy=gy,
        dpyy_dy_err=ey,
        f_wall=float(wall_share(gx, gy)),
        f_wall_err=float(f_err),
        closure=float(s / -rho_g),
    )
