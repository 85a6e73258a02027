"""Readings of figures/checks_profiles.py on synthetic profiles: the plug check compares shapes
and not levels, the stream's load on the column, and the pressure ratio's phi_c."""
import math

import numpy as np
import pytest

from figures import checks_profiles as cp
from figures.analysis.scene import Scene


X = np.linspace(0.5, 15.5, 16)
SHAPE = 1.0 - 0.2 * ((X - 8.0) / 8.0) ** 2


def test_plug_levels_fixed_by_the_flux_are_not_a_shape_difference(monkeypatch):
    # the same shape at four heights, levels 5.5 ... 5.8 (as phi v_y = const makes them)
    levels = {50.0: -5.5, 100.0: -5.6, 150.0: -5.7, 200.0: -5.8}
    monkeypatch.setattr(
        cp, "width_profile", lambda d, run, h: (X, levels[h] * SHAPE, np.full(X.shape, 0.01))
    )
    assert cp.plug_chi2("d", "run") == pytest.approx(0.0, abs=1e-20)
    assert cp.plug_chi2("d", "run", normalised=False) > 100


def test_plug_shapes_that_differ_fail(monkeypatch):
    def profile(d, run, h):
        bend = 0.2 if h < 120 else 0.4  # two shapes
        return X, -5.0 * (1.0 - bend * ((X - 8.0) / 8.0) ** 2), np.full(X.shape, 0.01)

    monkeypatch.setattr(cp, "width_profile", profile)
    assert cp.plug_chi2("d", "run") > 3


def synthetic_column():
    """A 3D column of phi 0.6 falling at -2 up to y = 200, a stream of phi 0.1 at -10 above it."""
    y = np.arange(1.0, 400.0, 2.0)
    column = y < 200.0
    phi = np.where(column, 0.6, 0.1)
    vy = np.where(column, -2.0, -10.0)
    pyy = np.where(column, 1.0 + (y / 200.0) * 4.0, 0.0)
    nan = np.full(y.shape, np.nan)
    vel = np.zeros((y.size, 3))
    vel[:, 1] = vy
    pres = np.zeros((y.size, 3, 3))
    pres[:, 1, 1] = pyy
    return dict(
        y=(y, nan),
        phi=(phi, nan),
        velocity=(vel, nan),
        pressure=(pres, nan),
        D=3,
        box=[16.0, 400.0, 16.0],
        info=dict(
            scene=Scene.from_table(
                dict(
                    box=dict(size=[16.0, 400.0, 16.0]),
                    grains=dict(count=10000, polydispersity=0.15),
                )
            )
        ),
    )


def test_top_load_is_the_momentum_flux_given_up_at_the_column():
    load = cp.top_load(synthetic_column())
    v1 = 4.0 / 3.0 * math.pi
    assert load["ram_stream"] == pytest.approx(0.1 / v1 * 100.0)
    assert load["ram_glass"] == pytest.approx(0.6 / v1 * 4.0)
    assert load["ram_jump"] == pytest.approx((10.0 - 2.4) / v1)
    assert load["pyy_peak_y"] < 200.0 and load["pyy_floor"] == pytest.approx(1.0 + 4.0 / 200.0)


def test_pressure_ratio_takes_phi_c():
    prof = synthetic_column()
    y = prof["y"][0]
    prof["fluctuation"] = (np.ones((y.size, 3)), None)
    assert math.isnan(cp.pressure_jamming(prof)[0])  # no slabs between 0.5 and the glass
    phi = np.where(y < 200.0, 0.6, np.where(y < 220.0, 0.55, 0.1))
    prof["phi"] = (phi, prof["phi"][1])
    prof["pressure"] = (np.broadcast_to(2.0 * np.eye(3), (y.size, 3, 3)), None)
    prof["fluctuation"] = (np.ones((y.size, 3)), None)
    r1, r2 = cp.pressure_jamming(prof, 0.64)[0], cp.pressure_jamming(prof, 0.645)[0]
    # R = Z (1 - phi / phi_c), the same Z: R(0.645) / R(0.64) = (1 - 0.55/0.645) / (1 - 0.55/0.64)
    assert r2 / r1 == pytest.approx((1 - 0.55 / 0.645) / (1 - 0.55 / 0.64))
