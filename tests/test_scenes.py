"""The workflow's scenes (rules/scenes.py): every run of every scale is a valid scene for the
simulator, keeps the paper's column (grain count proportional to the chute volume) and puts its
collision-time regions inside the box at the centre of x; the file written reads back as the
scene built."""
import json
import os
import subprocess
import tomllib

import pytest

from rules import scenes
from rules import scales
from rules.scales import SCALES, all_runs

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


CHUTE = os.path.join(ROOT, "build", "bin", "chute")
CASES = [(scale, run, seed) for scale in SCALES for run, seed in all_runs(scale)]


@pytest.mark.parametrize("scale,run,seed", CASES, ids=[f"{a}-{b}-s{c}" for a, b, c in CASES])
def test_scene_is_valid_and_scaled(tmp_path, scale, run, seed):
    path = tmp_path / "scene.toml"
    scenes.main(["scenes.py", run, scale, str(seed), str(path)])
    scene = tomllib.loads(path.read_text())
    source, p = scales.scene_source(run)
    paper = tomllib.loads(open(os.path.join(ROOT, source), "rb").read().decode())
    if p is not None:
        assert scene["walls"]["bottom"]["p"] == p
    size, size0 = scene["box"]["size"], paper["box"]["size"]
    volume = size[0] * size[1] * (size[2] if run.startswith(("spheres3d", "sweep")) else 1)
    volume0 = size0[0] * size0[1] * (size0[2] if run.startswith(("spheres3d", "sweep")) else 1)
    assert scene["grains"]["count"] == pytest.approx(
        paper["grains"]["count"] * volume / volume0, abs=1
    )
    assert scene["run"]["seed"] == seed
    for r in scene["observe"].get("collision_times", {}).get("region", []):
        assert 0 <= r["x"][0] < size[0] / 2 < r["x"][1] <= size[0]
        assert 0 <= r["y"][0] < r["y"][1] <= size[1]
    if not os.path.exists(CHUTE):
        pytest.skip("build/bin/chute not built")
    done = subprocess.run([CHUTE, "check", str(path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


@pytest.mark.parametrize("scale,run,seed", CASES, ids=[f"{a}-{b}-s{c}" for a, b, c in CASES])
def test_written_scene_reads_back_as_built(tmp_path, scale, run, seed):
    # the file holds the scene of build(), every value and type (JSON tells 1 from 1.0), under
    # the header as a comment
    path = tmp_path / "scene.toml"
    scenes.main(["scenes.py", run, scale, str(seed), str(path)])
    read, built = tomllib.loads(path.read_text()), scenes.build(run, scale, seed)
    assert json.dumps(read, sort_keys=True) == json.dumps(built, sort_keys=True)
    assert path.read_text().startswith(f"# {run} at the {scale} scale")


CLAIM_CASES = [("long", v, run, seed) for v, run, seed in scales.claim_runs("long")]


@pytest.mark.parametrize(
    "scale,variant,run,seed", CLAIM_CASES, ids=[f"{v}-{r}-s{s}" for _, v, r, s in CLAIM_CASES]
)
def test_claim_variant_scene_applies_its_settings_and_overrides(
    tmp_path, scale, variant, run, seed
):
    # a variant's `settings` replace the scale's (size study: width, length, seeds), its `set`
    # lines land in the scene, and the result is a valid scene whose count follows the volume
    v = scales.VARIANTS[variant]
    s = scales.settings(run, scale, seed, variant)
    for key, value in v.get("settings", {}).items():
        if key.startswith("width"):
            assert s["width"] == value
        elif key.startswith("duration"):
            assert s["duration"] == value
    assert seed in scales.seeds(run, scale, variant)
    path = tmp_path / "scene.toml"
    scenes.main(["scenes.py", run, scale, str(seed), str(path), json.dumps(s)])
    scene = tomllib.loads(path.read_text())
    base = scenes.build(run, scale, seed)
    width = s["width"]
    assert scene["box"]["size"][0] == width
    ratio = (width / base["box"]["size"][0]) ** (2 if run.startswith("spheres3d") else 1)
    assert scene["grains"]["count"] == pytest.approx(base["grains"]["count"] * ratio, abs=1)
    for line in v.get("set", []):
        key, _, _ = line.partition("=")
        d = scene
        for k in key.split("."):
            assert k in d, line
            d = d[k]
    if not os.path.exists(CHUTE):
        pytest.skip("build/bin/chute not built")
    done = subprocess.run([CHUTE, "check", str(path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_claims_name_only_known_variants():
    assert scales.CLAIMS and all(v in scales.VARIANTS for v in scales.CLAIMS)


@pytest.mark.parametrize("scale", ["smoke", "long"])
def test_reentry_rule_reaches_every_run_of_the_capped_variant(tmp_path, scale):
    # the variant `capped` covers every run of the scale; its scenes carry the capped rule's
    # overrides of config/config.yaml (checked by `chute check`: the resolved scene says capped),
    # while the main job's scenes (reentry: line) keep the scene files' own sieve
    runs = scales.variant_runs("capped", scale)
    assert sorted(runs) == sorted({r for r, _ in all_runs(scale)})
    rule = scales.REENTRY_RULES["capped"]
    assert "walls.bottom.reentry=capped" in rule
    for run in runs:
        s = scales.settings(run, scale, 1, "capped")
        assert s["set"][: len(rule)] == rule
        assert scales.settings(run, scale, 1)["set"] == scales.REENTRY_RULES[scales.REENTRY["main"]]
    run = runs[0]
    path = tmp_path / "scene.toml"
    scenes.main(
        [
            "scenes.py",
            run,
            scale,
            "1",
            str(path),
            json.dumps(scales.settings(run, scale, 1, "capped")),
        ]
    )
    bottom = tomllib.loads(path.read_text())["walls"]["bottom"]
    assert bottom["reentry"] == "capped" and bottom["entry_depth"] == 7.0
    if not os.path.exists(CHUTE):
        pytest.skip("build/bin/chute not built")
    done = subprocess.run([CHUTE, "check", str(path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert 'reentry = "capped"' in done.stdout


def test_unknown_reentry_rule_is_refused():
    config = scales.load()
    config["reentry"] = "nowhere"
    with pytest.raises(ValueError, match="nowhere not in reentry_rules"):
        scales.use(config)
    scales.use(scales.load())
