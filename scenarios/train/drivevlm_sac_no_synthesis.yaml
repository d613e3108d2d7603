# Table 6, "w/o Reward Synthesis": R_combined (static + dynamic, Eq. 8) alone is the
# reward, without Eq. 10's state factors or Eq. 11's penalty
# (docs/rewards.md#the-table-6-ablations); one seed in the paper
paper: "DriveVLM-RL (SAC) w/o Reward Synthesis, Table 6"
train:
  # the training profile sets the budget, the network and the algorithm settings
  # (docs/training.md#training-profiles): cpu (500 000 steps) here, paper (§4.4,
  # 1 000 000 steps) with --profile paper
  profile: cpu
  # no "Too fast" ending (termination.too_fast_kmh unset, as for every method here): the
  # public reference code ends every method's training episodes above 35 km/h, the paper
  # lists three termination conditions (docs/fidelity.md#training-endings)
  algo: sac
  reward: drivevlm
  name: drivevlm-sac-no-synthesis   # its own row in Table 6 (not pooled with the full method)
  reward_config:
    synthesis: false
  town: town02
  density: regular
  n_envs: 1
  seed: 0
