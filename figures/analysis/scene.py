"""The resolved scene of a run, read into the parameters the analysis uses.

Every output file stores the scene it ran as TOML with every default explicit (the root
attribute `scene`, docs/output.md; `chute check SCENE.toml` prints the same text). A run's name
(`sweep16_p0.01`) is a label: the sieve's p, the restitution, the polydispersity and its form,
the largest radius, the re-entry rule, the dimension and the box all come from here. The keys
are those of sim/scenes/REFERENCE.md; the defaults below apply to a scene that is not resolved
(rules/scenes.py builds them so), and are those the simulator writes out.
"""
import dataclasses
import math
import tomllib

GAUSSIAN_CUT = 3.0  # [grains] form = "gaussian": radii redrawn outside |Z| <= 3


def largest_radius(grains):
    """The largest radius a [grains] table draws (sim/scenes/REFERENCE.md, [grains]): uniform
    a (1 + delta), one-sided a, gaussian a (1 + 3 delta), a the radius and delta the
    polydispersity."""
    a = float(grains.get("radius", 1.0))
    delta = float(grains.get("polydispersity", 0.0))
    form = grains.get("form", "uniform")
    if form == "uniform":
        return a * (1.0 + delta)
    if form == "one-sided":
        return a
    if form == "gaussian":
        return a * (1.0 + GAUSSIAN_CUT * delta)
    raise ValueError(f"[grains] form = {form!r}: not a radius form of sim/scenes/REFERENCE.md")


def spread(radii):
    """The polydispersity of grains given one by one: (r_max - r_min) / (r_max + r_min) to two
    decimals (the precision of the paper's 0.01 and 0.15)."""
    return round((max(radii) - min(radii)) / (max(radii) + min(radii)), 2)


@dataclasses.dataclass(frozen=True)
class Scene:
    """The parameters of one resolved scene; `table` is the whole scene as parsed."""

    D: int
    box: tuple
    grains: int  # grain count (of [grains], or of the grains given one by one)
    radius: float  # a of [grains]; nan when the grains are given one by one
    polydispersity: float  # delta of [grains], or the spread of the given grains' radii
    form: str  # the radius form of [grains]; "given" for grains given one by one
    r_max: float  # the largest radius (by the form, or of the given grains)
    p: float  # the sieve's reflection probability; nan without a sieve floor
    reentry: str  # the sieve's re-entry rule ("line", "capped"); "" without a sieve
    restitution: str  # the grain-grain law: "elastic", "constant", "velocity-dependent"
    mu: float  # mu of the constant law, mu0 of Eq. 2 (velocity-dependent), 1 elastic
    g: float
    warmup: float
    duration: float
    table: dict = dataclasses.field(repr=False, compare=False)

    @property
    def sieve(self):
        return self.reentry != ""

    @classmethod
    def from_toml(cls, text, radii=None):
        return cls.from_table(tomllib.loads(text), radii)

    @classmethod
    def from_table(cls, sc, radii=None):
        """The parameters of a scene dict. Grains given one by one ([[grain]]) carry their
        radii; those of a [state] file must be passed as `radii` (else their spread, largest
        radius and count are nan, 0)."""
        box = tuple(float(x) for x in sc["box"]["size"])
        D = int(sc.get("dimension", len(box)))
        if "grains" in sc:
            gr = sc["grains"]
            n, a = int(gr["count"]), float(gr.get("radius", 1.0))
            delta, form, r_max = (
                float(gr.get("polydispersity", 0.0)),
                gr.get("form", "uniform"),
                largest_radius(gr),
            )
        else:
            if radii is None and "grain" in sc:
                radii = [g["radius"] for g in sc["grain"]]
            n, a, form = (len(radii) if radii is not None else 0), math.nan, "given"
            delta = spread(radii) if radii is not None and len(radii) else math.nan
            r_max = float(max(radii)) if radii is not None and len(radii) else math.nan
        bottom = sc.get("walls", {}).get("bottom", {})
        sieve = bottom.get("type") == "sieve"
        law = sc.get("restitution", {})
        name = law.get("law", "elastic")
        mu = {"constant": law.get("mu", 1.0), "velocity-dependent": law.get("mu0", 0.9)}
        run = sc.get("run", {})
        return cls(
            D=D,
            box=box,
            grains=n,
            radius=a,
            polydispersity=delta,
            form=form,
            r_max=r_max,
            p=float(bottom.get("p", 0.0)) if sieve else math.nan,
            reentry=bottom.get("reentry", "line") if sieve else "",
            restitution=name,
            mu=float(mu.get(name, 1.0)),
            g=float(sc.get("gravity", {}).get("g", 1.0)),
            warmup=float(run.get("warmup", math.nan)),
            duration=float(run.get("duration", math.nan)),
            table=sc,
        )


def summary(sc, radii=None):
    """The planner's summary of a scene dict (figures/plan.py, rules/cluster.py): dimension,
    grains, width, height, depth, sieve p (0 without a sieve), polydispersity (of [grains], or
    the spread of the given radii), duration and warm-up."""
    s = Scene.from_table(sc, radii)
    if s.form == "given" and not s.grains:
        raise ValueError("grains given by a [state] file: pass their radii")
    return dict(
        D=s.D,
        grains=s.grains,
        width=s.box[0],
        height=s.box[1],
        depth=s.box[2] if s.D == 3 else 0.0,
        p=s.p if s.sieve else 0.0,
        polydispersity=s.polydispersity,
        duration=s.duration,
        warmup=s.warmup,
    )
