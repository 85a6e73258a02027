"""Plans a run: its wall-clock time on this machine, the run length each error target needs, and
which shortcuts are safe, from the accuracy study's measured models (figures/analysis/cost.py):

    /usr/bin/python3 -m figures.plan SCENE.toml --target alpha=0.05 [--target phi=2e-4 ...]
                                     [--study paper/data/accuracy.json] [--json]

A shortcut is "safe" for a target when its bias, at two standard errors, spends at most half of
it, "biased" when even at two standard errors it spends more, and "not resolved" when the study's
four seeds cannot tell. The models are fitted on every run of the study (the held-out check of
tests/test_planner.py fits them without its held-out runs). Targets are rms errors against a long
reference: alpha (collision-time exponent in the glass),
phi (glass packing fraction), wall (weight share of the side walls), slope (delta v against v_y,
3D sweep). The models were fitted on 2D disks chutes of 16a-64a by 200a-400a and 3D chutes of
8a x 400a x 8a at sieve p = 0.1, 0.8, 0.995, two runs at a time on the two cores here; the plan says
when a scene lies outside that range. The scene is read as the simulator resolves it (every
default written out: `build/bin/chute check SCENE.toml`), so build the simulator first.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tomllib

from figures.analysis import cost
from figures.analysis.scene import summary

HERE = os.path.dirname(os.path.abspath(__file__))


DEFAULT_STUDY = os.path.join(HERE, "..", "paper", "data", "accuracy.json")
CHUTE = os.path.join(HERE, "..", "build", "bin", "chute")  # resolves the scene (chute check)
UNMODELLED = 3.0  # an error model off by more than this factor at a grid length gives no length


def resolved_scene(path):
    """The scene as the simulator reads it, every default written out (`chute check`,
    docs/command-line.md). Raises OSError without build/bin/chute, ValueError when the simulator
    refuses the scene (its message)."""
    if not os.access(CHUTE, os.X_OK):
        raise OSError(f"{os.path.normpath(CHUTE)} not built (README.md: build)")
    done = subprocess.run([CHUTE, "check", path], capture_output=True, text=True)
    if done.returncode != 0:
        raise ValueError(done.stderr.strip())
    return tomllib.loads(done.stdout)


def scene_summary(path):
    """(dimension, grains, width, height, sieve p, polydispersity, duration, warmup) of a scene
    file, from its resolved scene (figures/analysis/scene.py summary). Grains given one by one
    ([[grain]], or [state]: its file's /state/radius) have the polydispersity of their radii,
    (r_max - r_min) / (r_max + r_min) to two decimals (the precision of the paper's 0.01 and
    0.15)."""
    sc = resolved_scene(path)
    radii = None
    if "grains" not in sc and "grain" not in sc:
        from figures import runs

        radii = runs.dataset(sc["state"]["file"], "state/radius")[0]
    return summary(sc, radii)


def region_costs(study):
    """Collisions and events per grain per time unit in the glass, the fluid and free fall of the
    study's main 2D chute (exact runs at the shortcut length), from the collision-time regions."""
    rs = [
        r
        for r in study["runs"]
        if r["warm"] == cost.MAIN
        and r["shortcut"] is None
        and r["T"] == study["design"]["shortcut_T"]
    ]
    out = {"glass": [], "fluid": [], "free fall": []}
    for r in rs:
        kind = "glass"  # from the bottom up: glass (phi > 0.75), the fluid layer, then free fall
        for y, rate, phi in sorted(r["region_rates"].values()):
            if kind == "glass" and phi <= 0.75:
                kind = "fluid"
            if kind == "fluid" and phi < 0.2:
                kind = "free fall"
            out[kind].append(rate)
    ratio = sum(r["events"] for r in rs) / sum(r["collisions"] for r in rs)
    return {
        k: dict(collisions=sum(v) / len(v), events=ratio * sum(v) / len(v))
        for k, v in out.items()
        if v
    }, ratio


def plan(study, scene, targets):
    records = study["runs"]  # the held-out runs served their check (tests/test_planner.py)
    cm, em = cost.CostModel(study, records), cost.ErrorModel(study, records)
    sc = scene
    nu, notes = cm.nu_scene(study, sc)
    if sc["D"] == 2:
        lo, hi = cm.per_event[2]["n_range"]
        if not lo <= sc["grains"] <= hi:
            notes.append(
                f"{sc['grains']} grains lie outside the measured 2D range "
                f"{lo:.0f}-{hi:.0f}:"
                " the cost per event is extrapolated in ln N"
            )
        offsets = cost.size_offsets(study, records)
        near = min(offsets, key=lambda n: abs(math.log(offsets[n]["phi"][2] / sc["grains"])))
        if not near.startswith(cost.MAIN):
            notes.append(
                f"the error model is that of {cost.MAIN}; at the nearest measured size "
                f"({near.split('_')[0]}) the results at T = 50 differ from the reference "
                "by "
                + ", ".join(
                    f"{k} {v[0]:+.3g} (seed spread {v[1]:.2g})" for k, v in offsets[near].items()
                )
            )
    else:
        notes.append(
            "the 3D cost per event was measured at 2,700 grains only (the soak of the "
            "43,200-sphere chute ran at 1.9-2.5 us per event alone, "
            "sim/bench/soak-2026-12-12.txt); the error models are those of the 2D "
            "disks chute and of the 8a sweep"
        )
    per_unit = cm.wall_nu(sc["D"], sc["grains"], 1.0, nu) - cm.per_event[sc["D"]]["t0"]
    own = sc["warmup"] + sc["duration"]
    out = dict(
        scene=sc,
        events_per_grain_per_time=nu,
        wall_per_time_unit=per_unit,
        wall_seconds_own=cm.wall_nu(sc["D"], sc["grains"], own, nu) if own > 0 else None,
        per_event=cm.per_event[sc["D"]],
        targets={},
        notes=notes,
    )
    sh = cost.shortcuts(study, records)
    for key, eps in targets.items():
        if (key == "slope") != (sc["D"] == 3):
            notes.append(
                f"{key} was studied in {'3D sweep' if key == 'slope' else '2D'} chutes "
                f"only; its model is applied as measured there"
            )
        T = em.length_for(key, eps)
        f = em.fits[key]
        # the shortest grid length from which on every measured rms error meets the target
        measured = [t for k, t in enumerate(f["T"]) if all(r <= eps for r in f["rms"][k:])]
        if f["worst"] > UNMODELLED:
            notes.append(
                f"{key}: the error model A/T + B^2 misses the measured rms errors by up "
                f"to a factor {f['worst']:.0f} at the grid's lengths, so no length is "
                "modelled; measured: "
                + ", ".join(f"{r:.2g} at T = {t:g}" for t, r in zip(f["T"], f["rms"]))
            )
            T = math.inf
        entry = dict(
            target=eps,
            length=T,
            floor=f["B"],
            fit_worst=f["worst"],
            measured_length=measured[0] if measured else None,
            wall_seconds=cm.wall_nu(sc["D"], sc["grains"], T + sc["warmup"], nu)
            if math.isfinite(T)
            else math.inf,
            error_at_own_duration=em.rms(key, sc["duration"])
            if sc["duration"] > 0 and f["worst"] <= UNMODELLED
            else None,
        )
        if key != "slope":
            entry["shortcuts"] = {
                c: dict(
                    speedup=e["speedup"],
                    bias=e[key][0],
                    bias_err=e[key][1],
                    verdict=cost.verdict(e, key, eps),
                )
                for c, e in sh.items()
            }
        out["targets"][key] = entry
    out["regions"], out["events_per_collision"] = region_costs(study)
    return out


def hours(s):
    return f"{s:.0f} s" if s < 120 else (f"{s / 60:.1f} min" if s < 7200 else f"{s / 3600:.1f} h")


def show(p):
    sc = p["scene"]
    print(
        f"scene: {sc['D']}D, {sc['grains']} grains, {sc['width']:g}a x {sc['height']:g}a, "
        f"sieve p = {sc['p']:g}"
    )
    e = p["per_event"]
    print(
        f"cost model: {p['events_per_grain_per_time']:.1f} events per grain per time unit; "
        f"{(e['w0'] + e['w1'] * math.log(sc['grains'])) * 1e6:.2f} us per event "
        f"(fitted on {e['runs']} runs, worst fit off by a factor {e['max_ratio']:.2f}); "
        f"{p['wall_per_time_unit']:.3g} s per time unit"
    )
    print(
        "  by region (main 2D chute): "
        + "; ".join(
            f"{k} {v['collisions']:.3g} collisions, {v['events']:.3g} events per grain per "
            "time unit"
            for k, v in p["regions"].items()
        )
    )
    if p["wall_seconds_own"] is not None:
        print(
            f"this scene as written ({sc['warmup']:g} + {sc['duration']:g} time units): "
            f"{hours(p['wall_seconds_own'])} on one core here"
        )
    for key, t in p["targets"].items():
        if math.isfinite(t["length"]):
            print(
                f"{key}: rms error {t['target']:g} needs T = {t['length']:.3g} after warm-up "
                f"(floor {t['floor']:.2g}; the model is within a factor {t['fit_worst']:.2g} of "
                f"the measured errors); with the scene's warm-up of {sc['warmup']:g}, "
                f"{hours(t['wall_seconds'])} on one core here"
            )
        elif t["fit_worst"] > UNMODELLED:
            print(f"{key}: rms error {t['target']:g}: not modelled (see the note)")
        else:
            print(
                f"{key}: rms error {t['target']:g} is below this size's floor {t['floor']:.2g}: "
                "no run length reaches it; a larger chute or a longer reference is needed"
            )
        if t["measured_length"] is not None:
            print(
                f"  the study's runs of {cost.MAIN} reached it from T = {t['measured_length']:g} "
                "on (rms over four seeds)"
            )
        if t["error_at_own_duration"] is not None:
            print(
                f"  at the scene's duration {sc['duration']:g}: expected rms error "
                f"{t['error_at_own_duration']:.3g}"
            )
        for c, s in t.get("shortcuts", {}).items():
            print(
                f"  shortcut {c:12s} speed-up {s['speedup']:.2f}x, bias {s['bias']:+.3g} "
                f"+- {s['bias_err']:.2g}: {s['verdict']}"
            )
    for n in p["notes"]:
        print("note: " + n)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene")
    ap.add_argument("--target", action="append", default=[], metavar="RESULT=ERROR")
    ap.add_argument("--study", default=DEFAULT_STUDY)
    ap.add_argument("--json", action="store_true", help="print the plan as JSON")
    a = ap.parse_args(argv)
    targets = {}
    for t in a.target:
        key, _, val = t.partition("=")
        if key not in cost.RESULTS or not val:
            ap.error(
                f"--target {t}: give RESULT=ERROR with RESULT one of " f"{', '.join(cost.RESULTS)}"
            )
        try:
            targets[key] = float(val)
        except ValueError:
            ap.error(f"--target {t}: {val!r} is not a number")
        if not targets[key] > 0:
            ap.error(f"--target {t}: the error must be > 0")
    try:
        scene = scene_summary(a.scene)
    except (OSError, tomllib.TOMLDecodeError, KeyError, ValueError) as e:
        print(f"plan.py: {a.scene}: cannot read the scene: {e}", file=sys.stderr)
        return 2
    with open(a.study) as f:
        study = json.load(f)
    p = plan(study, scene, targets)
    if a.json:
        print(json.dumps(p, indent=1, default=float))
    else:
        show(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
