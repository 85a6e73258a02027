"""The cluster path without a cluster: the local-cluster profile (envs/slurm-local/profile) is the
SLURM profile (envs/slurm) but for what the one-node cluster needs, and rules/cluster.py asks for
a variant's own runtime and for the runtime the configuration gives a tree."""
import copy
import os
import re

import pytest
import yaml

from rules import cluster, scales

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load(*path):
    with open(os.path.join(ROOT, *path)) as f:
        return yaml.safe_load(f)


def resources(items):
    return dict(item.split("=", 1) for item in items)


def test_the_local_profile_differs_only_where_the_local_cluster_needs():
    real = load("envs", "slurm", "config.yaml")
    local = load("envs", "slurm-local", "profile", "config.yaml")
    # only there: Snakemake's SLURM executor asks every 33 s otherwise
    assert local.pop("max-status-checks-per-second") == 1
    # the local cluster's configuration after the real one's
    assert local.pop("configfile") == real.pop("configfile") + ["envs/slurm-local/config.yaml"]
    # no account (no accounting database to check one with), the local partition, a default
    # runtime within its MaxTime; the memory as on a cluster
    r, lr = resources(real.pop("default-resources")), resources(local.pop("default-resources"))
    assert set(r) - set(lr) == {"slurm_account"} and set(lr) == set(r) - {"slurm_account"}
    assert lr["slurm_partition"] == "chute" and lr["mem_mb"] == r["mem_mb"]
    maxtime = load("envs", "slurm-local", "config.yaml")["cluster"]["max_runtime"]
    assert int(lr["runtime"]) <= maxtime
    # the same rules warned before their limit, the same form of --signal, a shorter lead: at
    # least chute's 10 s of grace (a checkpoint at once when no rebase comes in 10 s), below the
    # 1-minute limit
    s, ls = resources(real.pop("set-resources")), resources(local.pop("set-resources"))
    assert set(s) == set(ls)
    for rule in s:
        lead = re.fullmatch(r"--signal=TERM@(\d+)", ls[rule])
        assert re.fullmatch(r"--signal=TERM@\d+", s[rule]) and lead
        assert 10 <= int(lead.group(1)) < 60
    assert local == real  # everything else


def test_the_partition_and_the_profile_agree_on_the_time_limit():
    with open(os.path.join(ROOT, "envs", "slurm-local", "start.sh")) as f:
        maxtime = re.search(r"CHUTE_SLURM_MAXTIME:-(\d+)", f.read()).group(1)
    assert load("envs", "slurm-local", "config.yaml")["cluster"]["max_runtime"] == int(maxtime)


@pytest.fixture
def config():
    cfg = copy.deepcopy(scales.load())
    scales.use(cfg)
    yield cfg
    scales.use(scales.load())


def test_a_tree_given_a_runtime_asks_for_it_times_the_attempt(config):
    for f in ("config.yaml", "timelimit.yaml"):
        extra = load("envs", "slurm-local", f)
        config["cluster"].update(extra.get("cluster", {}))
        config.setdefault("variants", {}).update(extra.get("variants", {}))
    scales.use(config)
    tree = "smoke/slurm_timelimit"
    assert [cluster.runtime(config, "disks_poly15", tree, 1, a) for a in (1, 2, 3)] == [1, 2, 3]
    assert cluster.runtime(config, "disks_poly15", tree, 1, 20) == 10  # max_runtime
    assert cluster.runtime(config, "disks_poly15", "smoke", 1, 1) == 10  # min_runtime
    config["cluster"]["runtime"] = {"smoke": 3}  # a scale's entry holds for its variants too
    assert cluster.runtime(config, "disks_poly15", tree, 1, 2) == 6


def test_a_variant_asks_for_the_runtime_of_its_own_scene(config):
    if cluster.predicted_seconds("spheres3d_poly15", "long", 1) is None:
        pytest.skip("no cost model (numpy or paper/data/accuracy.json missing)")
    base = cluster.predicted_seconds("spheres3d_poly15", "long", 1)
    # the letter's 32a chute (four times the grains) for 1,200 time units, not the 16a for 300
    big = cluster.predicted_seconds("spheres3d_poly15", "long/letter32_capped", 1)
    assert big > 10 * base
    assert cluster.runtime(config, "spheres3d_poly15", "long/letter32_capped", 1) > cluster.runtime(
        config, "spheres3d_poly15", "long", 1
    )
