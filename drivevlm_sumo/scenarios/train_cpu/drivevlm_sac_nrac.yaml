# drivevlm (sac), no-reward-after-collision, §4.5 at the CPU profile (drivevlm_sumo/training/config.py CPU_PROFILE,
# docs/learning.md): the paper-scale file is scenarios/train/drivevlm_sac_nrac.yaml
paper: "drivevlm (sac), no-reward-after-collision, §4.5, CPU profile"
train:
  profile: cpu
  device: cpu
  algo: sac
  reward: drivevlm
  reward_config: {no_reward_after_collision: true}
  town: town02
  density: regular
  total_steps: 500000
  n_envs: 1
  seed: 0
  checkpoint_every: 20000
