# Snakemake 7.21 profile for a SLURM cluster:
#   snakemake --profile envs/slurm figures paper --config scale=paper
# (Snakemake 8 and later: envs/slurm8/.) Set your account and partition below (or on the command
# line with --default-resources). Only the simulation runs (rules run, run_paper, accuracy_warm,
# accuracy_run) are submitted; every other rule is a localrule and runs where snakemake runs.
#
# Runtime: rule run asks for cluster.margin (2) x the planner's prediction of each run's own
# scene (rules/cluster.py, the cost model of figures/analysis/cost.py; a variant's included) in
# minutes, or the scale's cluster.default_runtime (config/config.yaml), or a tree's
# cluster.runtime, times the attempt: a paper-scale 3D run (43,200 grains, 11,000 time units;
# predicted 15.3 h with paper/data/accuracy.json as committed, docs/workflow.md) asks for 1842
# minutes, a 2D run for one to two hours. Do not set run:runtime here: it would replace those.
# cluster.max_runtime caps the request at a partition's limit.
#
# Time limits: a run killed by SIGTERM or SIGUSR1 writes its checkpoint
# (results/<scale>/runs/RUN.h5.ckpt) and exits with status 4; the retry (retries: 2, with
# `attempt` times the runtime) or the next snakemake call continues it there (--resume).
# SLURM sends SIGTERM at the time limit and SIGKILL KillWait seconds later (often 30 s); to warn
# the run earlier, slurm_extra below asks for SIGTERM 300 s before the limit (SLURM checks every
# 30 s: it comes 300-330 s before). Both paths were run on a one-node SLURM 22.05
# (envs/slurm-local: a 10 s lead, 1-minute limits): checkpoint, exit 4, resumed by the retry.
# Snakemake 7.21 runs each job inside an `srun` step of the batch job, and the plain form
# --signal=TERM@300 signals the job steps; --signal=B:TERM@300 signals only the batch shell (not
# the processes under srun), so use the B: form only where the simulator is started from the
# batch script itself (or the batch script forwards the signal to it).
#
# config/slurm.yaml (configfile below) builds the binary without -march=native
# (-DCHUTE_NATIVE=OFF): it is built where snakemake runs and runs on the compute nodes. A
# --configfile on the command line replaces this one; give both then.
slurm: true
jobs: 50
# Without --cores, Snakemake 7.21 refuses the workflow outside a dry run ("Workflow requires a
# total number of cores to be defined"): the local rule `binary` builds with threads:
# workflow.cores. It sets only that (the build's -j where snakemake runs); with --slurm the
# cluster jobs are limited by `jobs`, not by it.
cores: all
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
keep-going: true
retries: 2
configfile:
  - config/slurm.yaml
default-resources:
  - slurm_account=YOUR_ACCOUNT
  - slurm_partition=YOUR_PARTITION
  - runtime=120
  - mem_mb=2000
set-resources:
  - run:slurm_extra=--signal=TERM@300
  - run_paper:slurm_extra=--signal=TERM@300
  - accuracy_run:slurm_extra=--signal=TERM@300
