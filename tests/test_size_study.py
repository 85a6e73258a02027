"""The size study (figures/size_study.py): the fit q(W) = q_inf + c / W recovers known values,
the verdict rule of claims_rules.py reads a trend toward or away from the published tolerance,
and on the committed runs every number of the study has a value at every width run."""
import math
import os

import numpy as np
import pytest

from figures import size_study
from figures.claims_rules import SIZE_NUMBERS, SIZE_WIDTHS

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


DATA = os.path.join(ROOT, "paper", "data")


def test_fit_recovers_q_inf_and_c():
    w = np.array(SIZE_WIDTHS)
    f = size_study.fit(w, 0.6 - 0.4 / w, np.full(4, 1e-3))
    assert f["q_inf"] == pytest.approx(0.6, abs=1e-9) and f["c"] == pytest.approx(-0.4, abs=1e-9)
    assert f["at32"] == pytest.approx(0.6 - 0.4 / 32, abs=1e-9)
    # the errors scale with the points' errors
    g = size_study.fit(w, 0.6 - 0.4 / w, np.full(4, 2e-3))
    assert g["c_err"] == pytest.approx(2 * f["c_err"])


def test_verdicts():
    tight = dict(c_err=0.01)
    # phi_glass_poly15: tolerance (0.59, 0.61)
    assert size_study.trend("phi_glass_poly15", 0.600, None) == "reproduced at 32a"
    assert size_study.trend("phi_glass_poly15", 0.58, dict(tight, c=-0.5)) == "shrinks"
    assert size_study.trend("phi_glass_poly15", 0.58, dict(tight, c=0.5)) == "grows"
    assert size_study.trend("phi_glass_poly15", 0.58, dict(tight, c=0.015)) == "flat"
    assert size_study.trend("phi_glass_poly15", 0.62, dict(tight, c=0.5)) == "shrinks"
    assert size_study.trend("phi_glass_poly15", math.nan, None) == "not measured"
    assert (
        size_study.trend("phi_glass_poly15", 0.600, dict(tight, c=0.5), True) == "fit inside at 32a"
    )
    assert (
        size_study.trend("fluid_layer", math.nan, None, values=[20.0, 25.0])
        == "reproduced at every width"
    )


@pytest.fixture(scope="module")
def study():
    return size_study.study(DATA)


def test_committed_widths_are_measured(study):
    assert "16" in study["widths"]
    with_column = {w for w, v in study["widths"].items() if v["column"]}
    assert "16" in with_column
    for k in SIZE_NUMBERS:
        pts = study["numbers"][k]["points"]
        # every width with a column is fitted, the others are shown apart
        assert {f"{w:g}" for w, _, _ in pts} == with_column, k
        assert {f"{w:g}" for w, *_ in study["numbers"][k]["no_column"]} == set(
            study["widths"]
        ) - with_column, k
        assert all(math.isfinite(v) for _, v, _ in pts), k
