# DriveVLM-RL's ablations (Table 6; docs/results.md): without the first view, without the
# attentional gate, without the reward synthesis, under the comparison's recipe
# (recipe.yaml), one seed each as in the paper; tested on the 10 town02 test routes. The
# full method's row is table2.yaml's drivevlm_sac_s0.
#   drivevlm-sumo sweep scenarios/sweeps/paper/ablation.yaml --out results/paper/ablation --jobs 2 --runs ...
name: paper_ablation
protocol: ablation
train:
  recipe: recipe.yaml
  scenarios:
    - scenarios/train/drivevlm_sac_no_first_view.yaml
    - scenarios/train/drivevlm_sac_no_gating.yaml
    - scenarios/train/drivevlm_sac_no_synthesis.yaml
  seeds: [0]
evaluate:
  models: [trained]
  towns: [town02]
  densities: [regular]
  seeds: [0]
  episodes: 10
  max_steps: 3000
