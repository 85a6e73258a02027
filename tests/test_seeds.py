"""The seed intervals of figures/seeds.py: the Student-t interval in closed form, the larger of the
seed spread and the within-run errors, and the verdicts at and across a bound."""
import math
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "figures"))
import seeds  # noqa: E402
from published import CHECKS  # noqa: E402


def test_interval_is_the_student_t_interval():
    # values 1, 2, 3: mean 2, sd 1, se 1/sqrt(3), t(0.975, 2) = 4.302653
    iv = seeds.interval([1.0, 2.0, 3.0], [0.01, 0.01, 0.01])
    assert iv["n"] == 3 and iv["mean"] == pytest.approx(2.0)
    assert iv["t"] == pytest.approx(4.302653, abs=1e-6)
    assert iv["se_from"] == "seeds"
    assert iv["lo"] == pytest.approx(2.0 - 4.302653 / math.sqrt(3), abs=1e-6)
    assert iv["hi"] == pytest.approx(2.0 + 4.302653 / math.sqrt(3), abs=1e-6)


def test_within_run_errors_widen_a_narrow_spread():
    # five equal values with err 0.5 each: se = sqrt(0.25 / 5), t(0.975, 4) = 2.776445
    iv = seeds.interval([1.0] * 5, [0.5] * 5)
    assert iv["se_from"] == "within"
    assert iv["se"] == pytest.approx(math.sqrt(0.25 / 5))
    assert iv["hi"] - iv["mean"] == pytest.approx(2.776445 * math.sqrt(0.05), abs=1e-6)


def test_unmeasured_seeds_are_left_out_and_one_seed_gives_no_interval():
    iv = seeds.interval([1.0, None, math.nan, 3.0], [0.1, None, None, 0.1])
    assert iv["n"] == 2 and iv["mean"] == pytest.approx(2.0)
    one = seeds.interval([1.0], [0.1])
    assert "lo" not in one and seeds.verdict("phi_glass_poly15", one) == "not measured"


@pytest.mark.parametrize("lo,hi,expected", [
    ("in", "in", "reproduced"), ("below", "below", "not reproduced"),
    ("above", "above", "not reproduced"), ("below", "in", "not settled"),
    ("in", "above", "not settled"), ("below", "above", "not settled")])
def test_verdict_reads_the_interval_against_the_bounds(lo, hi, expected):
    a, b = CHECKS["phi_glass_poly15"]["tolerance"]
    at = dict(below=a - 0.01, above=b + 0.01, **{"in": 0.5 * (a + b)})
    if lo == "above":
        at["above_lo"] = b + 0.005
    iv = dict(lo=at["above_lo"] if lo == "above" else at[lo], hi=at[hi])
    assert seeds.verdict("phi_glass_poly15", iv) == expected


def test_headline_runs_agree_with_the_workflow():
    """rules/common.smk reads the same runs for the rule seeds_committed."""
    text = open(os.path.join(ROOT, "rules", "common.smk")).read()
    line = next(x for x in text.splitlines() if x.startswith("HEADLINE_RUNS"))
    assert set(eval(line.split("=", 1)[1])) == set(seeds.HEADLINE.values()) - {seeds.SWEEP}
