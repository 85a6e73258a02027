# Snakemake 8 (and later) profile for a SLURM cluster; needs the executor plugin
# (pip install snakemake-executor-plugin-slurm):
#   snakemake --workflow-profile envs/slurm8 figures paper --config scale=paper
#   (or --profile envs/slurm8)
# The same settings as the Snakemake 7 profile envs/slurm/config.yaml, whose comments explain
# the runtime (from the planner, times the attempt), the retries, the checkpoints on SIGTERM and
# --signal (the plugin also starts each job in an srun step, so the plain --signal=TERM@300
# reaches the simulator; --signal=B:TERM@300 only the batch shell), and config/slurm.yaml
# (no -march=native). Written for Snakemake 8; not run here (this machine has 7.21).
executor: slurm
jobs: 50
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
keep-going: true
retries: 2
configfile:
  - config/slurm.yaml
default-resources:
  slurm_account: YOUR_ACCOUNT
  slurm_partition: YOUR_PARTITION
  runtime: 120
  mem_mb: 2000
set-resources:
  run:
    slurm_extra: "'--signal=TERM@300'"
  run_paper:
    slurm_extra: "'--signal=TERM@300'"
  accuracy_run:
    slurm_extra: "'--signal=TERM@300'"
