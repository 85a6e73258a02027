# Read after config/config.yaml and config/slurm.yaml by the local-cluster profile
# (envs/slurm-local/profile: configfile). The partition `chute` of envs/slurm-local/start.sh has
# MaxTime 10 minutes (CHUTE_SLURM_MAXTIME): no run asks for more, and a run cut there is resumed
# from its checkpoint by the retry.
cluster:
  max_runtime: 10
