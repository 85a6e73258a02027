"""The sieve's own draws reflect the fraction p of the grains that reach it, in every committed
long run of both re-entry rules (paper/data/, the line; paper/data/capped/, the capped
re-entry): the drawn fraction f = (hits - sieve_blocked) / (hits + sieve_transmitted) of the
bottom face (sieve_blocked = 0 under the line, where f is the reflected fraction itself), with
standard score z = (f - p) / sqrt(p (1 - p) / n) over the n arrivals. Under the capped re-entry
the blocked entries are reflected too, so its reflected fraction is f plus the blocked share,
above p.

Many runs are checked at once, so the bound on each |z| allows for their number: at a
family-wise level of 1% (Bonferroni), |z| < Phi^-1(1 - 0.005 / n_runs) (3.45 for 18 runs); and
the runs together must not lean: |sum z| / sqrt(n_runs) < 3. docs/model.md ("The sieve and
re-entry") records the replicate runs that showed the committed lean (mean z = -0.5) to be
chance.
"""
import glob
import math
import os
import tomllib

import h5py
import pytest
from scipy.stats import norm

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FILES = sorted(
    glob.glob(os.path.join(ROOT, "paper", "data", "*.h5"))
    + glob.glob(os.path.join(ROOT, "paper", "data", "capped", "*.h5"))
)
LEVEL = 0.01


def score(path):
    """(p, arrivals, reflected fraction, z) of one run's sieve."""
    with h5py.File(path, "r") as f:
        scene = tomllib.loads(f.attrs.get("scene", f["run"].attrs.get("scene", "")))
        b = f["faces/bottom"].attrs
        hits, through = int(b["hits"]), int(b["sieve_transmitted"])
        blocked = int(b["sieve_blocked"]) if "sieve_blocked" in b else 0
    p = float(scene["walls"]["bottom"]["p"])
    n = hits + through
    frac = (hits - blocked) / n
    return p, n, frac, (frac - p) / math.sqrt(p * (1 - p) / n)


def test_there_are_committed_sieve_runs():
    assert len(FILES) >= 10
    assert any("capped" in f for f in FILES)


@pytest.mark.parametrize(
    "path",
    [f for f in FILES if "capped" in f],
    ids=[os.path.basename(f) for f in FILES if "capped" in f],
)
def test_capped_runs_record_their_rule_and_block_entries(path):
    with h5py.File(path, "r") as f:
        b = f["faces/bottom"].attrs
        assert b["reentry"] == "capped"
        assert tomllib.loads(f.attrs["scene"])["walls"]["bottom"]["reentry"] == "capped"
        hits, through = int(b["hits"]), int(b["sieve_transmitted"])
        blocked = int(b["sieve_blocked"])
        assert 0 <= blocked <= hits
        # at p = 0.1 the top is crowded: most reflections are blocked entries
        if tomllib.loads(f.attrs["scene"])["walls"]["bottom"]["p"] <= 0.1:
            assert blocked > (hits - blocked)
        assert b["reflected_fraction"] == pytest.approx(hits / (hits + through), rel=1e-12)


@pytest.mark.parametrize("path", FILES, ids=[os.path.basename(f) for f in FILES])
def test_reflected_fraction_is_p(path):
    p, n, frac, z = score(path)
    bound = norm.ppf(1 - LEVEL / 2 / len(FILES))
    assert n > 1000, f"{n} arrivals"
    assert abs(z) < bound, f"p = {p}: reflected {frac:.5f} of {n}, z = {z:.2f} (bound {bound:.2f})"


def test_runs_together_do_not_lean():
    zs = [score(f)[3] for f in FILES]
    combined = sum(zs) / math.sqrt(len(zs))
    assert abs(combined) < 3.0, f"combined z = {combined:.2f} over {len(zs)} runs"
