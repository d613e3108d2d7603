# §4.4 test protocol (Table 3): DriveVLM-RL and every baseline, trained on town02 with
# 3 training seeds, then each run on the 10 town02 test routes at regular density
# (evaluation seed 0). Shorten train.overrides.total_steps for a try run.
name: test_town02
protocol: test
train:
  scenarios:
    - scenarios/train/drivevlm_sac.yaml
    - scenarios/train/drivevlm_ppo.yaml
    - scenarios/train/vlm_rl_sac.yaml
    - scenarios/train/tirl_sac.yaml
    - scenarios/train/chen_sac.yaml
    - scenarios/train/asap_ppo.yaml
    - scenarios/train/chatscene_ppo.yaml
    - scenarios/train/revolve_sac.yaml
    - scenarios/train/revolve_auto_sac.yaml
    - scenarios/train/vlm_sr_sac.yaml
    - scenarios/train/roboclip_sac.yaml
    - scenarios/train/vlm_rm_sac.yaml
    - scenarios/train/lord_sac.yaml
  seeds: [0, 1, 2]
  overrides: {total_steps: 1000000}
evaluate:
  models: [trained, autopilot]
  towns: [town02]
  densities: [regular]
  seeds: [0]
  episodes: 10
  max_steps: 3000
