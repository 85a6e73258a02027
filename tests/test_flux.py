"""The readings along the flux (figures/flux.py, figures/figS4_flux.py): where a reading lies
inside a tolerance along a series, the intersection of several readings, the geometry of a box,
and one committed run read alone."""
import math
import os

import pytest

from figures import figS4_flux
from figures import flux

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def series(points):
    return [dict(plug_vy=-v, x=x) for v, x in points]


def test_inside_interpolates_both_crossings_in_log_speed():
    # 2.9 -> 2.8 between 0.3 and 1 crosses 2.87 at 0.3 * (1/0.3)^0.3; 2.8 -> 2.5 between 1 and 3
    # crosses 2.75 at 3^(1/6)
    spans = flux.inside(series([(0.3, 2.9), (1, 2.8), (3, 2.5), (10, 2.1)]), "x", 2.75, 2.87)
    assert len(spans) == 1
    assert spans[0][0] == pytest.approx(0.3 * (1 / 0.3) ** 0.3)
    assert spans[0][1] == pytest.approx(3 ** (1 / 6))


def test_inside_leaves_open_ends_and_skips_unmeasured_points():
    rows = series([(0.3, 2.8), (1, 2.8), (3, 2.5)]) + [dict(plug_vy=-5.0, x=math.nan)]
    spans = flux.inside(rows, "x", 2.75, 2.87)
    assert spans[0][0] is None and spans[0][1] == pytest.approx(3 ** (1 / 6))
    assert flux.inside(series([(1, 2.8), (2, 2.8)]), "x", 2.75, 2.87) == [(None, None)]
    assert flux.inside(series([(1, 2.0), (2, 2.1)]), "x", 2.75, 2.87) == []


def test_intersection_of_readings():
    assert figS4_flux.intersect([[(0.5, 2.0)], [(1.0, None)]]) == [(1.0, 2.0)]
    assert figS4_flux.intersect([[(0.5, 0.8)], [(1.0, None)]]) == []
    assert figS4_flux.intersect([[], [(1.0, None)]]) == []
    assert figS4_flux.span_text([(None, 0.5)]) == "below 0.5"
    assert figS4_flux.span_text([]) == "none"


def test_geometry_of_a_box():
    assert flux.geometry([32.0, 400.0]) == "disks"
    assert flux.geometry([32.0, 400.0, 2.3023]) == "spheres2d"
    assert flux.geometry([16.0, 400.0, 16.0]) == "spheres3d"


def test_a_committed_run_read_alone():
    r = flux.one(os.path.join(ROOT, "paper", "data", "spheres3d_poly15_s1.h5"))
    assert r["geometry"] == "spheres3d" and r["p"] == pytest.approx(0.1)
    assert r["plug_vy"] < 0 and r["flux"] > 0 and 0 < r["reflected"] < 1
    # the flux through the 16a x 16a section is the flux density times the section
    assert r["flux_density"] * 16.0 * 16.0 == pytest.approx(r["flux"])
    assert 0.5 < r["phi_glass"] < 0.65 and 0.5 < r["wall_weight"] <= 1.0
    assert math.isfinite(r["alpha_window"])


def test_inside_finds_a_band_crossed_between_two_points():
    # 2.6 -> 3.0 between |v_y| = 1 and 10 (reading falls with speed reversed here): the band
    # [2.75, 2.87] is crossed inside the one segment, at 10^0.375 and 10^0.675
    spans = flux.inside(series([(1, 2.6), (10, 3.0)]), "x", 2.75, 2.87)
    assert len(spans) == 1
    assert spans[0][0] == pytest.approx(10**0.375) and spans[0][1] == pytest.approx(10**0.675)
