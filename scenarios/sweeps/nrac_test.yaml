# §4.5 no-reward-after-collision (Tables 4-5): the three methods trained without any
# collision penalty, then tested on the town02 routes.
name: nrac_test
protocol: nrac
train:
  scenarios:
    - scenarios/train/drivevlm_sac_nrac.yaml
    - scenarios/train/vlm_rl_sac_nrac.yaml
    - scenarios/train/chatscene_ppo_nrac.yaml
  seeds: [0, 1, 2]
  overrides: {total_steps: 1000000}
evaluate:
  models: [trained]
  towns: [town02]
  densities: [regular]
  seeds: [0]
  episodes: 10
  max_steps: 3000
