# The workflow's configuration (validated against config/schema.yaml when the workflow starts).
# Override on the command line: --config scale=smoke variant=mu09, or --configfile MORE.yaml.
# Documentation: docs/workflow.md (Configuration).

# The scale a call makes (targets figures, paper, test): one of `scales` below.
scale: quick

# A variant of `variants` below, for the target `variant` ("" = none).
variant: ""

# The sieve's re-entry rule of every run (docs/model.md, "The sieve and re-entry"): a name of
# `reentry_rules`, whose scene overrides (`chute run --set` syntax) go into each run's scene
# before a variant's. A scale, a scale's `runs` entry or a variant's `settings` may give its own.
#   line    the scenes as they are: a blocked grain waits above the lid for a free spot of the
#           entry band (150a below the lid, scaled with the height); the sieve reflects p
#   capped  a grain that finds no free spot in the four layers below the lid (7a) is reflected
#           instead: the top caps the flux, and the reflected fraction rises above p
# The committed long runs of each rule: paper/data/ (line) and paper/data/capped/ (capped).
reentry: line
reentry_rules:
  line: []
  capped: [walls.bottom.reentry=capped, walls.bottom.entry_depth=7.0]

# Each scale: widths (x, and z in 3D) of the 3D chutes, the 2D chutes and the Fig. 3 sweep, in a;
# the height in a; warm-up and measured time (units of sqrt(a/g)) of the 3D, 2D and sweep runs;
# seeds of the 2D, 3D and sweep runs; the p values of the sweep; `checkpoint`,
# the simulated time between checkpoints (a killed run is resumed by the next snakemake call);
# `skip`, runs the scale leaves out; and `runs`, settings of single runs that differ. The paper's
# widths are 32a (16a for the sweep) and its height 400a.
#
# Monodisperse spheres in 2D (spheres2d_mono) sit in a gap of 0.002a between the front and back
# walls, so they hit those walls about a thousand times more often than the polydisperse ones: a
# 2,400-grain run costs about 4 core-seconds per time unit here, two core-hours at the long scale.
# The quick and long scales leave it out; the smoke and paper scales keep it.
scales:
  # Every stage of the workflow in seconds: tiny boxes and runs, checks the plumbing, not the physics.
  smoke:
    width3d: 8.0
    width2d: 8.0
    width_sweep: 8.0
    height: 100.0
    warmup3d: 4.0
    duration3d: 4.0
    warmup2d: 4.0
    duration2d: 4.0
    warmup_sweep: 4.0
    duration_sweep: 4.0
    seeds: [1]
    seeds3d: [1]
    seeds_sweep: [1]
    sweep: [0.1, 0.9]
  # The default: the whole figure set in well under an hour on two cores.
  quick:
    width3d: 8.0
    width2d: 32.0
    width_sweep: 8.0
    height: 400.0
    warmup3d: 80.0
    duration3d: 100.0
    warmup2d: 150.0
    duration2d: 300.0
    warmup_sweep: 80.0
    duration_sweep: 60.0
    seeds: [1]
    seeds3d: [1]
    seeds_sweep: [1]
    sweep: [0.01, 0.1, 0.6, 0.995]
    skip: [spheres2d_mono]
  # The committed runs of paper/data/ (about four core-hours here).
  long:
    width3d: 16.0
    width2d: 32.0
    width_sweep: 8.0
    height: 400.0
    warmup3d: 120.0
    duration3d: 180.0
    warmup2d: 500.0
    duration2d: 1500.0
    warmup_sweep: 100.0
    duration_sweep: 150.0
    seeds: [1, 2]
    seeds3d: [1, 2]
    seeds_sweep: [1, 2, 3, 4, 5]
    sweep: [0.01, 0.1, 0.4, 0.6, 0.8, 0.9, 0.95, 0.99, 0.995]
    checkpoint: 100.0
    # The three runs of the headline readings have five seeds (Student-t intervals over seeds).
    runs:
      disks_poly15: {seeds: [1, 2, 3, 4, 5]}
      spheres2d_poly15: {seeds: [1, 2, 3, 4, 5]}
      spheres3d_poly15: {seeds3d: [1, 2, 3, 4, 5]}
      disks_mono: {seeds: [1]}
      spheres3d_poly01: {width3d: 8.0, seeds3d: [1]}
      spheres3d_mono: {width3d: 8.0, seeds3d: [1]}
    skip: [spheres2d_mono]
  # The published sizes and run lengths: for a cluster.
  paper:
    width3d: 32.0
    width2d: 32.0
    width_sweep: 16.0
    height: 400.0
    warmup3d: 1000.0
    duration3d: 10000.0
    warmup2d: 1000.0
    duration2d: 10000.0
    warmup_sweep: 1000.0
    duration_sweep: 10000.0
    seeds: [1]
    seeds3d: [1]
    seeds_sweep: [1]
    sweep: [0.01, 0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 0.9, 0.95, 0.99, 0.995]
    checkpoint: 500.0

