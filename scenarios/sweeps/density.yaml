# §4.6 traffic density (Table 7): the town02-trained runs at empty, regular and dense.
name: density
protocol: density
train:
  scenarios:
    - scenarios/train/drivevlm_sac.yaml
    - scenarios/train/vlm_rl_sac.yaml
    - scenarios/train/chatscene_ppo.yaml
  seeds: [0, 1, 2]
  overrides: {total_steps: 1000000}
evaluate:
  models: [trained, autopilot]
  towns: [town02]
  densities: [empty, regular, dense]
  seeds: [0]
  episodes: 10
  max_steps: 3000
