# No-reward-after-collision (§4.5, Eq. extreme): penalty 0; collisions with pedestrians,
# bicycles and motorcycles do not end the episode, vehicle collisions still do
paper: "chatscene (ppo), no-reward-after-collision, §4.5"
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
  reward_config: {no_reward_after_collision: true}
  town: town02
  density: regular
  n_envs: 1
  seed: 0
