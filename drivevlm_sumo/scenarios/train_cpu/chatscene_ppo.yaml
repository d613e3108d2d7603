# ChatScene-PPO, §4.3 at the CPU profile (drivevlm_sumo/training/config.py CPU_PROFILE,
# docs/learning.md): the paper-scale file is scenarios/train/chatscene_ppo.yaml
paper: "ChatScene-PPO, §4.3, CPU profile"
train:
  profile: cpu
  device: cpu
  algo: ppo
  reward: chatscene
  town: town02
  density: regular
  total_steps: 500000
  n_envs: 1
  seed: 0
  checkpoint_every: 20000