# Variants: named sets of scene overrides for some runs (`runs: [all]`: every run of the scale), in the syntax of `chute run --set`
# (key.path=TOML value; a bare word is a string). Made by
#   snakemake --cores 2 variant --config scale=smoke variant=NAME
# into results/<scale>/<NAME>/ (the baseline stays in results/<scale>/). A key the chosen
# restitution law does not read is an error, so a new law replaces the whole table.
variants:
  # The committed runs under the other re-entry rule (`snakemake --cores 2 data_capped`).
  capped:
    runs: [all]
    settings: {reentry: capped}
  # The letter's own chute (32a x 400a x 32a, 43,200 spheres) under the capped re-entry, 1,000 time
  # units after a warm-up of 200, two seeds: a run of several sessions, checkpointed every 25
  # (`snakemake --cores 1 variant --config scale=long variant=letter32_capped`; docs/workflow.md,
  # "Runs that span sessions").
  letter32_capped:
    runs: [spheres3d_poly15]
    settings: {width3d: 32.0, warmup3d: 200.0, duration3d: 1000.0, seeds3d: [1, 2],
               checkpoint: 25.0, reentry: capped}
  # The disks at the letter's run length (10^4 time units after the warm-up), one seed per rule:
  # does the window exponent move with the run's length?
  length_disks:
    runs: [disks_poly15]
    settings: {duration2d: 10000.0, seeds: [1], checkpoint: 500.0}
  length_disks_capped:
    runs: [disks_poly15]
    settings: {duration2d: 10000.0, seeds: [1], checkpoint: 500.0, reentry: capped}
  length_spheres2d:
    runs: [spheres2d_poly15]
    settings: {duration2d: 10000.0, seeds: [1], checkpoint: 500.0}
  length_spheres2d_capped:
    runs: [spheres2d_poly15]
    settings: {duration2d: 10000.0, seeds: [1], checkpoint: 500.0, reentry: capped}
  mu09:
    runs: [disks_poly15]
    set: ['restitution={ law = "constant", mu = 0.9 }']
  p03:
    runs: [disks_poly15, spheres2d_poly15]
    set: [walls.bottom.p=0.3]
  # The 2D chutes along the flux (Fig. S4, figures/flux.py): slower plugs under the waiting line,
  # one seed, 300 time units after the long scale's warm-up (a fifth of the committed runs'
  # length: slow plugs cost several times more per time unit). Committed in paper/data/flux2d/.
  flux2d_p06:
    runs: [disks_poly15, spheres2d_poly15]
    settings: {duration2d: 300.0, seeds: [1]}
    set: [walls.bottom.p=0.6]
  flux2d_p09:
    runs: [disks_poly15, spheres2d_poly15]
    settings: {duration2d: 300.0, seeds: [1]}
    set: [walls.bottom.p=0.9]
  flux2d_p099:
    runs: [disks_poly15, spheres2d_poly15]
    settings: {duration2d: 300.0, seeds: [1]}
    set: [walls.bottom.p=0.99]
  # The same under the capped re-entry, committed in paper/data/capped/flux2d/.
  flux2d_p06_capped:
    runs: [disks_poly15, spheres2d_poly15]
    settings: {duration2d: 300.0, seeds: [1], reentry: capped}
    set: [walls.bottom.p=0.6]
  flux2d_p09_capped:
    runs: [disks_poly15, spheres2d_poly15]
    settings: {duration2d: 300.0, seeds: [1], reentry: capped}
    set: [walls.bottom.p=0.9]
  flux2d_p099_capped:
    runs: [disks_poly15, spheres2d_poly15]
    settings: {duration2d: 300.0, seeds: [1], reentry: capped}
    set: [walls.bottom.p=0.99]
  # The experiments of the target `claims` (figures/claims.py; run at the long scale): each
  # differs from a committed run of paper/data/ in the settings named. The 2D experiments measure
  # 750 time units after the warm-up, half the committed runs' 1500 (their cost here), so their
  # errors are larger. mu = 0.7 and the std-15% reading have one seed (the time left here).
  # constant restitution needs the TC model (tc = 1e-4, far below the tau window [0.01, 0.1]):
  # without it mu = 0.5 collapses (more than 1e7 events per grain per time unit at t = 3.9)
  claim_mu05:
    runs: [spheres2d_poly15]
    set: ['restitution={ law = "constant", mu = 0.5, tc = 1e-4 }']
    settings: {duration2d: 750.0}
  claim_mu07:
    runs: [spheres2d_poly15]
    set: ['restitution={ law = "constant", mu = 0.7, tc = 1e-4 }']
    settings: {duration2d: 750.0, seeds: [1]}
  claim_mu09:
    runs: [spheres2d_poly15]
    set: ['restitution={ law = "constant", mu = 0.9, tc = 1e-4 }']
    settings: {duration2d: 750.0}
  # the like-for-like baseline of the claim_mu* runs: Eq. 2 as committed, with the TC model at the
  # same tc, 750 time units, cubes at rest as in their binary (run.drift came later); seed 1 only
  # (one run under 5 minutes of one core here)
  claim_eq2tc:
    runs: [spheres2d_poly15]
    set: ['restitution={ law = "velocity-dependent", mu0 = 0.9, v0 = 1.4142135623730951, tc = 1e-4 }',
          run.drift=false]
    settings: {duration2d: 750.0, seeds: [1]}
  claim_poly075:
    runs: [disks_poly15, spheres2d_poly15]
    set: [grains.polydispersity=0.075]
    settings: {duration2d: 750.0}
  # radii uniform in a(1 +- 0.26): a std/mean of 15%
  claim_poly26:
    runs: [disks_poly15]
    set: [grains.polydispersity=0.26]
    settings: {duration2d: 750.0, seeds: [1]}
  # the size study: the 3D chute at widths 8a, 24a, 32a beside the committed 16a
  claim_width08:
    runs: [spheres3d_poly15]
    settings: {width3d: 8.0}
  claim_width24:
    runs: [spheres3d_poly15]
    settings: {width3d: 24.0, seeds3d: [1], duration3d: 120.0}
  claim_width32:
    runs: [spheres3d_poly15]
    settings: {width3d: 32.0, seeds3d: [1], duration3d: 60.0}

# The variants `snakemake --cores 2 claims` runs at the long scale (reduced into paper/data/claims/).
claims: [claim_eq2tc, claim_mu05, claim_mu07, claim_mu09, claim_poly075, claim_poly26,
         claim_width08, claim_width24, claim_width32]

# Cluster resources of the simulation runs (rule `run`). runtime (minutes, per attempt; a retry
# asks for `attempt` times as much) = margin x the planner's prediction (figures/analysis/cost.py,
# from the committed accuracy study) where it has one, at least `min_runtime`; otherwise the
# scale's `default_runtime`.
cluster:
  margin: 2.0
  min_runtime: 10
  default_runtime:
    smoke: 10
    quick: 120
    long: 1440
    paper: 4320
  # the partition's time limit, if any (minutes): a run cut there resumes from its checkpoint
  max_runtime: null
  mem_mb: 4000
  # -march=native for the binary (rule `binary`); the SLURM profile turns it off
  # (config/slurm.yaml), since the binary is built on the login node and runs on compute nodes.
  native: true
