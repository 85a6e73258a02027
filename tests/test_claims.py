"""Every claim of the paper the committed long runs (paper/data/) can answer, decided by the rule
written for it in figures/claims.py before its value was computed. A claim the runs do not
support (contradicted, or not resolved at this size) is a strict xfail whose reason carries the
measured value (claims.NOT_SUPPORTED): a pass would mean the record is stale. Claims not yet
run have no test here; their entries must name the runs that would decide them. The claim
experiments (paper/data/claims/, `snakemake --cores 2 claims`) are read like the committed runs.
"""
import os

import pytest

from figures import claims

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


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
    assert claims.equal(2.0, 0.01, 2.1, 0.01)  # inside the resolution
    assert not claims.equal(2.0, 0.01, 2.2, 0.01)  # beyond it and beyond 3 sigma
    assert claims.equal(2.0, 0.1, 2.4, 0.1)  # within 3 sqrt(2) 0.1 = 0.42
    assert claims.combine([claims.SUPPORTED, claims.CONTRADICTED]) == claims.CONTRADICTED
    assert claims.combine([claims.SUPPORTED, claims.NOT_RUN]) == claims.SUPPORTED
    assert claims.combine([claims.UNRESOLVED, claims.SUPPORTED]) == claims.UNRESOLVED
    assert claims.combine([claims.NOT_RUN]) == claims.NOT_RUN


def test_order_command_line_reports_every_region(capsys):
    """figures/order.py's command line: the ordered fraction of the monodisperse 3D column and of
    each of its regions, one line each, fractions in [0, 1]."""
    from figures import order

    path = os.path.join(DATA, "spheres3d_mono_s1.h5")
    order.main([path])
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith(f"{path}: ") and lines[0].endswith(" of 2700 grains ordered")
    regions = [ln.split() for ln in lines[1:]]
    assert regions and all(0.0 <= float(f[1]) <= 1.0 and f[2] == "of" for f in regions)


def test_tail_rules():
    """tail_verdict: inside the tolerance supported, outside by more than 3 errors contradicted,
    else not resolved; seeds_to_decide: the seeds that shrink the error below the distance / 3;
    narrow_3d: 8a 3D chutes only (spheres in 2D are thin in z but not 3D chutes)."""
    from figures.claims_rules import narrow_3d, seeds_to_decide, tail_verdict

    assert tail_verdict(4.0, 0.5) == claims.SUPPORTED
    assert tail_verdict(3.0, 0.1) == claims.CONTRADICTED
    assert tail_verdict(3.7, 0.1) == claims.UNRESOLVED
    assert tail_verdict(1.0, 0.1, (1.4, 1.6)) == claims.CONTRADICTED
    assert seeds_to_decide(3.6, 0.1) == 3  # (3 * 0.1 / 0.2)^2 = 2.25
    box = lambda x, z: dict(D=3, box=[x, 400.0, z])  # noqa: E731
    assert narrow_3d("spheres3d_mono", box(8.0, 8.0))
    assert not narrow_3d("spheres3d_poly15", box(16.0, 16.0))
    assert not narrow_3d("spheres2d_poly15", box(32.0, 2.3))


def test_restitution_reads_seed_1_of_the_like_for_like_baseline():
    """The constant-mu runs are set against seed 1 of claim_eq2tc (Eq. 2, TC, 750 time units),
    not against the committed runs, which stay beside."""
    from figures import claims_experiments as ce

    run = "spheres2d_poly15"
    r = ce.restitution(DATA, None)
    with ce.one_seed(ce.variant_dir(DATA, ce.BASELINE), run) as d:
        assert len(claims.runs.seed_files(d, run)) == 1
        assert r["alpha_eq2"] == ce.glass_alpha(d, run)
    assert r["alpha_committed"] == ce.glass_alpha(DATA, run)
    assert set(r["alpha_mu"]) == {0.5, 0.7, 0.9}  # each variant's mu, read from its scene


def test_kurtosis_profile_share_is_a_fraction_of_the_variance():
    """The share of the glass's v_y variance carried by the x-profile of the mean v_y: in (0, 1)."""
    from figures import claims_committed as cc_
    from figures import checks_profiles as cp

    run = "spheres3d_poly15"
    share = cc_.profile_share(DATA, run, cp.glass_y(cp.profile(DATA, run)))
    assert 0.0 < share < 1.0


def test_profile_share_of_a_known_profile(tmp_path):
    """Two x-bins with means +-1 and variances 1: the profile carries half the variance; a flat
    mean carries none; heights outside the zone are left out."""
    import h5py
    from figures import claims_committed as cc_

    with h5py.File(tmp_path / "r_s1.h5", "w") as f:
        g = f.create_group("observers/width")
        g["heights"] = [10.0, 50.0]
        g["vy"] = [[1.0, -1.0], [2.0, 2.0]]
        g["fluctuation_vy"] = [[1.0, 1.0], [1.0, 1.0]]
        g["samples"] = [[5, 5], [5, 5]]
    assert cc_.profile_share(str(tmp_path), "r", (0.0, 20.0)) == 0.5
    assert cc_.profile_share(str(tmp_path), "r", (40.0, 60.0)) == 0.0
