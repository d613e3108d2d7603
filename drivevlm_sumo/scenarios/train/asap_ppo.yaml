# ASAP-PPO, §4.3: town02 at regular density, three seeds in the paper
paper: "ASAP-PPO, §4.3"
train:
  algo: ppo
  reward: asap
  town: town02
  density: regular
  total_steps: 1000000
  n_envs: 1
  seed: 0
  checkpoint_every: 10000
