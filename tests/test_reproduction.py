"""Published against reproduced: every check of figures/published.py on the committed long runs
of each re-entry rule (paper/data/: the line; paper/data/capped/: the capped re-entry), at the
tolerance stated there, the same for both. A check that does not reproduce under a rule after
investigation carries a deviation for that rule in figures/published_rules.py and is a
strict xfail here: it must keep failing (a pass would mean the deviation note is stale), and its
reason gives the measured value. The headline readings (figures/seeds.py) are read on their
Student-t interval over at least five seeds: they reproduce only if the whole interval lies inside
the tolerance, and one that is "not settled" (a bound inside the interval) is a strict xfail too.
"""
import os

import pytest

from figures import seeds
from figures.compare_data import readings
from figures.published import CHECKS
from figures.published_rules import CAUSE_CAPPED, DATA, DEVIATIONS_CAPPED, RULES, deviation

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


_MEASURED, _SEEDS = {}, {}
MIN_SEEDS = 5


@pytest.fixture(scope="module")
def measured():
    """Every figure's numbers on each rule's committed runs, measured once per rule."""

    def get(rule):
        if rule not in _MEASURED:
            _MEASURED[rule] = readings(os.path.join(ROOT, DATA[rule]))
        return _MEASURED[rule]

    return get


@pytest.fixture(scope="module")
def intervals():
    """The headline readings' seed intervals on each rule's committed runs, once per rule."""

    def get(rule):
        if rule not in _SEEDS:
            _SEEDS[rule] = seeds.measure_seeds(os.path.join(ROOT, DATA[rule]))
        return _SEEDS[rule]

    return get


def params():
    for rule in RULES:
        for key in CHECKS:
            why = deviation(key, rule)
            marks = [pytest.mark.xfail(strict=True, reason=why[0])] if why else []
            yield pytest.param(rule, key, marks=marks, id=f"{rule}-{key}")


@pytest.mark.parametrize("rule,key", params())
def test_published_number_reproduces(measured, intervals, rule, key):
    if key in seeds.HEADLINE:
        iv = intervals(rule)[key]
        lo, hi = CHECKS[key]["tolerance"]
        assert iv["verdict"] == "reproduced", (
            f"{key}: mean {iv.get('mean')} with the 95% t-interval [{iv.get('lo')}, "
            f"{iv.get('hi')}] over seeds {iv['seeds']} against the tolerance [{lo}, {hi}]: "
            f"{iv['verdict']}"
        )
        return
    c = measured(rule).get(key)
    assert c is not None and c["measured"], f"{key}: not measured on {DATA[rule]}/"
    lo_hi = CHECKS[key]["tolerance"]
    detail = {k: v for k, v in c.items() if k not in ("published", "tolerance", "pass")}
    assert c["pass"], (
        f"{key}: measured {c['value']} +- {c['err']} against the published "
        f"{CHECKS[key]['published']} (tolerance {lo_hi} "
        f"{CHECKS[key].get('rule', '')}); {detail}"
    )


# Headline readings with fewer seeds committed than MIN_SEEDS, and why.
FEWER_SEEDS = {
    "slope_dv_vy": "the sweep has seeds 1-3 at each p under each rule (27 runs a rule); seeds 4 "
    "and 5 are the next runs (config/config.yaml, long scale, seeds_sweep)",
}


def seed_params():
    for rule in RULES:
        for key in seeds.HEADLINE:
            why = FEWER_SEEDS.get(key)
            marks = [pytest.mark.xfail(strict=True, reason=why)] if why else []
            yield pytest.param(rule, key, marks=marks, id=f"{rule}-{key}")


@pytest.mark.parametrize("rule,key", seed_params())
def test_headline_readings_have_five_seeds(intervals, rule, key):
    n = intervals(rule)[key]["n"]
    assert n >= MIN_SEEDS, f"{DATA[rule]}/: {key} has {n} seeds, fewer than {MIN_SEEDS}"


def test_every_row_is_described():
    """Each row: a unit, the run behind it, the source of its error; each deviation: a cause
    state, and a reason that carries the measured value (a digit) or says it was not measured."""
    states = {"shown by an experiment", "suspected", "unknown"}
    for key, c in CHECKS.items():
        assert c["unit"] and c["run"] and c["err_from"] in ("seeds", "blocks", "fit"), key
        if "deviation" in c:
            assert c["cause"] in states or (
                c["cause"] is None and c["deviation"].startswith("not measured")
            ), key
            assert any(ch.isdigit() for ch in c["deviation"]), key
    assert set(DEVIATIONS_CAPPED) == set(CAUSE_CAPPED) <= set(CHECKS)
    for key, why in DEVIATIONS_CAPPED.items():
        assert CAUSE_CAPPED[key] in states or (
            CAUSE_CAPPED[key] is None and why.startswith("not measured")
        ), key
        assert any(ch.isdigit() for ch in why), key
