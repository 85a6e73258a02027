# Read after config/config.yaml by the SLURM profiles (envs/slurm, envs/slurm8: configfile).
cluster:
  # The binary is built on the node that runs snakemake and runs on the compute nodes.
  native: false
