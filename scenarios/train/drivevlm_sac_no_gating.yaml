# Table 6, "w/o Attentional Gating": the LVLM is asked on every frame, and on frames where
# nothing is predicted to conflict it answers with a hazard at the imperfection model's
# spurious rate (1 frame in 20, rewards/semantics/groundtruth.py LVLM_IMPERFECTION;
# docs/rewards.md#the-lvlm-imperfection-model); one seed in the paper
paper: "DriveVLM-RL (SAC) w/o Attentional Gating, Table 6"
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
  name: drivevlm-sac-no-gating   # its own row in Table 6 (not pooled with the full method)
  reward_config:
    gate: always
    semantics:
      noise:
        spurious_description_rate: 0.05
  town: town02
  density: regular
  n_envs: 1
  seed: 0
