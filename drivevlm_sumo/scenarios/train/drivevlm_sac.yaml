# DriveVLM-RL (SAC), §4.4: town02 at regular density, three seeds in the paper
paper: "DriveVLM-RL (SAC), §4.4"
train:
  algo: sac
  reward: drivevlm
  town: town02
  density: regular
  total_steps: 1000000
  n_envs: 1
  seed: 0
  checkpoint_every: 10000
