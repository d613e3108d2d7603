# No reward after collision (§4.5, Tables 4 and 5; docs/results.md): DriveVLM-RL, VLM-RL and
# ChatScene retrained without the collision penalty and with collisions with pedestrians,
# bicycles and motorcycles no longer ending an episode, under the comparison's recipe
# (recipe.yaml), 3 seeds; tested on the 10 town02 test routes.
#   drivevlm-sumo sweep scenarios/sweeps/paper/nrac.yaml --out results/paper/nrac --jobs 2 --runs ...
name: paper_nrac
protocol: nrac
train:
  recipe: recipe.yaml
  scenarios:
    - scenarios/train/drivevlm_sac_nrac.yaml
    - scenarios/train/vlm_rl_sac_nrac.yaml
    - scenarios/train/chatscene_ppo_nrac.yaml
  seeds: [0, 1, 2]
evaluate:
  models: [trained]
  towns: [town02]
  densities: [regular]
  seeds: [0]
  episodes: 10
  max_steps: 3000
