# DriveVLM-RL (SAC), §4.4 at the CPU profile (drivevlm_sumo/training/config.py CPU_PROFILE,
# docs/learning.md): the paper-scale file is scenarios/train/drivevlm_sac.yaml
paper: "DriveVLM-RL (SAC), §4.4, CPU profile"
train:
  profile: cpu
  device: cpu
  algo: sac
  reward: drivevlm
  town: town02
  density: regular
  total_steps: 500000
  n_envs: 1
  seed: 0
  checkpoint_every: 20000
