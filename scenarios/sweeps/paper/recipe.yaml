description: >
  The one training recipe of the paper comparison (docs/results.md#plan): the same env,
  observation, network, algorithm settings, warm-up, update rate, budget and checkpoint
  selection for every method; each method's reward as its scenario file sets it.
  The settings are the reference recipe's (scenarios/reference/drivevlm_sac_cpu_intent.yaml,
  each with its reason there) less the budget: 150 000 env steps, so that two runs side by
  side finish, with selection and tests, in about 70 minutes on 2 cores.
overrides:
  profile: cpu              # network, batch, learning rate, buffer (docs/training.md#training-profiles)
  device: cpu
  town: town02
  density: regular
  n_envs: 1
  total_steps: 150000
  checkpoint_every: 20000
  actor: inline
  torch_threads: 1          # two runs side by side on 2 cores (docs/training.md#torch-threads)
  features: {speed_scale_kmh: 30.0, waypoint_scale_m: 20.0}
  env_kwargs:
    termination: {stuck_time_s: 60.0}   # training episodes only; the tests keep 90 s
  reward_config:
    penalty_on: terminal    # Eq. 11 on every failed terminal step, as the reference code (methods with Eq. 11)
    semantics: {risk_path: route}       # the ground-truth back end's corridor, for every method that reads it
algo_overrides:
  sac:
    warmup_policy: autopilot            # the autopilot drives learning_starts
    algo_kwargs: {train_freq: 4, learning_starts: 6000}
  ppo: {}                   # the CPU profile's PPO: 1024 steps per rollout, 5 epochs of batch 128
select: {episodes: 10, max_steps: 1500} # validation routes (reset seeds from 900 000), never the test routes
