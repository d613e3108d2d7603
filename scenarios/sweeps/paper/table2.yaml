# The paper's comparison (Tables 2, 3, 6 and 7; docs/results.md): the twelve reward designs
# of Table 2 under one recipe (recipe.yaml), 3 training seeds each, each run's checkpoint
# chosen on validation routes, then tested on three protocols: the 10 town02 test routes
# (Table 3), towns 01, 03, 04, 05 (cross-town) and town02 empty and dense (density), all
# with evaluation seed 0 and the project's 3 000-step limit. Run by run:
#   drivevlm-sumo sweep scenarios/sweeps/paper/table2.yaml --out results/paper/table2 \
#     --jobs 2 --runs tirl_sac_s0,tirl_sac_s1
name: paper_table2
protocol: test
train:
  recipe: recipe.yaml
  scenarios:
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
    - scenarios/train/vlm_rl_sac.yaml
    - scenarios/train/drivevlm_sac.yaml
  seeds: [0, 1, 2]
evaluate:
  - {protocol: test, models: [trained], towns: [town02], densities: [regular], seeds: [0],
     episodes: 10, max_steps: 3000}
  - {protocol: cross_town, models: [trained], towns: [town01, town03, town04, town05],
     densities: [regular], seeds: [0], episodes: 10, max_steps: 3000}
  - {protocol: density, models: [trained], towns: [town02], densities: [empty, dense],
     seeds: [0], episodes: 10, max_steps: 3000}
