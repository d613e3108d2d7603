# The committed reference policy (reference/drivevlm_sac_cpu/): DriveVLM-RL with the
# ground-truth back end and asynchronous annotation, the CPU profile, town02 regular.
paper: "DriveVLM-RL (SAC), §4.4, CPU profile reference run"
train:
  profile: cpu
  device: cpu
  algo: sac
  reward: drivevlm
  town: town02
  density: regular
  total_steps: 400000
  n_envs: 1
  seed: 0
  checkpoint_every: 20000
  name: drivevlm-sac (reference)
  # the vectors scaled so that urban speeds and the 30 m of waypoints span about [0, 1]
  # (docs/learning.md, 8)
  features:
    speed_scale_kmh: 30.0
    waypoint_scale_m: 20.0
