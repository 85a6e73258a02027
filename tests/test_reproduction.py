"""Published against reproduced: every check of figures/published.py on the committed long runs
(paper/data/), at the tolerance stated there. A check that does not reproduce after
investigation carries `deviation` in published.py and is a strict xfail here: it must keep
failing (a pass would mean the deviation note is stale), and its reason gives the measured value.
"""
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "figures"))
from compare_data import readings  # noqa: E402
from published import CHECKS  # noqa: E402

DATA = os.path.join(ROOT, "paper", "data")


@pytest.fixture(scope="module")
def measured():
    """Every figure's numbers on paper/data/, measured once."""
    return readings(DATA)


def params():
    for key, c in CHECKS.items():
        marks = ([pytest.mark.xfail(strict=True, reason=c["deviation"])]
                 if c.get("deviation") else [])
        yield pytest.param(key, marks=marks, id=key)


@pytest.mark.parametrize("key", params())
def test_published_number_reproduces(measured, key):
    c = measured.get(key)
    assert c is not None and c["measured"], f"{key}: not measured on paper/data/"
    lo_hi = CHECKS[key]["tolerance"]
    detail = {k: v for k, v in c.items() if k not in ("published", "tolerance", "pass")}
    assert c["pass"], (f"{key}: measured {c['value']} +- {c['err']} against the published "
                       f"{CHECKS[key]['published']} (tolerance {lo_hi} "
                       f"{CHECKS[key].get('rule', '')}); {detail}")


def test_every_row_is_described():
    """Each row: a unit, the run behind it, the source of its error; each deviation: a cause
    state, and a reason that carries the measured value (a digit) or says it was not measured."""
    states = {"shown by an experiment", "suspected", "unknown"}
    for key, c in CHECKS.items():
        assert c["unit"] and c["run"] and c["err_from"] in ("seeds", "blocks", "fit"), key
        if "deviation" in c:
            assert c["cause"] in states or (c["cause"] is None
                                            and c["deviation"].startswith("not measured")), key
            assert any(ch.isdigit() for ch in c["deviation"]), key
