# ChatScene-PPO, §4.3: town02 at regular density, three seeds in the paper
paper: "ChatScene-PPO, §4.3"
train:
  # the training profile sets the budget, the network and the algorithm settings
  # (docs/training.md#training-profiles): cpu (500 000 steps) here, paper (§4.4,
  # 1 000 000 steps) with --profile paper
  profile: cpu
  # no "Too fast" ending (termination.too_fast_kmh unset, as for every method here): the
  # public reference code ends every method's training episodes above 35 km/h, the paper
  # lists three termination conditions (docs/fidelity.md#training-endings)
  algo: ppo
  reward: chatscene
  town: town02
  density: regular
  n_envs: 1
  seed: 0
