# Snakemake 7.21 profile for a SLURM cluster: snakemake --profile envs/slurm paper --config scale=paper
# Set your account and partition below (or on the command line with --default-resources).
# Runtime in minutes: a paper-scale 3D run (43,200 grains, 11,000 time units) takes about
# 60 wall-clock hours on one core of the machine the timings of docs/workflow.md come from; a 2D run about 2.
slurm: true
jobs: 50
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
keep-going: true
default-resources:
  - slurm_account=YOUR_ACCOUNT
  - slurm_partition=YOUR_PARTITION
  - runtime=120
  - mem_mb=2000
set-resources:
  - run:runtime=4320
  - run:mem_mb=4000
