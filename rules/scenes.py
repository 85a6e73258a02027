"""Writes the scene of one workflow run: a scene of sim/scenes/paper/ resized to a scale, with the
observers the figures read.

    /usr/bin/python3 -m rules.scenes RUN SCALE SEED OUT.toml [SETTINGS]

SETTINGS is the JSON of scales.settings(RUN, SCALE, SEED[, variant]) (the workflow passes it, so a
scene depends on the values of config/config.yaml it reads, not on the file); without it they are
looked up in config/config.yaml.

Observers (heights h in the paper's 400a chute, scaled with the height of the scale):
  profiles         slabs of 2a, sampled every 0.5
  width            windows at h = 50, 100, 150, 200 (glass) and 240 ... 320 (where the fluid layer
                   may lie), 32 bins across x
  collision_times  regions 2.5a x 2.5a (all z) at the centre of x, at h = 25 ... 360 (closer
                   around the top of the column, h = 250 ... 340), 10 blocks, impulse cut-offs
                   0.03 ... 3, finely spaced around the start of the exponential tail of
                   P(|J|) (about 0.7), for readings A and B
  snapshots        the final state (3D chutes with 15% and 1% polydispersity: Fig. 1a)
The sweep runs of Fig. 3 have the same observers but snapshots, so that every reading can be drawn
against the plug speed (figures/figS4_flux.py); observers do not change a run's events. Scales
with `checkpoint` add [checkpoint] every = it.
A variant's overrides (`set`, the syntax of `chute run --set`) are put in last.
"""
import json
import pathlib
import sys
import tomllib

import tomli_w

from rules import scales

ROOT = pathlib.Path(__file__).resolve().parent.parent
PAPER_HEIGHT = 400.0
WIDTH_HEIGHTS = [50.0, 100.0, 150.0, 200.0, 240.0, 260.0, 280.0, 300.0, 320.0]
REGION_HEIGHTS = [
    25.0,
    50.0,
    100.0,
    150.0,
    200.0,
    250.0,
    260.0,
    265.0,
    270.0,
    275.0,
    280.0,
    290.0,
    300.0,
    310.0,
    320.0,
    330.0,
    340.0,
    360.0,
]
CUTOFFS = [0.03, 0.1, 0.3, 0.4, 0.5, 0.6, 0.65, 0.7, 0.75, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0, 3.0]


def region_name(h):
    return f"h{round(h):03d}"


def build(run, scale, seed, width=None, height=None):
    """The scene as a dict, ready for write; `width` and `height` replace the scale's."""
    s = scales.settings(run, scale, seed)
    s.update({k: v for k, v in dict(width=width, height=height).items() if v})
    return build_from(run, s)


def build_from(run, settings):
    """The scene of `run` with the settings of scales.settings()."""
    source, p = scales.scene_source(run)
    scene = tomllib.loads((ROOT / source).read_text())
    if p is not None:
        scene["walls"]["bottom"]["p"] = p
    size = scene["box"]["size"]
    kind, width, height = settings["kind"], settings["width"], settings["height"]
    ratio = width / size[0] * height / size[1]
    if kind != "2d":
        ratio *= width / size[2]
        scene["box"]["size"] = [width, height, width]
    else:
        scene["box"]["size"] = [width, height] + size[2:]
    scene["grains"]["count"] = max(1, round(scene["grains"]["count"] * ratio))
    warmup, duration = settings["warmup"], settings["duration"]
    scene["run"].update(warmup=warmup, duration=duration, seed=settings["seed"])

    f = height / PAPER_HEIGHT
    bottom = scene["walls"]["bottom"]
    if "entry_depth" in bottom:  # the sieve's re-entry band scales with the chute
        bottom["entry_depth"] = bottom["entry_depth"] * f
    observe = {"profiles": {"dy": 2.0, "every": 0.5}}
    observe["width"] = {
        "heights": [h * f for h in WIDTH_HEIGHTS],
        "half_height": 2.0,
        "dx": width / 32,
        "every": 0.5,
    }
    observe["collision_times"] = {
        "blocks": 10,
        "cutoffs": CUTOFFS,
        "region": [
            {
                "name": region_name(h),
                "x": [width / 2 - 1.25, width / 2 + 1.25],
                "y": [h * f - 1.25, h * f + 1.25],
            }
            for h in REGION_HEIGHTS
        ],
    }
    if run in ("spheres3d_poly15", "spheres3d_poly01"):
        observe["snapshots"] = {"times": [warmup + duration]}
    scene["observe"] = observe
    if settings.get("checkpoint") is not None:
        scene["checkpoint"] = {"every": settings["checkpoint"]}
    for override in settings.get("set", []):
        put(scene, override)
    return scene


def put(scene, override):
    """Puts one `key.path=value` into the scene, as `chute run --set` does: the value is TOML, a
    bare word a string; tables on the path are made as needed."""
    key, _, text = override.partition("=")
    try:
        v = tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        v = text
    *path, last = key.strip().split(".")
    d = scene
    for k in path:
        d = d.setdefault(k, {})
        if not isinstance(d, dict):
            raise ValueError(f"{override}: {k} is not a table")
    d[last] = v


def main(argv):
    if len(argv) not in (5, 6):
        sys.exit("usage: scenes.py RUN SCALE SEED OUT.toml [SETTINGS]")
    run, scale, seed, out = argv[1], argv[2], int(argv[3]), pathlib.Path(argv[4])
    settings = json.loads(argv[5]) if len(argv) == 6 else scales.settings(run, scale, seed)
    extra = "".join(f"\n# --set {o}" for o in settings.get("set", []))
    write(
        out,
        f"# {run} at the {scale} scale, seed {settings['seed']}: written by rules/scenes.py "
        f"from {scales.scene_source(run)[0]}" + extra,
        build_from(run, settings),
    )


def write(out, header, scene):
    """Writes the scene to `out` as TOML (tomli_w) under the comment `header`, through a temporary
    file."""
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".tmp")
    tmp.write_text(header + "\n" + tomli_w.dumps(scene))
    tmp.replace(out)


if __name__ == "__main__":
    main(sys.argv)
