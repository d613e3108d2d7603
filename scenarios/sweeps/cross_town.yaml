# §4.6 cross-town generalisation (Table 6): the town02-trained runs on towns 01-05.
# The runs are shared with test_town02 when both sweeps use the same --out.
name: cross_town
protocol: cross_town
train:
  scenarios:
    - scenarios/train/drivevlm_sac.yaml
    - scenarios/train/vlm_rl_sac.yaml
    - scenarios/train/chen_sac.yaml
    - scenarios/train/chatscene_ppo.yaml
  seeds: [0, 1, 2]
  overrides: {total_steps: 1000000}
evaluate:
  models: [trained, autopilot]
  towns: [town01, town02, town03, town04, town05]
  densities: [regular]
  seeds: [0]
  episodes: 10
  max_steps: 3000
