"""Every claim of the paper the committed long runs (paper/data/) can answer, decided by the rule
written for it in figures/claims.py before its value was computed. A claim the runs do not
support (contradicted, or not resolved at this size) is a strict xfail whose reason carries the
measured value (claims.NOT_SUPPORTED): a pass would mean the record is stale. Claims not yet
run have no test here; their entries must name the runs that would decide them. The claim
experiments (paper/data/claims/, `snakemake --cores 2 claims`) are read like the committed runs.
"""
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "figures"))
import claims  # noqa: E402

DATA = os.path.join(ROOT, "paper", "data")


@pytest.fixture(scope="module")
def nums():
    """measure.py's published checks on paper/data/, measured once."""
    return claims.committed_numbers(DATA)


def params():
    for key in claims.MEASURED:
        why = claims.NOT_SUPPORTED.get(key)
        marks = [pytest.mark.xfail(strict=True, reason=why)] if why else []
        yield pytest.param(key, marks=marks, id=key)


@pytest.mark.parametrize("key", params())
def test_claim_supported(nums, key):
    r = claims.MEASURED[key](DATA, nums)
    assert r["verdict"] == claims.SUPPORTED, f"{key}: {r['verdict']}: {r['result']}"


def test_every_claim_has_a_rule_and_an_experiment():
    """Each claim: a rule; measured ones an experiment on committed runs, the others the runs
    (with seeds) that would test them; each record of an unsupported claim a measured value."""
    for key, c in claims.CLAIMS.items():
        assert c["claim"] and c["rule"], key
        if key in claims.MEASURED:
            assert c.get("experiment"), key
        else:
            assert c.get("runs") and all("seed" in r and n > 0 for r, n in c["runs"]), key
        # a claim's own experiments are variants that the target `claims` makes
        assert all(v in claims.scales.CLAIMS for v in c.get("variants", [])), key
    for key, why in claims.NOT_SUPPORTED.items():
        assert key in claims.MEASURED and any(ch.isdigit() for ch in why), key


def test_shared_rule():
    """equal: |a - b| <= max(3 sigma, 0.12); the verdict of several parts."""
    assert claims.equal(2.0, 0.01, 2.1, 0.01)          # inside the resolution
    assert not claims.equal(2.0, 0.01, 2.2, 0.01)      # beyond it and beyond 3 sigma
    assert claims.equal(2.0, 0.1, 2.4, 0.1)            # within 3 sqrt(2) 0.1 = 0.42
    assert claims.combine([claims.SUPPORTED, claims.CONTRADICTED]) == claims.CONTRADICTED
    assert claims.combine([claims.SUPPORTED, claims.NOT_RUN]) == claims.SUPPORTED
    assert claims.combine([claims.UNRESOLVED, claims.SUPPORTED]) == claims.UNRESOLVED
    assert claims.combine([claims.NOT_RUN]) == claims.NOT_RUN


def test_order_command_line_reports_every_region(capsys):
    """figures/order.py's command line: the ordered fraction of the monodisperse 3D column and of
    each of its regions, one line each, fractions in [0, 1]."""
    import order
    path = os.path.join(DATA, "spheres3d_mono_s1.h5")
    order.main([path])
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith(f"{path}: ") and lines[0].endswith(" of 2700 grains ordered")
    regions = [ln.split() for ln in lines[1:]]
    assert regions and all(0.0 <= float(f[1]) <= 1.0 and f[2] == "of" for f in regions)
