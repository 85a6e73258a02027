# The runs of the time-limit checks (envs/slurm-local/check.sh): one run given a time limit
# shorter than it needs, twice. Read after the local-cluster profile's configfiles
# (config/slurm.yaml, envs/slurm-local/config.yaml): two variants of the smoke scale with the same
# scene, and their runtime.
variants:
  # The smoke scale's disks at width 32a (700 grains), 200 time units after the warm-up: about
  # 70 s of wall clock on this machine's two shared cores (15 s of CPU); check.sh sets
  # duration2d from a probe of the machine's speed. A rebase every 0.5 time units (a fraction of
  # a second; the default is every 100) so that a stop signal is honoured at a rebase, well
  # within chute's 10 s of grace: the resumed run is then the uninterrupted one bit for bit
  # (docs/command-line.md, exit status 4). Checkpoints every 10 time units besides (a SIGKILL
  # loses at most that much).
  # slurm_timelimit: stopped by the profile's --signal=TERM@10 before its limit;
  slurm_timelimit: &timelimit
    runs: [disks_poly15]
    settings: {width2d: 32.0, duration2d: 200.0, seeds: [1], checkpoint: 10.0}
    set: [run.rebase_every=0.5]
  # slurm_timelimit_nowarn: run without it (check.sh), cancelled at the limit itself.
  slurm_timelimit_nowarn: *timelimit
cluster:
  # 1 minute per attempt (SLURM's shortest limit; a retry asks for attempt x 1 minute)
  runtime:
    smoke/slurm_timelimit: 1
    smoke/slurm_timelimit_nowarn: 1
