# VLM-SR (SAC), §4.3: town02 at regular density, three seeds in the paper
paper: "VLM-SR (SAC), §4.3"
train:
  # the training profile sets the budget, the network and the algorithm settings
  # (docs/training.md#training-profiles): cpu (500 000 steps) here, paper (§4.4,
  # 1 000 000 steps) with --profile paper
  profile: cpu
  algo: sac
  reward: vlm_sr
  town: town02
  density: regular
  n_envs: 1
  seed: 0
