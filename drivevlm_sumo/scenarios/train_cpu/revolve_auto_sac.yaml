# Revolve-Auto (SAC), §4.3 at the CPU profile (drivevlm_sumo/training/config.py CPU_PROFILE,
# docs/learning.md): the paper-scale file is scenarios/train/revolve_auto_sac.yaml
paper: "Revolve-Auto (SAC), §4.3, CPU profile"
train:
  profile: cpu
  device: cpu
  algo: sac
  reward: revolve_auto
  town: town02
  density: regular
  total_steps: 500000
  n_envs: 1
  seed: 0
  checkpoint_every: 20000
